// nmr_check: properties of a theory decided over every observation the
// skill layer can send (doc/rule_designers.md). The command line, the run
// and the report.
#ifndef NMR_DELIBERATION_SRC_TOOLS_CHECK_RUN_H_
#define NMR_DELIBERATION_SRC_TOOLS_CHECK_RUN_H_

#include <ostream>
#include <string>
#include <vector>

namespace nmr_deliberation::tools {

enum class CheckExit : int {
  kHolds = 0,        // every property and built-in check holds
  kFails = 1,        // at least one fails (counterexamples printed)
  kUndecided = 2,    // none fails, some could not be decided (--max-cases)
  kUsage = 3,        // bad command line
  kLoadError = 4,    // a rule, property, contract or mission file
  kEngineError = 5,  // the engine could not start or failed
};

// Runs nmr_check on argv[1..]; `nmr_dir_default` is where the engine's
// Prolog is when --nmr-dir is not given. Returns the exit code.
int RunCheck(const std::vector<std::string>& args,
             const std::string& nmr_dir_default, std::ostream& out,
             std::ostream& err);

}  // namespace nmr_deliberation::tools

#endif  // NMR_DELIBERATION_SRC_TOOLS_CHECK_RUN_H_
