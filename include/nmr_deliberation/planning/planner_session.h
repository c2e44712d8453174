// A planner kept running between problems: `ffplan_serve` (or any program
// speaking its protocol) started once, asked one problem per request.
//
// Protocol (src/planning/ffplan_serve_main.cpp): the request is one line of
// ffplan's arguments separated by tabs; the response is ffplan's stdout, the
// line "ffplan-serve: end <exit-code> <stderr-byte-count>", then that many
// bytes of ffplan's stderr. The server parses the domain and problem files
// anew for every request, so the answers are those of a fresh ffplan; what
// is saved is the start of a program (about 2-4 ms on the team's machine).
#ifndef NMR_DELIBERATION_PLANNING_PLANNER_SESSION_H_
#define NMR_DELIBERATION_PLANNING_PLANNER_SESSION_H_

#include <sys/types.h>

#include <chrono>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "nmr_deliberation/common/expected.h"
#include "nmr_deliberation/planning/planner_client.h"

namespace nmr_deliberation::planning {

// The sentinel line's first words.
inline constexpr const char* kServeEndPrefix = "ffplan-serve: end ";

class PlannerSession {
 public:
  // `server`: the server's argv (argv[0] with a '/' is a path resolved
  // against the caller's working directory, one without is looked up on
  // PATH). `arguments`: ffplan's arguments sent with every request, "{domain}"
  // and "{problem}" in any of them replaced as RunPlanner() does.
  explicit PlannerSession(std::vector<std::string> server,
                          std::vector<std::string> arguments = {
                              "-o", "{domain}", "-f", "{problem}"});
  // Stop(), then the private folder is removed.
  ~PlannerSession();
  PlannerSession(const PlannerSession&) = delete;
  PlannerSession& operator=(const PlannerSession&) = delete;

  // Writes `problem_pddl` to problem.pddl in the session's private folder
  // (made by mkdtemp under $TMPDIR or /tmp at the first call, the server's
  // working directory; the file is overwritten by every call), starts the
  // server if none runs (in a process group of its own, posix_spawn, stdin
  // a socket, stdout and stderr pipes, no other descriptor, default signal
  // dispositions), sends the request and reads the response, all before
  // `timeout` (wall clock, from the call). Its stdout part is judged by
  // ParseFfOutput(), as RunPlanner() judges a planner's output.
  //
  // Errors, as RunPlanner():
  //   kInvalidArgument  timeout not positive; an argument with a tab or a
  //                     line feed (the protocol cannot carry it).
  //   kIo               the domain file does not exist, the private folder
  //                     or problem file cannot be written.
  //   kTimeout          no complete response at the deadline: the server's
  //                     group is killed (SIGKILL) and reaped; the next call
  //                     starts a new server.
  //   kUnsolvable       the planner proved the problem unsolvable.
  //   kPlannerFailed    the server cannot be run (named); it died or broke
  //                     the protocol (the message keeps its exit status and
  //                     the tail of its own stderr; the next call starts a
  //                     new one); or ffplan's answer is not a plan (the
  //                     message keeps ffplan's exit code and stderr tail).
  //
  // The server runs on the CPU the calling thread runs on (its affinity is
  // set to that one CPU before each request where it changed), so that the
  // answer comes without waking another CPU.
  //
  // Blocks the calling thread. Not thread-safe. The caller must own the
  // reaping of its children (no SIGCHLD set to SIG_IGN, no waitpid(-1)
  // elsewhere), as for RunPlanner(). Writing to a server that died raises
  // no SIGPIPE.
  Expected<Plan> Solve(const std::string& domain_file,
                       const std::string& problem_pddl,
                       std::chrono::milliseconds timeout);

  // Closes the server's stdin (it exits 0 on end of file), waits up to
  // `grace` for it to exit, then kills its group and reaps it. Returns its
  // wait status as waitpid() gives it, or -1 when no server ran. A later
  // Solve() starts a new server.
  int Stop(std::chrono::milliseconds grace = std::chrono::milliseconds(500));

  // The running server's pid, or -1.
  pid_t server_pid() const;
  // How many servers this session has started.
  int starts() const { return starts_; }
  // The private folder; empty before the first Solve().
  std::filesystem::path folder() const;

 private:
  struct Server;
  Expected<Plan> SolveOnce(const std::vector<std::string>& request_args,
                           std::chrono::steady_clock::time_point start,
                           std::chrono::milliseconds timeout);
  Expected<void> Start();
  // Kills and reaps the server; returns "exit status N" or "killed by ...".
  std::string Discard();

  std::vector<std::string> server_argv_;
  std::vector<std::string> arguments_;
  std::string server_name_;  // for messages
  struct Folder;
  std::unique_ptr<Folder> folder_;
  std::unique_ptr<Server> server_;
  int starts_ = 0;
};

}  // namespace nmr_deliberation::planning

#endif  // NMR_DELIBERATION_PLANNING_PLANNER_SESSION_H_
