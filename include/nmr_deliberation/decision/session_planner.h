// The cycle's planner kept running between cycles: a planning::PlannerSession
// (ffplan_serve started once, one problem per request) behind the Planner
// interface.
#ifndef NMR_DELIBERATION_DECISION_SESSION_PLANNER_H_
#define NMR_DELIBERATION_DECISION_SESSION_PLANNER_H_

#include <chrono>
#include <string>
#include <vector>

#include "nmr_deliberation/common/expected.h"
#include "nmr_deliberation/decision/planner.h"
#include "nmr_deliberation/planning/planner_session.h"

namespace nmr_deliberation::decision {

class SessionPlanner : public Planner {
 public:
  // `server`: the server's argv (ffplan_serve); `arguments`: ffplan's
  // arguments with {domain} and {problem} placeholders, e.g. {"-o",
  // "{domain}", "-f", "{problem}"}. The server starts at the first Solve().
  SessionPlanner(std::vector<std::string> server,
                 std::vector<std::string> arguments, std::string domain_file,
                 std::chrono::milliseconds timeout);
  Expected<planning::Plan> Solve(const std::string& problem_pddl) override;

  const planning::PlannerSession& session() const { return session_; }

 private:
  planning::PlannerSession session_;
  std::string domain_file_;
  std::chrono::milliseconds timeout_;
};

}  // namespace nmr_deliberation::decision

#endif  // NMR_DELIBERATION_DECISION_SESSION_PLANNER_H_
