#include "nmr_deliberation/decision/planner.h"

#include <utility>

namespace nmr_deliberation::decision {

const char* PlannerModeName(PlannerMode mode) {
  switch (mode) {
    case PlannerMode::kSession:
      return "session";
    case PlannerMode::kProcess:
      return "process";
  }
  return "unknown";
}

ProcessPlanner::ProcessPlanner(std::vector<std::string> command,
                               std::string domain_file,
                               std::chrono::milliseconds timeout)
    : command_(std::move(command)),
      domain_file_(std::move(domain_file)),
      timeout_(timeout) {}

Expected<planning::Plan> ProcessPlanner::Solve(
    const std::string& problem_pddl) {
  return planning::RunPlanner(command_, domain_file_, problem_pddl, timeout_);
}

}  // namespace nmr_deliberation::decision
