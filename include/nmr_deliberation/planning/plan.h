// A plan: the ground actions in order, as a planner answers them and as a
// plan file holds them.
#ifndef NMR_DELIBERATION_PLANNING_PLAN_H_
#define NMR_DELIBERATION_PLANNING_PLAN_H_

#include <string>
#include <string_view>
#include <vector>

#include "nmr_deliberation/common/expected.h"

namespace nmr_deliberation::planning {

struct PlanStep {
  std::string action;             // lower case, e.g. "move_to"
  std::vector<std::string> args;  // lower case, e.g. {"home", "t1_start"}
  int line = 0;                   // in the plan file, 0 if none
};

struct Plan {
  std::vector<PlanStep> steps;  // empty: the goal already holds
};

// Reads a plan: either FF's output, recognised by its "ff: ..." or "step
// 0: PICK BALL1 ROOMA LEFT" lines (the numbered lines "        1: ..." are the
// steps, every other line is ignored), or one "(action arg ...)" per line,
// optionally numbered "0: (...)" (";" starts a comment). kSyntax naming
// file and line for a malformed step and, outside FF's output, for any line
// that is not blank, a comment or exactly one step.
Expected<std::vector<PlanStep>> ParsePlan(std::string_view text,
                                          const std::string& file);

}  // namespace nmr_deliberation::planning

#endif  // NMR_DELIBERATION_PLANNING_PLAN_H_
