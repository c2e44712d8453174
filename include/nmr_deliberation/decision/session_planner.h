// The cycle's planner kept running between cycles: a planning::PlannerSession
// (ffplan_serve started once, one problem per request) behind the Planner
// interface.
#ifndef NMR_DELIBERATION_DECISION_SESSION_PLANNER_H_
#define NMR_DELIBERATION_DECISION_SESSION_PLANNER_H_

#include <chrono>
#include <memory>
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

// The PlannerMode that the node's ~planner_mode text asks for:
//   "session"  ffplan_serve, next to the package's ffplan, kept running
//              (SessionPlanner); only for the package's ffplan.
//   "process"  a fresh process per cycle (ProcessPlanner); any planner.
//   ""         the default: "session" when `planner_argv[0]` is
//              `ffplan_path` (the package's ffplan) and ffplan_serve is an
//              executable next to it, "process" otherwise.
// kInvalidArgument naming ~planner_mode for another word, or for "session"
// with another planner or no ffplan_serve.
Expected<PlannerMode> ResolvePlannerMode(
    const std::string& mode, const std::vector<std::string>& planner_argv,
    const std::string& ffplan_path);

// The ffplan_serve next to `ffplan_path` ("ffplan_serve", looked up on PATH,
// when `ffplan_path` has no folder).
std::string FfplanServePath(const std::string& ffplan_path);

// The planner of `mode`: with kSession, ffplan_serve next to
// planner_argv[0], sent planner_argv[1..] with every request.
std::unique_ptr<Planner> MakePlanner(
    PlannerMode mode, const std::vector<std::string>& planner_argv,
    const std::string& domain_file, std::chrono::milliseconds timeout);

}  // namespace nmr_deliberation::decision

#endif  // NMR_DELIBERATION_DECISION_SESSION_PLANNER_H_
