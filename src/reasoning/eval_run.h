// nmr_eval's work from parsed options to exit code, kept out of main() so
// that main stays a few lines.
#ifndef NMR_DELIBERATION_SRC_REASONING_EVAL_RUN_H_
#define NMR_DELIBERATION_SRC_REASONING_EVAL_RUN_H_

#include <ostream>
#include <string>

#include "eval_options.h"
#include "nmr_deliberation/reasoning/engine.h"

namespace nmr_deliberation::reasoning {

// Evaluates with an Engine made with `engine_options` and prints; returns
// the exit code (EvalExit).
int RunEval(const EvalOptions& options, const EngineOptions& engine_options,
            std::ostream& out, std::ostream& err);

}  // namespace nmr_deliberation::reasoning

#endif  // NMR_DELIBERATION_SRC_REASONING_EVAL_RUN_H_
