// The planner as the cycle sees it: a problem text in, a plan or the reason
// there is none out.
#ifndef NMR_DELIBERATION_DECISION_PLANNER_H_
#define NMR_DELIBERATION_DECISION_PLANNER_H_

#include <chrono>
#include <string>
#include <vector>

#include "nmr_deliberation/common/expected.h"
#include "nmr_deliberation/planning/planner_client.h"

namespace nmr_deliberation::decision {

// How the cycle runs its planner (the node's ~planner_mode; see
// ResolvePlannerMode): ffplan_serve kept running (SessionPlanner), or a
// fresh process per cycle (ProcessPlanner).
enum class PlannerMode { kSession, kProcess };
// "session" or "process": the parameter's and the trace's word.
const char* PlannerModeName(PlannerMode mode);

class Planner {
 public:
  virtual ~Planner() = default;
  // Errors: kTimeout, kUnsolvable, anything else is a failed planner.
  virtual Expected<planning::Plan> Solve(const std::string& problem_pddl) = 0;
};

// Runs an external planner with planning::RunPlanner.
class ProcessPlanner : public Planner {
 public:
  // `command` is an argv with {domain} and {problem} placeholders.
  ProcessPlanner(std::vector<std::string> command, std::string domain_file,
                 std::chrono::milliseconds timeout);
  Expected<planning::Plan> Solve(const std::string& problem_pddl) override;

 private:
  std::vector<std::string> command_;
  std::string domain_file_;
  std::chrono::milliseconds timeout_;
};

}  // namespace nmr_deliberation::decision

#endif  // NMR_DELIBERATION_DECISION_PLANNER_H_
