// Process plumbing shared by the planner client (RunPlanner) and the planner
// session (PlannerSession): descriptors, a private folder, a child leading
// its own process group, non-blocking reads of its output, and posix_spawn.
// Internal to the planning layer's client libraries; not installed.
#ifndef NMR_DELIBERATION_PLANNING_CHILD_PROCESS_H_
#define NMR_DELIBERATION_PLANNING_CHILD_PROCESS_H_

#include <sys/types.h>

#include <chrono>
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "nmr_deliberation/common/expected.h"
#include "nmr_deliberation/common/private_dir.h"

namespace nmr_deliberation::planning::internal {

// How much of a planner's stderr an error message keeps.
constexpr std::size_t kStderrTailBytes = 2000;
// A planner printing more than this on stdout is misbehaving.
constexpr std::size_t kMaxStdoutBytes = std::size_t{64} << 20;

std::string_view Trim(std::string_view s);
std::string ErrnoText(int err);
// "SIGSEGV", or "signal N".
std::string SignalName(int sig);
long long MillisecondsSince(std::chrono::steady_clock::time_point start);

class UniqueFd {
 public:
  UniqueFd() = default;
  explicit UniqueFd(int fd) : fd_(fd) {}
  UniqueFd(UniqueFd&& other) noexcept : fd_(std::exchange(other.fd_, -1)) {}
  UniqueFd& operator=(UniqueFd&& other) noexcept {
    Reset(std::exchange(other.fd_, -1));
    return *this;
  }
  UniqueFd(const UniqueFd&) = delete;
  UniqueFd& operator=(const UniqueFd&) = delete;
  ~UniqueFd() { Reset(); }

  int get() const { return fd_; }
  bool valid() const { return fd_ >= 0; }
  void Reset(int fd = -1);
  // Gives up ownership: the caller closes the descriptor.
  int Release() { return std::exchange(fd_, -1); }

 private:
  int fd_ = -1;
};

// The private folder of each planner call (common/private_dir.h).
using nmr_deliberation::PrivateDir;

// Owns a spawned child that leads its own process group: unless Reap() ran,
// the destructor kills the group and reaps the child.
class Child {
 public:
  explicit Child(pid_t pid) : pid_(pid) {}
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;
  ~Child();

  pid_t pid() const { return pid_; }
  // SIGKILL to the whole group. Safe while the child is unreaped: its pid,
  // hence the group id, cannot be reused before.
  void KillGroup() const;
  // Has the child exited? Does not reap it.
  bool Exited() const;
  // Blocks until the child is reaped; returns errno on failure.
  int Reap(int* status);
  bool reaped() const { return reaped_; }

 private:
  pid_t pid_;
  bool reaped_ = false;
};

// A child's output pipe, read without blocking.
struct Stream {
  UniqueFd fd;
  std::string data;
  bool eof = false;
  bool dropped = false;  // the front of `data` was dropped (keep_tail only)
};

// Reads what is available on `stream` now. With `keep_tail`, only the last
// kStderrTailBytes or more are kept; otherwise returns false once the data
// exceeds kMaxStdoutBytes.
bool Drain(Stream* stream, bool keep_tail);

// "stderr: " and the last kStderrTailBytes of `text` from a line start where
// possible ("..." in front when cut), or "stderr empty".
std::string StderrTail(std::string_view text, bool dropped = false);
inline std::string StderrTail(const Stream& err) {
  return StderrTail(err.data, err.dropped);
}

// Starts `argv` (argv[0] with a '/' is a path, one without is looked up on
// PATH) with posix_spawn in a process group of its own, with default signal
// dispositions, an empty signal mask, the three standard descriptors from
// `stdin_fd` (-1: /dev/null), `stdout_fd` and `stderr_fd`, no other
// inherited descriptor, and `cwd` as working directory. Returns the pid, or
// kInternal (setup) / kPlannerFailed (the program cannot be run, named).
Expected<pid_t> SpawnInOwnGroup(const std::vector<std::string>& argv,
                                int stdin_fd, int stdout_fd, int stderr_fd,
                                const std::filesystem::path& cwd);

// Sets O_NONBLOCK on `fd`.
void SetNonBlocking(int fd);

// A descriptor readable once `pid` exits (pidfd, Linux 5.3), or an invalid
// one where the kernel has none.
UniqueFd OpenPidFd(pid_t pid);

}  // namespace nmr_deliberation::planning::internal

#endif  // NMR_DELIBERATION_PLANNING_CHILD_PROCESS_H_
