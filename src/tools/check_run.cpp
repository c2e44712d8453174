#include "check_run.h"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <optional>
#include <sstream>
#include <utility>

#include "check_space.h"
#include "eval_report.h"
#include "nmr_deliberation/common/arguments.h"
#include "nmr_deliberation/contract/contract.h"
#include "nmr_deliberation/decision/mission.h"
#include "nmr_deliberation/reasoning/derivation_text.h"
#include "nmr_deliberation/reasoning/engine.h"

namespace nmr_deliberation::tools {
namespace {

using reasoning::JsonString;
using reasoning::PropertyResult;

struct Options {
  bool json = false;
  bool help = false;
  std::optional<std::string> contract;
  std::optional<std::string> properties;
  std::optional<std::string> mission;
  std::optional<std::string> nmr_dir;
  std::optional<std::string> counterexample_dir;
  reasoning::CheckOptions check;
  std::vector<std::string> rule_files;
};

constexpr const char* kUsage =
    "usage: nmr_check [--json] --contract FILE --properties FILE "
    "--mission FILE\n"
    "                 [--all-extensions] [--brute-force] [--no-builtins]\n"
    "                 [--max-cases N] [--counterexamples DIR] [--nmr-dir DIR]\n"
    "                 RULEFILE...\n"
    "Decides each property (Label :: Body -> Head) and the built-in checks\n"
    "over every observation the skill layer can send, in the priority\n"
    "extension (--all-extensions: in every extension). --brute-force\n"
    "evaluates every case, without pruning (small spaces only);\n"
    "--no-builtins decides the file's properties only.\n"
    "exit: 0 all hold, 1 one fails, 2 one is undecided, 3 bad command line,\n"
    "      4 a file does not load, 5 the engine failed\n";

Expected<Options> ParseArguments(const std::vector<std::string>& args) {
  Options options;
  auto rule_files =
      ArgumentParser()
          .Flag("--json", &options.json)
          .Flag("--all-extensions", &options.check.all_extensions)
          .Flag("--brute-force", &options.check.brute_force)
          .Flag("--no-builtins", &options.check.no_builtins)
          .Flag("--help", &options.help, "-h")
          .Value("--contract", &options.contract)
          .Value("--properties", &options.properties)
          .Value("--mission", &options.mission)
          .Value("--nmr-dir", &options.nmr_dir)
          .Value("--counterexamples", &options.counterexample_dir)
          .PositiveInteger("--max-cases", &options.check.max_cases)
          .Parse(args);
  if (!rule_files) return Unexpected(rule_files.error());
  options.rule_files = std::move(*rule_files);
  if (options.help) return options;
  if (options.rule_files.empty()) {
    return Unexpected(ErrorCode::kInvalidArgument, "no rule file given");
  }
  for (auto [value, name] : {std::pair{&options.contract, "--contract"},
                             std::pair{&options.properties, "--properties"},
                             std::pair{&options.mission, "--mission"}}) {
    if (!*value) {
      return Unexpected(ErrorCode::kInvalidArgument,
                        std::string(name) + " FILE is required");
    }
  }
  return options;
}

std::string Count(double n) {
  std::ostringstream out;
  if (n < 1e15) {
    out << static_cast<unsigned long long>(std::llround(n));
  } else {
    out << std::setprecision(3) << n;
  }
  return out.str();
}

// The observation file of a counterexample: the mission's facts, the
// observations and what the cycle added, as nmr_eval --obs reads them.
std::string ObservationFile(const PropertyResult& result,
                            const reasoning::Counterexample& cx,
                            const std::vector<std::string>& static_facts) {
  std::ostringstream out;
  out << "% counterexample of " << result.label << " (nmr_check)\n"
      << "% mission facts\n";
  for (const auto& l : static_facts) out << l << "\n";
  out << "% observations\n";
  for (const auto& l : cx.observations) out << l << "\n";
  if (!cx.extra.empty()) out << "% added by the cycle\n";
  for (const auto& l : cx.extra) out << l << "\n";
  return out.str();
}

// The derivations of the offending literals in the counterexample's
// extension (or of the clash, when the observations are inconsistent).
std::string Why(reasoning::Engine& engine,
                const reasoning::Counterexample& cx) {
  std::vector<std::string> observations = cx.observations;
  observations.insert(observations.end(), cx.extra.begin(), cx.extra.end());
  std::ostringstream out;
  if (auto ok = engine.SetObservations(observations); !ok) {
    return "  (" + ok.error().message + ")\n";
  }
  auto extension = engine.ComputeExtension();
  if (!extension) return "  (" + extension.error().message + ")\n";
  if (extension->inconsistency) {
    out << "  inconsistent observations:\n"
        << reasoning::FormatDerivation(extension->inconsistency->positive, 4)
        << reasoning::FormatDerivation(extension->inconsistency->negative, 4);
    return out.str();
  }
  for (const auto& literal : cx.offending) {
    auto derivation = engine.Explain(literal);
    if (derivation) {
      out << reasoning::FormatDerivation(*derivation, 4);
    } else {
      out << "    " << literal << ": " << derivation.error().message << "\n";
    }
  }
  return out.str();
}

std::string Where(const PropertyResult& r) {
  return r.file == "builtin" ? "built-in"
                             : r.file + ":" + std::to_string(r.line);
}

}  // namespace

// Cognitive complexity 65: loading, checking and reporting in one function.
// NOLINTNEXTLINE(readability-function-cognitive-complexity)
int RunCheck(const std::vector<std::string>& args,
             const std::string& nmr_dir_default, std::ostream& out,
             std::ostream& err) {
  auto options = ParseArguments(args);
  if (!options) {
    err << "nmr_check: " << options.error().message << "\n" << kUsage;
    return static_cast<int>(CheckExit::kUsage);
  }
  if (options->help) {
    out << kUsage;
    return static_cast<int>(CheckExit::kHolds);
  }
  auto contract = contract::LoadContract(*options->contract);
  if (!contract) {
    err << "nmr_check: " << contract.error().message << "\n";
    return static_cast<int>(CheckExit::kLoadError);
  }
  auto mission = decision::LoadMission(*options->mission);
  if (!mission) {
    err << "nmr_check: " << mission.error().message << "\n";
    return static_cast<int>(CheckExit::kLoadError);
  }
  auto space = CheckSpace(*contract, *mission);
  if (!space) {
    err << "nmr_check: " << space.error().message << "\n";
    return static_cast<int>(CheckExit::kLoadError);
  }
  reasoning::EngineOptions engine_options;
  engine_options.nmr_dir = options->nmr_dir.value_or(nmr_dir_default);
  auto created = reasoning::Engine::Create(engine_options);
  if (!created) {
    err << "nmr_check: " << created.error().message << "\n";
    return static_cast<int>(CheckExit::kEngineError);
  }
  reasoning::Engine& engine = **created;
  auto is_load_error = [](const Error& e) {
    return e.code == ErrorCode::kSyntax || e.code == ErrorCode::kSemantic ||
           e.code == ErrorCode::kIo;
  };
  auto theory = engine.LoadTheory(options->rule_files);
  if (!theory) {
    err << theory.error().message << "\n";
    return static_cast<int>(is_load_error(theory.error())
                                ? CheckExit::kLoadError
                                : CheckExit::kEngineError);
  }
  const std::vector<std::string> static_facts = mission->Facts();
  if (auto ok = engine.SetStaticFacts(static_facts); !ok) {
    err << "nmr_check: " << ok.error().message << "\n";
    return static_cast<int>(CheckExit::kEngineError);
  }
  const auto start = std::chrono::steady_clock::now();
  auto results = engine.CheckProperties(
      options->rule_files, *options->properties, *space, options->check);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
          .count();
  if (!results) {
    err << results.error().message << "\n";
    return static_cast<int>(is_load_error(results.error())
                                ? CheckExit::kLoadError
                                : CheckExit::kEngineError);
  }
  CheckExit exit = CheckExit::kHolds;
  std::uint64_t evaluated = 0;
  for (const auto& r : *results) {
    evaluated += r.evaluated;
    if (r.verdict == "fails") exit = CheckExit::kFails;
    if (r.verdict == "undecided" && exit == CheckExit::kHolds) {
      exit = CheckExit::kUndecided;
    }
  }
  // Counterexamples: the observation file, written to --counterexamples
  // DIR if given, and the derivations of the offending literals.
  std::vector<std::vector<std::string>> files(results->size());
  std::vector<std::vector<std::string>> whys(results->size());
  for (std::size_t i = 0; i < results->size(); ++i) {
    const auto& r = (*results)[i];
    for (std::size_t k = 0; k < r.counterexamples.size(); ++k) {
      files[i].push_back(
          ObservationFile(r, r.counterexamples[k], static_facts));
      whys[i].push_back(Why(engine, r.counterexamples[k]));
      if (options->counterexample_dir) {
        const std::filesystem::path path =
            std::filesystem::path(*options->counterexample_dir) /
            (r.label + "_" + std::to_string(k + 1) + ".obs");
        std::ofstream file(path);
        file << files[i].back();
        if (!file) {
          err << "nmr_check: " << path.string() << ": cannot write\n";
          return static_cast<int>(CheckExit::kLoadError);
        }
      }
    }
  }
  if (options->json) {
    out << "{\"files\":[";
    for (std::size_t i = 0; i < options->rule_files.size(); ++i) {
      out << (i ? "," : "") << JsonString(options->rule_files[i]);
    }
    out << "],\"properties\":" << JsonString(*options->properties)
        << ",\"mission\":" << JsonString(mission->name)
        << ",\"space\":" << ((*results).empty() ? 0 : (*results)[0].space)
        << ",\"results\":[";
    for (std::size_t i = 0; i < results->size(); ++i) {
      const auto& r = (*results)[i];
      out << (i ? "," : "") << "{\"label\":" << JsonString(r.label)
          << ",\"where\":" << JsonString(Where(r))
          << ",\"verdict\":" << JsonString(r.verdict) << ",\"cone\":" << r.cone
          << ",\"pruned\":" << r.pruned << ",\"evaluated\":" << r.evaluated
          << ",\"violations\":" << r.violations;
      if (!r.why.empty()) out << ",\"why\":" << JsonString(r.why);
      out << ",\"counterexamples\":[";
      for (std::size_t k = 0; k < files[i].size(); ++k) {
        out << (k ? "," : "") << "{\"observations\":" << JsonString(files[i][k])
            << ",\"derivation\":" << JsonString(whys[i][k]) << "}";
      }
      out << "]}";
    }
    out << "],\"evaluated\":" << evaluated << ",\"seconds\":" << seconds
        << ",\"exit\":" << static_cast<int>(exit) << "}\n";
    return static_cast<int>(exit);
  }
  out << "Theory:";
  for (const auto& f : options->rule_files) out << " " << f;
  out << " (" << theory->defaults << " defaults, " << theory->w_rules
      << " W rules)\nMission: " << mission->name
      << "; contract: " << contract->name
      << "; space: " << Count(results->empty() ? 0 : (*results)[0].space)
      << " cases\n\n";
  for (std::size_t i = 0; i < results->size(); ++i) {
    const auto& r = (*results)[i];
    out << r.label << " (" << Where(r) << "): " << r.verdict;
    if (r.verdict == "fails") out << " in " << r.violations << " case(s)";
    out << "; cone " << Count(r.cone) << " cases, " << Count(r.pruned)
        << " proved without evaluation, " << r.evaluated << " evaluated\n";
    if (!r.why.empty()) out << "  " << r.why << "\n";
    for (std::size_t k = 0; k < files[i].size(); ++k) {
      out << "  counterexample " << (k + 1) << " (nmr_eval --obs FILE):\n";
      std::istringstream lines(files[i][k]);
      for (std::string line; std::getline(lines, line);) {
        out << "    " << line << "\n";
      }
      out << "  derivation (nmr_eval --why):\n" << whys[i][k];
    }
  }
  out << "\n"
      << evaluated << " cases evaluated in " << std::fixed
      << std::setprecision(1) << seconds << " s\n";
  return static_cast<int>(exit);
}

}  // namespace nmr_deliberation::tools
