// Running a PDDL planner with FF's command line as a child process, and
// reading its answer.
#ifndef NMR_DELIBERATION_PLANNING_PLANNER_CLIENT_H_
#define NMR_DELIBERATION_PLANNING_PLANNER_CLIENT_H_

#include <chrono>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "nmr_deliberation/common/expected.h"
#include "nmr_deliberation/planning/plan.h"

namespace nmr_deliberation::planning {

// Reads what FF 2.3 (or ffplan) printed on stdout. The answer is judged by
// the text alone, as FF's exit code does not separate success from failure
// (FF exits 1 on a goal that simplifies to TRUE and 0 on a proven-unsolvable
// problem). Lines are compared after trimming blanks; anything before or
// between the lines below (parsing messages, search progress) is ignored.
//
// A plan: the line
//     ff: found legal plan as follows
// then, after blank lines, the steps, numbered from 0 with no gap:
//     step    0: PICK BALL4 ROOMA LEFT
//             1: MOVE ROOMA ROOMB
// ended by a blank line (FF prints five spaces), and FF's statistics block
// after it:
//     time spent:    0.00 seconds instantiating 36 easy, 0 hard ...
//                    0.00 seconds searching, evaluating 16 states, ...
// A goal true in the initial state prints "step " with no number and no
// step. Names are returned in lower case. A plan whose list or statistics
// block is missing (truncated output), whose numbering is not 0, 1, 2, ...,
// or whose step has no action name is kPlannerFailed.
//
// The empty plan:
//     ff: goal can be simplified to TRUE. The empty plan solves it
// kUnsolvable, with the line in the message:
//     ff: goal can be simplified to FALSE. No plan will solve it
//     best first search space empty! problem proven unsolvable.
// Anything else (a syntax-error report, garbage, empty output, two
// contradicting answers) is kPlannerFailed, naming what was missing.
Expected<Plan> ParseFfOutput(std::string_view output);

// What a program printed and how it ended (RunProgram).
struct ProgramOutput {
  std::string program;       // argv[0], made absolute when it holds a '/'
  int exit_status = -1;      // its exit code
  std::string out;           // all of stdout
  std::string err;           // the tail of stderr (see err_dropped)
  bool err_dropped = false;  // the front of stderr was dropped
};

// Runs `argv` (never a shell) as RunPlanner runs a planner: posix_spawn, a
// process group of its own, default signal dispositions, stdin from
// /dev/null, stdout and stderr to pipes, `cwd` as working directory, killed
// with its group at `timeout`. `role` names the program in messages
// ("planner", "validator"). Errors: kInvalidArgument (empty argv, timeout
// not positive), kTimeout, kPlannerFailed (not runnable, killed by a
// signal, more than 64 MiB on stdout), kIo and kInternal (the plumbing).
// Any exit code is a result, not an error.
Expected<ProgramOutput> RunProgram(const std::vector<std::string>& argv,
                                   const std::filesystem::path& cwd,
                                   std::chrono::milliseconds timeout,
                                   const std::string& role);

// Runs `command` (an argv, never a shell; "{domain}" and "{problem}" in any
// element are replaced by the absolute paths of `domain_file` and of a file
// holding `problem_pddl`) and parses its stdout with ParseFfOutput().
//
// The child is started with posix_spawn (no copy of the caller's memory),
// in a process group of its own, with default signal dispositions, an empty
// signal mask, stdin from /dev/null, stdout and stderr to pipes, no other
// inherited descriptor, and as working directory a private folder made by
// mkdtemp under $TMPDIR (or /tmp) holding problem.pddl; the folder and all
// it holds are removed before returning, on every path. A command[0] with a
// '/' is resolved against the caller's working directory, one without is
// looked up on PATH; other relative arguments are relative to the private
// folder.
//
// Errors:
//   kInvalidArgument  empty command, timeout not positive.
//   kIo               the domain file does not exist, the private folder or
//                     problem file cannot be written.
//   kTimeout          the planner still ran at the deadline: its whole group
//                     is killed (SIGKILL) and reaped; says after how long.
//   kUnsolvable       the planner proved the problem unsolvable.
//   kPlannerFailed    the executable is missing or not runnable (named), it
//                     died of a signal, or printed no complete answer; the
//                     message keeps the exit status and the tail of stderr.
//
// The call blocks the calling thread and must own the reaping of its child:
// a SIGCHLD disposition of SIG_IGN, or another thread's waitpid(-1), makes
// it fail with kInternal.
Expected<Plan> RunPlanner(const std::vector<std::string>& command,
                          const std::string& domain_file,
                          const std::string& problem_pddl,
                          std::chrono::milliseconds timeout);

}  // namespace nmr_deliberation::planning

#endif  // NMR_DELIBERATION_PLANNING_PLANNER_CLIENT_H_
