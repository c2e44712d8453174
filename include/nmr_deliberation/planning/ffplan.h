// The `ffplan` command line, FF-compatible:
//
//   ffplan -o DOMAIN -f PROBLEM [-E] [-A] [-t SECONDS] [-P STATES]
//          [-B greedy|wastar]
//   ffplan --validate DOMAIN PROBLEM PLANFILE
//
// prints what FF 2.3 prints ("ff: found legal plan as follows", "step    0:
// ACTION ARG ...", "ff: goal can be simplified to TRUE. The empty plan solves
// it", "ff: goal can be simplified to FALSE. No plan will solve it", "best
// first search space empty! problem proven unsolvable.", the "time spent"
// statistics) and exits with one of the codes below.
#ifndef NMR_DELIBERATION_PLANNING_FFPLAN_H_
#define NMR_DELIBERATION_PLANNING_FFPLAN_H_

#include <cstdio>

namespace nmr_deliberation::planning {

enum FfplanExit {
  kExitPlan = 0,         // a plan, or the goal already holds; --validate: valid
  kExitUsage = 1,        // bad command line
  kExitInputError = 2,   // domain/problem (or plan file) unreadable or wrong
  kExitUnsolvable = 3,   // proven unsolvable
  kExitTimeout = 4,      // -t reached
  kExitInternal = 5,     // a failure this program does not expect
  kExitPlanInvalid = 6,  // --validate: the plan does not solve the problem
};

// Runs ffplan on `argv`, printing to `out` (the plan, statistics) and `err`
// (error messages). Returns the exit code.
int RunFfplan(int argc, const char* const* argv, std::FILE* out,
              std::FILE* err);

}  // namespace nmr_deliberation::planning

#endif  // NMR_DELIBERATION_PLANNING_FFPLAN_H_
