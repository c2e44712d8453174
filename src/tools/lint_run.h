// nmr_lint: static checks of rule files for their designers (doc/
// rule_designers.md). The command line, the run and the report.
#ifndef NMR_DELIBERATION_SRC_TOOLS_LINT_RUN_H_
#define NMR_DELIBERATION_SRC_TOOLS_LINT_RUN_H_

#include <ostream>
#include <string>
#include <vector>

namespace nmr_deliberation::tools {

// Exit codes of nmr_lint, in increasing order of gravity of the findings.
enum class LintExit : int {
  kClean = 0,        // no finding (allowed ones aside)
  kWarnings = 1,     // warnings, no error
  kErrors = 2,       // at least one error
  kUsage = 3,        // bad command line
  kLoadError = 4,    // a rule, contract or domain file does not load
  kEngineError = 5,  // the engine could not start or failed
};

// Runs nmr_lint on argv[1..]; `nmr_dir_default` is where the engine's
// Prolog is when --nmr-dir is not given. Returns the exit code.
int RunLint(const std::vector<std::string>& args,
            const std::string& nmr_dir_default, std::ostream& out,
            std::ostream& err);

}  // namespace nmr_deliberation::tools

#endif  // NMR_DELIBERATION_SRC_TOOLS_LINT_RUN_H_
