// The `ffplan` command line, FF-compatible:
//
//   ffplan -o DOMAIN -f PROBLEM [-E] [-A] [-t SECONDS] [-M MIB] [-P STATES]
//          [-B greedy|wastar]
//   ffplan [-t SECONDS] --validate DOMAIN PROBLEM PLANFILE
//
// prints what FF 2.3 prints ("ff: found legal plan as follows", "step    0:
// ACTION ARG ...", "ff: goal can be simplified to TRUE. The empty plan solves
// it", "ff: goal can be simplified to FALSE. No plan will solve it", "best
// first search space empty! problem proven unsolvable.", the "time spent"
// statistics) and exits with one of the codes below.
#ifndef NMR_DELIBERATION_PLANNING_FFPLAN_H_
#define NMR_DELIBERATION_PLANNING_FFPLAN_H_

#include <cstddef>
#include <cstdio>

namespace nmr_deliberation::planning {

enum FfplanExit {
  kExitPlan = 0,         // a plan, or the goal already holds; --validate: valid
  kExitUsage = 1,        // bad command line
  kExitInputError = 2,   // domain/problem (or plan file) unreadable or wrong
  kExitUnsolvable = 3,   // proven unsolvable
  kExitTimeout = 4,      // -t reached
  kExitInternal = 5,     // out of memory (-M reached), or a failure this
                         // program does not expect
  kExitPlanInvalid = 6,  // --validate: the plan does not solve the problem
};

// -M's default: the memory grounding may hold, in MiB.
inline constexpr size_t kDefaultGroundingMib = 4096;

// Runs ffplan on `argv`, printing to `out` (the plan, statistics) and `err`
// (error messages). Returns the exit code. With `watchdog` (the ffplan
// executable), -t is also enforced by SIGALRM half a second after the limit
// (the process then writes "ff: time limit of T seconds reached, no plan
// found" to stderr and exits 4, whatever it was doing); without it (a
// caller that plans in its own process), parsing is not interrupted.
int RunFfplan(int argc, const char* const* argv, std::FILE* out, std::FILE* err,
              bool watchdog = false);

}  // namespace nmr_deliberation::planning

#endif  // NMR_DELIBERATION_PLANNING_FFPLAN_H_
