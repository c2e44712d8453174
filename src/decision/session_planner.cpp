#include "nmr_deliberation/decision/session_planner.h"

#include <utility>

namespace nmr_deliberation::decision {

SessionPlanner::SessionPlanner(std::vector<std::string> server,
                               std::vector<std::string> arguments,
                               std::string domain_file,
                               std::chrono::milliseconds timeout)
    : session_(std::move(server), std::move(arguments)),
      domain_file_(std::move(domain_file)),
      timeout_(timeout) {}

Expected<planning::Plan> SessionPlanner::Solve(
    const std::string& problem_pddl) {
  return session_.Solve(domain_file_, problem_pddl, timeout_);
}

}  // namespace nmr_deliberation::decision
