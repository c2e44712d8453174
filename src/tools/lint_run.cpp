#include "lint_run.h"

#include <memory>
#include <optional>
#include <utility>

#include "eval_report.h"
#include "nmr_deliberation/common/arguments.h"
#include "nmr_deliberation/contract/contract.h"
#include "nmr_deliberation/planning/pddl.h"
#include "nmr_deliberation/reasoning/engine.h"
#include "vocabulary.h"

namespace nmr_deliberation::tools {
namespace {

struct LintOptions {
  bool json = false;
  bool help = false;
  std::optional<std::string> contract;
  std::optional<std::string> domain;
  std::optional<std::string> nmr_dir;
  std::vector<std::string> rule_files;
};

constexpr const char* kUsage =
    "usage: nmr_lint [--json] [--contract FILE] [--domain PDDL] "
    "[--nmr-dir DIR] RULEFILE...\n"
    "Reports, one a line as FILE:LINE: SEVERITY: label LABEL: WHAT [CHECK],\n"
    "what loads but is almost certainly wrong in the rule files.\n"
    "exit: 0 clean, 1 warnings, 2 errors, 3 bad command line,\n"
    "      4 a file does not load, 5 the engine failed\n";

Expected<LintOptions> ParseArguments(const std::vector<std::string>& args) {
  LintOptions options;
  auto rule_files = ArgumentParser()
                        .Flag("--json", &options.json)
                        .Flag("--help", &options.help, "-h")
                        .Value("--contract", &options.contract)
                        .Value("--domain", &options.domain)
                        .Value("--nmr-dir", &options.nmr_dir)
                        .Parse(args);
  if (!rule_files) return Unexpected(rule_files.error());
  options.rule_files = std::move(*rule_files);
  if (options.rule_files.empty() && !options.help) {
    return Unexpected(ErrorCode::kInvalidArgument, "no rule file given");
  }
  return options;
}

void PrintText(const std::vector<reasoning::LintFinding>& findings,
               std::ostream& out) {
  for (const auto& f : findings) {
    out << f.file << ":" << f.line << ": " << f.severity << ": label "
        << f.label << ": " << f.message << " [" << f.check << "]\n";
  }
}

void PrintJson(const std::vector<reasoning::LintFinding>& findings,
               const std::vector<std::string>& files, LintExit exit,
               std::ostream& out) {
  using reasoning::JsonString;
  out << "{\"files\":[";
  for (std::size_t i = 0; i < files.size(); ++i) {
    out << (i ? "," : "") << JsonString(files[i]);
  }
  out << "],\"findings\":[";
  for (std::size_t i = 0; i < findings.size(); ++i) {
    const auto& f = findings[i];
    out << (i ? "," : "") << "{\"file\":" << JsonString(f.file)
        << ",\"line\":" << f.line << ",\"label\":" << JsonString(f.label)
        << ",\"severity\":" << JsonString(f.severity)
        << ",\"check\":" << JsonString(f.check)
        << ",\"message\":" << JsonString(f.message) << "}";
  }
  out << "],\"exit\":" << static_cast<int>(exit) << "}\n";
}

}  // namespace

int RunLint(const std::vector<std::string>& args,
            const std::string& nmr_dir_default, std::ostream& out,
            std::ostream& err) {
  auto options = ParseArguments(args);
  if (!options) {
    err << "nmr_lint: " << options.error().message << "\n" << kUsage;
    return static_cast<int>(LintExit::kUsage);
  }
  if (options->help) {
    out << kUsage;
    return static_cast<int>(LintExit::kClean);
  }
  std::vector<std::string> vocabulary;
  if (options->contract) {
    auto contract = contract::LoadContract(*options->contract);
    if (!contract) {
      err << "nmr_lint: " << contract.error().message << "\n";
      return static_cast<int>(LintExit::kLoadError);
    }
    vocabulary = ContractVocabulary(*contract);
  }
  if (options->domain) {
    auto domain = planning::ParseDomainFile(*options->domain);
    if (!domain) {
      err << "nmr_lint: " << domain.error().message << "\n";
      return static_cast<int>(LintExit::kLoadError);
    }
    for (std::string& term : DomainVocabulary(*domain)) {
      vocabulary.push_back(std::move(term));
    }
  }
  reasoning::EngineOptions engine_options;
  engine_options.nmr_dir = options->nmr_dir.value_or(nmr_dir_default);
  auto engine = reasoning::Engine::Create(engine_options);
  if (!engine) {
    err << "nmr_lint: " << engine.error().message << "\n";
    return static_cast<int>(LintExit::kEngineError);
  }
  auto findings = (*engine)->Lint(options->rule_files, vocabulary);
  if (!findings) {
    const Error& error = findings.error();
    err << error.message << "\n";
    const bool load = error.code == ErrorCode::kSyntax ||
                      error.code == ErrorCode::kSemantic ||
                      error.code == ErrorCode::kIo;
    return static_cast<int>(load ? LintExit::kLoadError
                                 : LintExit::kEngineError);
  }
  LintExit exit = LintExit::kClean;
  for (const auto& f : *findings) {
    if (f.severity == "error") exit = LintExit::kErrors;
    if (f.severity == "warning" && exit == LintExit::kClean) {
      exit = LintExit::kWarnings;
    }
  }
  if (options->json) {
    PrintJson(*findings, options->rule_files, exit, out);
  } else {
    PrintText(*findings, out);
  }
  return static_cast<int>(exit);
}

}  // namespace nmr_deliberation::tools
