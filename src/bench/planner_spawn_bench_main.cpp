// Measures what running a planner costs the caller apart from planning:
// RunPlanner() around /bin/cat (which prints a canned FF answer) and around
// /bin/true (no answer: an error, but the same work for the client), a bare
// posix_spawn + waitpid of /bin/true, and fork + exec of /bin/true for
// comparison, while the caller holds `--ballast-mb` MiB of touched memory
// (as the decision node does with SWI-Prolog's stacks). With --planner, also
// RunPlanner() around a real planner on DOMAIN and each PROBLEM (--problem
// may be repeated); with --session SERVER too, a PlannerSession around
// SERVER (ffplan_serve, started once, one problem per request) on the same
// problems, in the same order, each problem's runs interleaved with
// RunPlanner's.
//   planner_spawn_bench [--runs N] [--ballast-mb M]
//                       [--planner PATH --domain DOMAIN --problem PROBLEM...
//                        [--session SERVER]]
// Prints the median, 90th and 99th percentiles and maximum of each, in
// microseconds.
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "nmr_deliberation/planning/planner_client.h"
#include "nmr_deliberation/planning/planner_session.h"

extern char** environ;

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr const char* kAnswer =
    "\nff: found legal plan as follows\n\n"
    "step    0: MOVE_TO HOME T1_START\n"
    "        1: SURVEY_TRANSECT T1_START T1_END\n"
    "        2: GO_BOAT T1_END\n     \n\n"
    "time spent:    0.00 seconds searching, evaluating 4 states, to a max "
    "depth of 1\n               0.00 seconds total time\n";

void Report(const char* name, std::vector<double> us) {
  std::sort(us.begin(), us.end());
  const auto at = [&](double q) {
    return us[std::min(us.size() - 1, static_cast<std::size_t>(q * us.size()))];
  };
  std::printf(
      "%-52s median %8.0f us   p90 %8.0f us   p99 %8.0f us   max %8.0f us\n",
      name, at(0.5), at(0.9), at(0.99), us.back());
}

std::vector<double> Time(int runs, const std::function<bool()>& once) {
  std::vector<double> us;
  for (int i = 0; i < runs; ++i) {
    const Clock::time_point start = Clock::now();
    if (!once()) {
      std::fprintf(stderr, "planner_spawn_bench: run %d failed\n", i);
      std::exit(1);
    }
    us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - start)
                     .count());
  }
  return us;
}

bool WaitOk(pid_t pid) {
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return false;
  }
  return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

}  // namespace

int main(int argc, char** argv) {
  int runs = 200;
  long ballast_mb = 0;
  std::string planner;
  std::string planner_domain;
  std::vector<std::string> planner_problems;
  std::string session_server;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--runs" && i + 1 < argc) {
      runs = std::atoi(argv[++i]);
    } else if (arg == "--ballast-mb" && i + 1 < argc) {
      ballast_mb = std::atol(argv[++i]);
    } else if (arg == "--planner" && i + 1 < argc) {
      planner = argv[++i];
    } else if (arg == "--domain" && i + 1 < argc) {
      planner_domain = argv[++i];
    } else if (arg == "--problem" && i + 1 < argc) {
      planner_problems.push_back(argv[++i]);
    } else if (arg == "--session" && i + 1 < argc) {
      session_server = argv[++i];
    } else {
      std::fprintf(stderr,
                   "usage: planner_spawn_bench [--runs N] [--ballast-mb M] "
                   "[--planner PATH --domain DOMAIN --problem PROBLEM... "
                   "[--session SERVER]]\n");
      return 1;
    }
  }
  std::vector<std::string> problem_texts;
  for (const std::string& path : planner_problems) {
    std::ifstream in(path);
    std::ostringstream text;
    text << in.rdbuf();
    problem_texts.push_back(text.str());
    if (!in || problem_texts.back().empty()) {
      std::fprintf(stderr, "planner_spawn_bench: cannot read %s\n",
                   path.c_str());
      return 1;
    }
  }
  if (!planner.empty() &&
      (planner_problems.empty() || planner_domain.empty())) {
    std::fprintf(stderr,
                 "planner_spawn_bench: --planner needs a readable --domain "
                 "and --problem\n");
    return 1;
  }
  if (!session_server.empty() && planner.empty()) {
    std::fprintf(stderr, "planner_spawn_bench: --session needs --planner\n");
    return 1;
  }
  if (runs <= 0 || ballast_mb < 0) {
    std::fprintf(stderr, "planner_spawn_bench: bad --runs or --ballast-mb\n");
    return 1;
  }
  std::vector<char> ballast(static_cast<std::size_t>(ballast_mb) << 20);
  for (std::size_t i = 0; i < ballast.size(); i += 4096) ballast[i] = 1;

  const fs::path domain =
      fs::temp_directory_path() /
      ("planner_spawn_bench." + std::to_string(getpid()) + ".pddl");
  std::ofstream(domain) << "(define (domain bench))\n";

  std::printf("%d runs each, caller holding %ld MiB of touched memory\n", runs,
              ballast_mb);
  using nmr_deliberation::planning::RunPlanner;
  Report("RunPlanner(/bin/cat), whole call", Time(runs, [&] {
           const auto plan =
               RunPlanner({"/bin/cat", "{problem}"}, domain.string(), kAnswer,
                          std::chrono::milliseconds(10000));
           return plan.ok() && plan->steps.size() == 3;
         }));
  // The same program as the bare spawns below: the difference is the
  // client's own cost (folder, problem file, pipes, polling, cleanup).
  Report("RunPlanner(/bin/true), no answer", Time(runs, [&] {
           const auto plan = RunPlanner({"/bin/true"}, domain.string(), kAnswer,
                                        std::chrono::milliseconds(10000));
           return !plan.ok() && plan.error().code ==
                                    nmr_deliberation::ErrorCode::kPlannerFailed;
         }));
  char true_path[] = "/bin/true";
  char* true_argv[] = {true_path, nullptr};
  Report("posix_spawn + waitpid(/bin/true)", Time(runs, [&] {
           pid_t pid = -1;
           if (posix_spawn(&pid, true_path, nullptr, nullptr, true_argv,
                           environ) != 0) {
             return false;
           }
           return WaitOk(pid);
         }));
  Report("fork + exec + waitpid(/bin/true)", Time(runs, [&] {
           const pid_t pid = fork();
           if (pid == 0) {
             execv(true_path, true_argv);
             _exit(127);
           }
           return pid > 0 && WaitOk(pid);
         }));
  using nmr_deliberation::planning::PlannerSession;
  std::unique_ptr<PlannerSession> session;
  if (!session_server.empty()) {
    session = std::make_unique<PlannerSession>(
        std::vector<std::string>{session_server});
  }
  std::vector<double> all_process;
  std::vector<double> all_session;
  for (std::size_t p = 0; p < planner_problems.size(); ++p) {
    const std::string& problem_text = problem_texts[p];
    const std::string problem_name =
        fs::path(planner_problems[p]).filename().string();
    const auto run_process = [&] {
      const auto plan = RunPlanner(
          {planner, "-o", "{domain}", "-f", "{problem}"}, planner_domain,
          problem_text, std::chrono::milliseconds(60000));
      if (!plan) {
        std::fprintf(stderr, "%s\n",
                     nmr_deliberation::ToString(plan.error()).c_str());
      }
      return plan.ok();
    };
    const auto run_session = [&] {
      const auto plan = session->Solve(planner_domain, problem_text,
                                       std::chrono::milliseconds(60000));
      if (!plan) {
        std::fprintf(stderr, "%s\n",
                     nmr_deliberation::ToString(plan.error()).c_str());
      }
      return plan.ok();
    };
    std::vector<double> process_us;
    std::vector<double> session_us;
    if (session) {
      // The server starts on the first call: not counted.
      if (p == 0 && !run_session()) return 1;
      // One run of each in turn, so that both see the same machine load.
      for (int i = 0; i < runs; ++i) {
        std::vector<double> one = Time(1, run_process);
        process_us.push_back(one.front());
        one = Time(1, run_session);
        session_us.push_back(one.front());
      }
    } else {
      process_us = Time(runs, run_process);
    }
    const std::string name = "RunPlanner(" +
                             fs::path(planner).filename().string() + " on " +
                             problem_name + ")";
    all_process.insert(all_process.end(), process_us.begin(), process_us.end());
    Report(name.c_str(), process_us);
    if (session) {
      const std::string session_name =
          "PlannerSession(" + fs::path(session_server).filename().string() +
          " on " + problem_name + ")";
      all_session.insert(all_session.end(), session_us.begin(),
                         session_us.end());
      Report(session_name.c_str(), session_us);
    }
  }
  if (planner_problems.size() > 1) {
    Report("RunPlanner, all problems", all_process);
    if (session) Report("PlannerSession, all problems", all_session);
  }
  if (session) {
    std::printf("PlannerSession: %d server start(s)\n", session->starts());
  }
  fs::remove(domain);
  return 0;
}
