// nmr_eval: evaluates rule files against observations and prints the
// extension for a rule designer (doc/nmr_eval.md).
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "eval_options.h"
#include "eval_run.h"

// An exception that escapes (out of memory, say) is reported, not left to
// std::terminate.
int main(int argc, char** argv) try {
  using nmr_deliberation::reasoning::EvalExit;
  namespace reasoning = nmr_deliberation::reasoning;
  const std::vector<std::string> args(argv + 1, argv + argc);
  const auto options = reasoning::ParseEvalArguments(args);
  if (!options) {
    std::cerr << "nmr_eval: " << options.error().message << "\n"
              << reasoning::EvalUsage("nmr_eval");
    return static_cast<int>(EvalExit::kUsage);
  }
  if (options->help) {
    std::cout << reasoning::EvalUsage("nmr_eval");
    return static_cast<int>(EvalExit::kOk);
  }
  nmr_deliberation::reasoning::EngineOptions engine_options;
  engine_options.nmr_dir =
      reasoning::ResolveNmrDir(*options, "/proc/self/exe", NMR_DEFAULT_NMR_DIR);
  return reasoning::RunEval(*options, engine_options, std::cout, std::cerr);
} catch (const std::exception& e) {
  std::cerr << "nmr_eval: internal error: " << e.what() << "\n";
  return static_cast<int>(nmr_deliberation::reasoning::EvalExit::kEngineError);
}
