// nmr_eval's work from parsed options to exit code, kept out of main() so
// that main stays a few lines.
#ifndef NMR_DELIBERATION_SRC_REASONING_EVAL_RUN_H_
#define NMR_DELIBERATION_SRC_REASONING_EVAL_RUN_H_

#include <ostream>
#include <string>

#include "eval_options.h"

namespace nmr_deliberation::reasoning {

// Where the engine's Prolog modules are: --nmr-dir, else rules/nmr in the
// share folder of the package the executable is installed in, else
// `build_default` (the source tree's rules/nmr).
std::string ResolveNmrDir(const EvalOptions& options,
                          const std::string& executable,
                          const std::string& build_default);

// Evaluates and prints; returns the exit code (EvalExit).
int RunEval(const EvalOptions& options, const std::string& nmr_dir,
            std::ostream& out, std::ostream& err);

}  // namespace nmr_deliberation::reasoning

#endif  // NMR_DELIBERATION_SRC_REASONING_EVAL_RUN_H_
