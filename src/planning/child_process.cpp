#include "child_process.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <system_error>

extern char** environ;

namespace nmr_deliberation::planning::internal {
namespace {

namespace fs = std::filesystem;

// posix_spawn attributes and file actions, destroyed on every path.
struct SpawnSetup {
  posix_spawnattr_t attr;
  posix_spawn_file_actions_t actions;
  bool attr_ok = false;
  bool actions_ok = false;
  ~SpawnSetup() {
    if (attr_ok) posix_spawnattr_destroy(&attr);
    if (actions_ok) posix_spawn_file_actions_destroy(&actions);
  }
};

}  // namespace

std::string_view Trim(std::string_view s) {
  const auto blank = [](char c) {
    return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' ||
           c == '\v';
  };
  while (!s.empty() && blank(s.front())) s.remove_prefix(1);
  while (!s.empty() && blank(s.back())) s.remove_suffix(1);
  return s;
}

std::string ErrnoText(int err) {
  return std::error_code(err, std::generic_category()).message();
}

std::string SignalName(int sig) {
  const char* abbrev = sigabbrev_np(sig);
  return abbrev != nullptr ? "SIG" + std::string(abbrev)
                           : "signal " + std::to_string(sig);
}

long long MillisecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration_cast<std::chrono::milliseconds>(
             std::chrono::steady_clock::now() - start)
      .count();
}

void UniqueFd::Reset(int fd) {
  if (fd_ >= 0) ::close(fd_);
  fd_ = fd;
}

Child::~Child() {
  if (!reaped_) {
    KillGroup();
    int status = 0;
    Reap(&status);
  }
}

void Child::KillGroup() const {
  if (::kill(-pid_, SIGKILL) != 0) ::kill(pid_, SIGKILL);
}

bool Child::Exited() const {
  siginfo_t info;
  std::memset(&info, 0, sizeof info);
  if (::waitid(P_PID, static_cast<id_t>(pid_), &info,
               WEXITED | WNOHANG | WNOWAIT) != 0) {
    return errno == ECHILD;  // gone already: Reap() reports it.
  }
  return info.si_pid == pid_;
}

int Child::Reap(int* status) {
  while (::waitpid(pid_, status, 0) < 0) {
    if (errno != EINTR) {
      reaped_ = true;
      return errno;
    }
  }
  reaped_ = true;
  return 0;
}

bool Drain(Stream* stream, bool keep_tail) {
  std::array<char, 65536> buffer;
  while (stream->fd.valid()) {
    const ssize_t n = ::read(stream->fd.get(), buffer.data(), buffer.size());
    if (n > 0) {
      stream->data.append(buffer.data(), static_cast<std::size_t>(n));
      if (keep_tail && stream->data.size() > 2 * kStderrTailBytes) {
        stream->data.erase(0, stream->data.size() - kStderrTailBytes);
        stream->dropped = true;
      }
      if (!keep_tail && stream->data.size() > kMaxStdoutBytes) return false;
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) return true;
    stream->eof = true;  // end of file, or an error: nothing more to read
    stream->fd.Reset();
  }
  return true;
}

std::string StderrTail(std::string_view text, bool dropped) {
  std::string_view tail = Trim(text);
  if (tail.empty()) return "stderr empty";
  std::string prefix;
  if (dropped || tail.size() > kStderrTailBytes) {
    if (tail.size() > kStderrTailBytes) {
      tail.remove_prefix(tail.size() - kStderrTailBytes);
    }
    const std::size_t nl = tail.find('\n');
    if (nl != std::string_view::npos && nl + 1 < tail.size()) {
      tail.remove_prefix(nl + 1);
    }
    prefix = "...";
  }
  return "stderr: " + prefix + std::string(tail);
}

Expected<pid_t> SpawnInOwnGroup(const std::vector<std::string>& argv_in,
                                int stdin_fd, int stdout_fd, int stderr_fd,
                                const fs::path& cwd) {
  if (argv_in.empty() || argv_in.front().empty()) {
    return Unexpected(ErrorCode::kInvalidArgument, "planner command is empty");
  }
  std::vector<std::string> argv_strings = argv_in;
  // The child starts in `cwd`: a relative path to the program must not be
  // read from there.
  std::string program = argv_strings.front();
  const bool search_path = program.find('/') == std::string::npos;
  std::error_code ec;
  if (!search_path) program = fs::absolute(program, ec).string();
  std::vector<char*> argv;
  argv.reserve(argv_strings.size() + 1);
  for (std::string& arg : argv_strings) argv.push_back(arg.data());
  argv.push_back(nullptr);

  SpawnSetup setup;
  sigset_t all_signals;
  sigset_t no_signals;
  sigfillset(&all_signals);
  sigemptyset(&no_signals);
  int rc = posix_spawnattr_init(&setup.attr);
  setup.attr_ok = rc == 0;
  if (rc == 0) rc = posix_spawn_file_actions_init(&setup.actions);
  setup.actions_ok = setup.attr_ok && rc == 0;
  if (rc == 0) {
    rc = posix_spawnattr_setflags(&setup.attr, POSIX_SPAWN_SETPGROUP |
                                                   POSIX_SPAWN_SETSIGMASK |
                                                   POSIX_SPAWN_SETSIGDEF);
  }
  if (rc == 0) rc = posix_spawnattr_setpgroup(&setup.attr, 0);
  if (rc == 0) rc = posix_spawnattr_setsigmask(&setup.attr, &no_signals);
  if (rc == 0) rc = posix_spawnattr_setsigdefault(&setup.attr, &all_signals);
  if (rc == 0) {
    rc = stdin_fd < 0
             ? posix_spawn_file_actions_addopen(&setup.actions, STDIN_FILENO,
                                                "/dev/null", O_RDONLY, 0)
             : posix_spawn_file_actions_adddup2(&setup.actions, stdin_fd,
                                                STDIN_FILENO);
  }
  if (rc == 0) {
    rc = posix_spawn_file_actions_adddup2(&setup.actions, stdout_fd,
                                          STDOUT_FILENO);
  }
  if (rc == 0) {
    rc = posix_spawn_file_actions_adddup2(&setup.actions, stderr_fd,
                                          STDERR_FILENO);
  }
  if (rc == 0) {
    rc = posix_spawn_file_actions_addclosefrom_np(&setup.actions,
                                                  STDERR_FILENO + 1);
  }
  if (rc == 0) {
    rc = posix_spawn_file_actions_addchdir_np(&setup.actions, cwd.c_str());
  }
  if (rc != 0) {
    return Unexpected(ErrorCode::kInternal,
                      "posix_spawn setup: " + ErrnoText(rc));
  }
  pid_t pid = -1;
  rc = search_path ? posix_spawnp(&pid, program.c_str(), &setup.actions,
                                  &setup.attr, argv.data(), environ)
                   : posix_spawn(&pid, program.c_str(), &setup.actions,
                                 &setup.attr, argv.data(), environ);
  if (rc != 0) {
    const std::string where = search_path ? " (looked up on PATH)" : "";
    return Unexpected(
        ErrorCode::kPlannerFailed,
        "cannot run planner '" + program + "'" + where + ": " + ErrnoText(rc));
  }
  return pid;
}

void SetNonBlocking(int fd) {
  ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) | O_NONBLOCK);
}

UniqueFd OpenPidFd(pid_t pid) {
  // glibc 2.36's <sys/pidfd.h> cannot be included from C++, hence syscall.
  return UniqueFd(static_cast<int>(::syscall(SYS_pidfd_open, pid, 0)));
}

}  // namespace nmr_deliberation::planning::internal
