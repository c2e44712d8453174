#include "eval_run.h"

#include <memory>
#include <vector>

#include "eval_report.h"
#include "nmr_deliberation/reasoning/engine.h"

namespace nmr_deliberation::reasoning {
namespace {

int Code(EvalExit exit) { return static_cast<int>(exit); }

// Finds the observation the engine refuses, to name its line: the
// observations are set one at a time until one fails.
std::string LocateObservationError(Engine& engine,
                                   const std::vector<ObservationLine>& lines,
                                   const std::string& file,
                                   const Error& error) {
  for (const ObservationLine& line : lines) {
    Expected<void> one = engine.SetObservations({line.literal});
    if (!one) {
      return file + ":" + std::to_string(line.line) + ": " +
             one.error().message;
    }
  }
  return file + ": " + error.message;
}

}  // namespace

int RunEval(const EvalOptions& options, const EngineOptions& engine_options,
            std::ostream& out, std::ostream& err) {
  EvalReport report;
  report.all = options.all;
  report.observation_file = options.observation_file;
  std::vector<ObservationLine> lines;
  if (options.observation_file) {
    Expected<std::vector<ObservationLine>> read =
        ReadObservationFile(*options.observation_file);
    if (!read) {
      err << "nmr_eval: " << read.error().message << "\n";
      return Code(EvalExit::kLoadError);
    }
    lines = std::move(read).value();
  }
  for (const ObservationLine& line : lines) {
    report.observations.push_back(line.literal);
  }

  Expected<std::unique_ptr<Engine>> created = Engine::Create(engine_options);
  if (!created) {
    err << "nmr_eval: cannot start the engine (" << engine_options.nmr_dir
        << "): " << ToString(created.error()) << "\n";
    return Code(EvalExit::kEngineError);
  }
  Engine& engine = **created;

  Expected<TheoryInfo> theory = engine.LoadTheory(options.rule_files);
  if (!theory) {
    err << "nmr_eval: " << theory.error().message << "\n";
    return Code(theory.error().code == ErrorCode::kResource
                    ? EvalExit::kEngineError
                    : EvalExit::kLoadError);
  }
  report.theory = *theory;

  Expected<void> observed = engine.SetObservations(report.observations);
  if (!observed && observed.error().code == ErrorCode::kResource) {
    // A bound of the engine ran out on the observations as a whole: no
    // line is to blame.
    err << "nmr_eval: " << options.observation_file.value_or("-") << ": "
        << ToString(observed.error()) << "\n";
    return Code(EvalExit::kEngineError);
  }
  if (!observed) {
    err << "nmr_eval: "
        << LocateObservationError(engine, lines,
                                  options.observation_file.value_or("-"),
                                  observed.error())
        << "\n";
    return Code(EvalExit::kLoadError);
  }

  if (options.all) {
    Expected<AllExtensionsResult> all =
        engine.ComputeAllExtensions(options.max_extensions);
    if (!all) {
      err << "nmr_eval: " << ToString(all.error()) << "\n";
      return Code(EvalExit::kEngineError);
    }
    report.inconsistency = all->inconsistency;
    report.extensions = all->extensions;
    report.multiple = all->multiple;
    report.truncated = all->truncated;
    report.cost = all->cost;
  } else {
    Expected<ExtensionResult> one = engine.ComputeExtension();
    if (!one) {
      err << "nmr_eval: " << ToString(one.error()) << "\n";
      return Code(EvalExit::kEngineError);
    }
    report.inconsistency = one->inconsistency;
    report.cost = one->cost;
    if (!one->inconsistency) {
      report.extensions.push_back(one->extension);
      // Whether another extension exists, for the rule designer's note;
      // its cost is not part of the figures printed.
      Expected<AllExtensionsResult> two = engine.ComputeAllExtensions(1);
      if (two) {
        report.multiple = two->multiple;
      } else {
        report.multiple_checked = false;
        err << "nmr_eval: warning: could not look for a second extension: "
            << ToString(two.error()) << "\n";
      }
    }
  }

  int exit =
      Code(report.inconsistency ? EvalExit::kInconsistent : EvalExit::kOk);
  if (options.why && !report.inconsistency) {
    report.why_literal = *options.why;
    Expected<Derivation> why = engine.Explain(*options.why);
    if (why) {
      report.why = *why;
    } else {
      err << "nmr_eval: --why " << *options.why << ": " << why.error().message
          << "\n";
      exit = Code(EvalExit::kEngineError);
    }
  }
  out << (options.json ? FormatJson(report) : FormatText(report));
  return exit;
}

}  // namespace nmr_deliberation::reasoning
