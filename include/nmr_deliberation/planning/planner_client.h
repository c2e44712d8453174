// Running a PDDL planner with FF's command line as a child process, and
// reading its answer.
#ifndef NMR_DELIBERATION_PLANNING_PLANNER_CLIENT_H_
#define NMR_DELIBERATION_PLANNING_PLANNER_CLIENT_H_

#include <chrono>
#include <string>
#include <string_view>
#include <vector>

#include "nmr_deliberation/common/expected.h"

namespace nmr_deliberation::planning {

struct PlanStep {
  std::string action;              // lower case, e.g. "move_to"
  std::vector<std::string> args;   // lower case, e.g. {"home", "t1_start"}
};

struct Plan {
  std::vector<PlanStep> steps;  // empty: the goal already holds
};

// Reads what FF (or ffplan) printed on stdout. A plan, the empty plan of a
// goal that is already true, a proven-unsolvable problem (kUnsolvable) and
// anything else (kPlannerFailed, naming what was missing) are told apart by
// the text alone, as FF's exit code does not separate them.
Expected<Plan> ParseFfOutput(std::string_view output);

// Runs `command` (argv; "{domain}" and "{problem}" in any element are
// replaced by the paths of the domain file and of a file holding
// `problem_pddl`) via fork/exec in a private temporary folder, kills it after
// `timeout` (kTimeout), and parses its output. Errors carry the exit status
// and the tail of stderr.
Expected<Plan> RunPlanner(const std::vector<std::string>& command,
                          const std::string& domain_file,
                          const std::string& problem_pddl,
                          std::chrono::milliseconds timeout);

}  // namespace nmr_deliberation::planning

#endif  // NMR_DELIBERATION_PLANNING_PLANNER_CLIENT_H_
