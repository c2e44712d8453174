#include "eval_options.h"

#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>
#include <utility>

#include "nmr_deliberation/common/arguments.h"
#include "nmr_deliberation/common/utf8.h"

namespace nmr_deliberation::reasoning {
namespace {

Unexpected UsageError(const std::string& message) {
  return Unexpected(ErrorCode::kInvalidArgument, message);
}

std::string Trim(std::string_view text) {
  std::size_t begin = 0;
  std::size_t end = text.size();
  while (begin < end && std::isspace(static_cast<unsigned char>(text[begin])))
    ++begin;
  while (end > begin && std::isspace(static_cast<unsigned char>(text[end - 1])))
    --end;
  return std::string(text.substr(begin, end - begin));
}

// Removes a `%` comment, leaving `%` inside quoted atoms and strings alone.
// Fails (returns nullopt) when a quote is not closed on the line.
std::optional<std::string> StripComment(std::string_view line) {
  char quote = 0;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quote != 0) {
      if (c == '\\') {
        ++i;
      } else if (c == quote) {
        quote = 0;
      }
    } else if (c == '\'' || c == '"') {
      quote = c;
    } else if (c == '%') {
      return std::string(line.substr(0, i));
    }
  }
  if (quote != 0) return std::nullopt;
  return std::string(line);
}

// Checks the brackets of a literal outside quotes; returns an explanation
// when they do not balance.
std::optional<std::string> BracketProblem(std::string_view literal) {
  std::string open;
  char quote = 0;
  for (std::size_t i = 0; i < literal.size(); ++i) {
    const char c = literal[i];
    if (quote != 0) {
      if (c == '\\') {
        ++i;
      } else if (c == quote) {
        quote = 0;
      }
      continue;
    }
    if (c == '\'' || c == '"') {
      quote = c;
    } else if (c == '(' || c == '[') {
      open.push_back(c);
    } else if (c == ')' || c == ']') {
      const char expected = c == ')' ? '(' : '[';
      if (open.empty() || open.back() != expected) {
        return std::string("unexpected '") + c + "'";
      }
      open.pop_back();
    }
  }
  if (!open.empty()) return std::string("unclosed '") + open.back() + "'";
  return std::nullopt;
}

}  // namespace

Expected<EvalOptions> ParseEvalArguments(const std::vector<std::string>& args) {
  EvalOptions options;
  auto rule_files = ArgumentParser()
                        .Flag("--all", &options.all)
                        .Flag("--json", &options.json)
                        .Flag("--help", &options.help, "-h")
                        .Value("--why", &options.why)
                        .Value("--obs", &options.observation_file)
                        .Value("--nmr-dir", &options.nmr_dir)
                        .PositiveInteger("--max", &options.max_extensions)
                        .Parse(args);
  if (!rule_files) return Unexpected(rule_files.error());
  options.rule_files = std::move(*rule_files);
  if (!options.help && options.rule_files.empty()) {
    return UsageError("no rule file given");
  }
  return options;
}

std::string EvalUsage(std::string_view program) {
  std::ostringstream out;
  out << "usage: " << program
      << " [--all] [--json] [--why LITERAL] [--obs FILE] [--max N]\n"
         "       [--nmr-dir DIR] RULEFILE...\n"
         "Evaluates the rule files as one default theory against the\n"
         "observations of FILE (one literal per line, '%' comments) and\n"
         "prints the priority extension (--all: every extension, at most N,\n"
         "default 64), its applied and blocked defaults and the cost.\n"
         "  --why LITERAL  print the derivation of LITERAL\n"
         "  --json         print one JSON object instead of text\n"
         "  --nmr-dir DIR  the engine's Prolog modules (rules/nmr)\n"
         "Exit codes: 0 ok, 1 usage, 2 load or parse error, 3 inconsistent\n"
         "observations, 4 engine error or --why literal not derived.\n";
  return out.str();
}

std::string ResolveNmrDir(const EvalOptions& options,
                          const std::string& executable,
                          const std::string& build_default) {
  if (options.nmr_dir) return *options.nmr_dir;
  std::error_code ec;
  // Installed: <prefix>/lib/nmr_deliberation/nmr_eval and
  // <prefix>/share/nmr_deliberation/rules/nmr.
  const std::filesystem::path exe =
      std::filesystem::weakly_canonical(executable, ec);
  if (!ec) {
    const std::filesystem::path installed =
        exe.parent_path().parent_path().parent_path() / "share" /
        "nmr_deliberation" / "rules" / "nmr";
    if (std::filesystem::is_directory(installed, ec)) {
      return installed.string();
    }
  }
  return build_default;
}

Expected<std::vector<ObservationLine>> ParseObservations(
    std::string_view text, const std::string& file_name) {
  std::vector<ObservationLine> lines;
  int number = 0;
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    ++number;
    const std::string_view raw = text.substr(start, end - start);
    start = end + 1;
    auto error = [&](const std::string& why) {
      return Unexpected(ErrorCode::kSyntax,
                        file_name + ":" + std::to_string(number) + ": " + why);
    };
    if (const auto offset = InvalidUtf8Offset(raw)) {
      return error(DescribeInvalidUtf8(raw, *offset) +
                   "; observation files are UTF-8");
    }
    const std::optional<std::string> content = StripComment(raw);
    if (!content) return error("unclosed quote");
    std::string literal = Trim(*content);
    if (literal.empty()) {
      if (end == text.size()) break;
      continue;
    }
    if (literal.back() == '.')
      literal = Trim(literal.substr(0, literal.size() - 1));
    if (literal.empty()) return error("a '.' without a literal");
    if (const auto problem = BracketProblem(literal)) {
      return error(*problem + " in '" + literal + "'");
    }
    const std::size_t body = literal[0] == '~' ? 1 : 0;
    const std::string atom = Trim(literal.substr(body));
    if (atom.empty() || !(std::islower(static_cast<unsigned char>(atom[0])) ||
                          atom[0] == '\'')) {
      return error("'" + literal +
                   "' is not a literal (p(a) or ~p(a), starting with a "
                   "lower-case name)");
    }
    lines.push_back({literal, number});
    if (end == text.size()) break;
  }
  return lines;
}

Expected<std::vector<ObservationLine>> ReadObservationFile(
    const std::string& path) {
  std::error_code ignored;
  if (std::filesystem::is_directory(path, ignored)) {
    return Unexpected(ErrorCode::kIo,
                      path +
                          ": cannot read the observation file: a "
                          "directory, not a file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    return Unexpected(ErrorCode::kIo,
                      path + ": cannot read the observation file");
  }
  std::ostringstream text;
  text << in.rdbuf();
  return ParseObservations(text.str(), path);
}

}  // namespace nmr_deliberation::reasoning
