// nmr_eval's command line and observation file reader.
#include "eval_options.h"

#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <fstream>

namespace nmr_deliberation::reasoning {
namespace {

TEST(EvalOptionsTest, ReadsEveryOption) {
  const auto options = ParseEvalArguments(
      {"--all", "--json", "--why", "~localized", "--obs", "o.txt", "--max", "5",
       "--nmr-dir", "/x/nmr", "a.pl", "b.pl"});
  ASSERT_TRUE(options.ok()) << options.error().message;
  EXPECT_TRUE(options->all);
  EXPECT_TRUE(options->json);
  EXPECT_EQ(options->why, "~localized");
  EXPECT_EQ(options->observation_file, "o.txt");
  EXPECT_EQ(options->max_extensions, 5u);
  EXPECT_EQ(options->nmr_dir, "/x/nmr");
  EXPECT_EQ(options->rule_files, (std::vector<std::string>{"a.pl", "b.pl"}));
}

TEST(EvalOptionsTest, DefaultsAreThePriorityExtensionAsText) {
  const auto options = ParseEvalArguments({"a.pl"});
  ASSERT_TRUE(options.ok());
  EXPECT_FALSE(options->all);
  EXPECT_FALSE(options->json);
  EXPECT_FALSE(options->why);
  EXPECT_FALSE(options->observation_file);
}

TEST(EvalOptionsTest, DoubleDashEndsOptions) {
  const auto options = ParseEvalArguments({"--", "--all"});
  ASSERT_TRUE(options.ok());
  EXPECT_FALSE(options->all);
  EXPECT_EQ(options->rule_files, std::vector<std::string>{"--all"});
}

TEST(EvalOptionsTest, RejectsBadCommandLines) {
  struct Case {
    std::vector<std::string> args;
    std::string message;
  };
  const std::vector<Case> cases = {
      {{}, "no rule file given"},
      {{"--all"}, "no rule file given"},
      {{"--why"}, "--why needs a value"},
      {{"a.pl", "--obs"}, "--obs needs a value"},
      {{"--obs", "a", "--obs", "b", "x.pl"}, "--obs given twice"},
      {{"--max", "0", "a.pl"}, "--max needs a positive integer"},
      {{"--max", "3x", "a.pl"}, "--max needs a positive integer"},
      {{"--verbose", "a.pl"}, "unknown option '--verbose'"},
  };
  for (const Case& c : cases) {
    const auto options = ParseEvalArguments(c.args);
    ASSERT_FALSE(options.ok()) << c.message;
    EXPECT_EQ(options.error().code, ErrorCode::kInvalidArgument);
    EXPECT_NE(options.error().message.find(c.message), std::string::npos)
        << options.error().message;
  }
}

TEST(EvalOptionsTest, HelpNeedsNoFile) {
  const auto options = ParseEvalArguments({"--help"});
  ASSERT_TRUE(options.ok());
  EXPECT_TRUE(options->help);
  EXPECT_NE(EvalUsage("nmr_eval").find("Exit codes"), std::string::npos);
}

TEST(ObservationFileTest, OneLiteralPerLineWithComments) {
  const auto lines = ParseObservations(
      "% the robot at the surface (7)\n"
      "at(home)\n"
      "\n"
      "  ~usbl_captured   % no acoustic fix\n"
      "gps_captured.\n"
      "name('50% done')\n"
      "data(position, 1.5, -2, 0)",
      "surface.obs");
  ASSERT_TRUE(lines.ok()) << lines.error().message;
  ASSERT_EQ(lines->size(), 5u);
  EXPECT_EQ((*lines)[0].literal, "at(home)");
  EXPECT_EQ((*lines)[0].line, 2);
  EXPECT_EQ((*lines)[1].literal, "~usbl_captured");
  EXPECT_EQ((*lines)[1].line, 4);
  EXPECT_EQ((*lines)[2].literal, "gps_captured");
  EXPECT_EQ((*lines)[3].literal, "name('50% done')");
  EXPECT_EQ((*lines)[4].literal, "data(position, 1.5, -2, 0)");
  EXPECT_EQ((*lines)[4].line, 7);
}

TEST(ObservationFileTest, ErrorsNameFileAndLine) {
  struct Case {
    std::string text;
    std::string message;
  };
  const std::vector<Case> cases = {
      {"a\nat(home\n", "obs.txt:2: unclosed '('"},
      {"at(home))\n", "obs.txt:1: unexpected ')'"},
      {"\n\nname('x\n", "obs.txt:3: unclosed quote"},
      {"ok\nX\n", "obs.txt:2: 'X' is not a literal"},
      {"~\n", "obs.txt:1: '~' is not a literal"},
      {"ok\n .\n", "obs.txt:2: a '.' without a literal"},
  };
  for (const Case& c : cases) {
    const auto lines = ParseObservations(c.text, "obs.txt");
    ASSERT_FALSE(lines.ok()) << c.text;
    EXPECT_EQ(lines.error().code, ErrorCode::kSyntax);
    EXPECT_NE(lines.error().message.find(c.message), std::string::npos)
        << lines.error().message;
  }
}

TEST(ObservationFileTest, MissingFileIsAnIoError) {
  const auto lines = ReadObservationFile("/nonexistent/obs.txt");
  ASSERT_FALSE(lines.ok());
  EXPECT_EQ(lines.error().code, ErrorCode::kIo);
  EXPECT_NE(lines.error().message.find("/nonexistent/obs.txt"),
            std::string::npos);
}

TEST(ResolveNmrDirTest, OptionThenInstalledPackageThenSourceTree) {
  namespace fs = std::filesystem;
  std::string pattern =
      (fs::temp_directory_path() / "nmr_eval_prefix.XXXXXX").string();
  ASSERT_NE(mkdtemp(pattern.data()), nullptr);
  const fs::path prefix = pattern;
  const fs::path bin = prefix / "lib" / "nmr_deliberation";
  fs::create_directories(bin);
  std::ofstream(bin / "nmr_eval") << "";
  const std::string exe = (bin / "nmr_eval").string();

  EvalOptions options;
  EXPECT_EQ(ResolveNmrDir(options, exe, "/src/rules/nmr"), "/src/rules/nmr");
  const fs::path installed =
      prefix / "share" / "nmr_deliberation" / "rules" / "nmr";
  fs::create_directories(installed);
  EXPECT_EQ(ResolveNmrDir(options, exe, "/src/rules/nmr"), installed.string());
  options.nmr_dir = "/elsewhere/nmr";
  EXPECT_EQ(ResolveNmrDir(options, exe, "/src/rules/nmr"), "/elsewhere/nmr");
  fs::remove_all(prefix);
}

}  // namespace
}  // namespace nmr_deliberation::reasoning
