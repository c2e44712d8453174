// The command-line reader the package's programs share.
#include "nmr_deliberation/common/arguments.h"

#include <gtest/gtest.h>

#include <optional>
#include <string>
#include <vector>

namespace nmr_deliberation {
namespace {

struct Options {
  bool json = false;
  bool help = false;
  std::optional<std::string> file;
  std::string dir = "default";
  std::size_t max = 64;
};

ArgumentParser ParserFor(Options& options) {
  ArgumentParser parser;
  parser.Flag("--json", &options.json)
      .Flag("--help", &options.help, "-h")
      .Value("--file", &options.file)
      .Value("--dir", &options.dir)
      .PositiveInteger("--max", &options.max);
  return parser;
}

TEST(ArgumentParserTest, ReadsOptionsAndKeepsOperandsInOrder) {
  Options options;
  const auto operands =
      ParserFor(options).Parse({"a.pl", "--json", "--file", "f", "-", "--dir",
                                "d", "--max", "5", "-h", "b.pl"});
  ASSERT_TRUE(operands.ok()) << operands.error().message;
  EXPECT_EQ(*operands, (std::vector<std::string>{"a.pl", "-", "b.pl"}));
  EXPECT_TRUE(options.json);
  EXPECT_TRUE(options.help);
  EXPECT_EQ(options.file, "f");
  EXPECT_EQ(options.dir, "d");
  EXPECT_EQ(options.max, 5u);
}

TEST(ArgumentParserTest, LeavesDefaultsOfOptionsNotGiven) {
  Options options;
  const auto operands = ParserFor(options).Parse({});
  ASSERT_TRUE(operands.ok());
  EXPECT_TRUE(operands->empty());
  EXPECT_FALSE(options.json);
  EXPECT_FALSE(options.file);
  EXPECT_EQ(options.dir, "default");
  EXPECT_EQ(options.max, 64u);
}

TEST(ArgumentParserTest, DoubleDashEndsTheOptions) {
  Options options;
  const auto operands = ParserFor(options).Parse({"--", "--json", "-x"});
  ASSERT_TRUE(operands.ok());
  EXPECT_FALSE(options.json);
  EXPECT_EQ(*operands, (std::vector<std::string>{"--json", "-x"}));
}

TEST(ArgumentParserTest, ErrorsNameTheOption) {
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"--file"}, "--file needs a value"},
      {{"--file", "a", "--file", "b"}, "--file given twice"},
      {{"--dir", "a", "--dir", "b"}, "--dir given twice"},
      {{"--max", "0"}, "--max needs a positive integer, not '0'"},
      {{"--max", "3x"}, "--max needs a positive integer, not '3x'"},
      {{"--max", ""}, "--max needs a positive integer, not ''"},
      {{"--max", "-2"}, "--max needs a positive integer, not '-2'"},
      {{"--verbose"}, "unknown option '--verbose'"},
      {{"-j"}, "unknown option '-j'"},
  };
  for (const auto& [args, message] : cases) {
    Options options;
    const auto operands = ParserFor(options).Parse(args);
    ASSERT_FALSE(operands.ok()) << args.front();
    EXPECT_EQ(operands.error().code, ErrorCode::kInvalidArgument);
    EXPECT_EQ(operands.error().message, message);
  }
}

TEST(ArgumentParserTest, AProgramWithoutOperandsNamesTheOperand) {
  Options options;
  const char* ok[] = {"prog", "--json", "--max", "3"};
  EXPECT_TRUE(ParserFor(options).ParseOptionsOnly(4, ok).ok());
  EXPECT_EQ(options.max, 3u);
  const char* extra[] = {"prog", "--json", "stray"};
  const auto parsed = ParserFor(options).ParseOptionsOnly(3, extra);
  ASSERT_FALSE(parsed.ok());
  EXPECT_EQ(parsed.error().message, "unexpected operand 'stray'");
}

TEST(ArgumentParserTest, AReaderErrorIsTheMessage) {
  double seconds = 0;
  ArgumentParser parser;
  parser.Value("--seconds", [&](const std::string& value) -> Expected<void> {
    if (value != "1.5") {
      return Unexpected(ErrorCode::kInvalidArgument,
                        "--seconds needs a number, not '" + value + "'");
    }
    seconds = 1.5;
    return {};
  });
  EXPECT_TRUE(parser.Parse({"--seconds", "1.5"}).ok());
  EXPECT_EQ(seconds, 1.5);
  const auto bad = parser.Parse({"--seconds", "x"});
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().message, "--seconds needs a number, not 'x'");
}

}  // namespace
}  // namespace nmr_deliberation
