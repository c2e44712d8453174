#include "nmr_deliberation/decision/session_planner.h"

#include <unistd.h>

#include <filesystem>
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

std::string FfplanServePath(const std::string& ffplan_path) {
  const std::filesystem::path folder =
      std::filesystem::path(ffplan_path).parent_path();
  return folder.empty() ? "ffplan_serve" : (folder / "ffplan_serve").string();
}

Expected<PlannerMode> ResolvePlannerMode(
    const std::string& mode, const std::vector<std::string>& planner_argv,
    const std::string& ffplan_path) {
  if (mode != "" && mode != "session" && mode != "process") {
    return Unexpected(ErrorCode::kInvalidArgument,
                      "~planner_mode: must be \"session\" or \"process\", "
                      "got \"" +
                          mode + "\"");
  }
  if (mode == "process") return PlannerMode::kProcess;
  const bool ffplan = !planner_argv.empty() && planner_argv[0] == ffplan_path;
  const std::string server = FfplanServePath(ffplan_path);
  // Without a folder, ffplan_serve is looked up on PATH when it starts.
  const bool server_ok = server.find('/') == std::string::npos ||
                         ::access(server.c_str(), X_OK) == 0;
  if (mode == "") {
    return ffplan && server_ok ? PlannerMode::kSession : PlannerMode::kProcess;
  }
  if (!ffplan) {
    return Unexpected(ErrorCode::kInvalidArgument,
                      "~planner_mode: \"session\" needs the package's ffplan "
                      "(~planner_command starting with \"ffplan\"), got '" +
                          (planner_argv.empty() ? "" : planner_argv[0]) + "'");
  }
  if (!server_ok) {
    return Unexpected(ErrorCode::kInvalidArgument,
                      "~planner_mode: \"session\" needs '" + server +
                          "', which is not an executable file");
  }
  return PlannerMode::kSession;
}

std::unique_ptr<Planner> MakePlanner(
    PlannerMode mode, const std::vector<std::string>& planner_argv,
    const std::string& domain_file, std::chrono::milliseconds timeout) {
  if (mode == PlannerMode::kSession && !planner_argv.empty()) {
    return std::make_unique<SessionPlanner>(
        std::vector<std::string>{FfplanServePath(planner_argv[0])},
        std::vector<std::string>(planner_argv.begin() + 1, planner_argv.end()),
        domain_file, timeout);
  }
  return std::make_unique<ProcessPlanner>(planner_argv, domain_file, timeout);
}

}  // namespace nmr_deliberation::decision
