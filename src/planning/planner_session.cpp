#include "nmr_deliberation/planning/planner_session.h"

#include <fcntl.h>
#include <poll.h>
#include <sched.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstdlib>
#include <optional>
#include <string_view>
#include <system_error>
#include <utility>

#include "child_process.h"

namespace nmr_deliberation::planning {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using internal::Child;
using internal::Drain;
using internal::ErrnoText;
using internal::kMaxStdoutBytes;
using internal::MillisecondsSince;
using internal::StderrTail;
using internal::Stream;
using internal::UniqueFd;

// Without a pidfd, how often the server's exit is checked.
constexpr auto kExitPollPeriod = std::chrono::milliseconds(5);

std::string ReplaceAll(std::string s, std::string_view from,
                       const std::string& to) {
  std::size_t pos = 0;
  while ((pos = s.find(from, pos)) != std::string::npos) {
    s.replace(pos, from.size(), to);
    pos += to.size();
  }
  return s;
}

std::string DescribeStatus(int status) {
  if (WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    return "killed by signal " + std::to_string(sig) + " (" +
           internal::SignalName(sig) + ")" +
           (WCOREDUMP(status) ? ", core dumped" : "");
  }
  return "exit status " +
         std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1);
}

timespec Timespec(Clock::duration d) {
  const auto ns =
      std::chrono::duration_cast<std::chrono::nanoseconds>(d).count();
  return timespec{static_cast<time_t>(ns / 1000000000),
                  static_cast<long>(ns % 1000000000)};
}

// A complete response in `data`: where the sentinel starts, ffplan's exit
// code, and where its stderr bytes start and end.
struct Response {
  std::size_t stdout_end = 0;
  int exit_code = 0;
  std::size_t stderr_begin = 0;
  std::size_t stderr_end = 0;
};

// nullopt: incomplete so far. An error: the bytes break the protocol.
Expected<std::optional<Response>> FindResponse(const std::string& data) {
  const std::string_view prefix = kServeEndPrefix;
  std::size_t at = 0;
  while (true) {
    at = data.find(prefix, at);
    if (at == std::string::npos) return std::optional<Response>();
    if (at == 0 || data[at - 1] == '\n') break;
    ++at;
  }
  const std::size_t eol = data.find('\n', at);
  if (eol == std::string::npos) return std::optional<Response>();
  const std::string line = data.substr(at, eol - at);
  const char* numbers = line.c_str() + prefix.size();
  char* end = nullptr;
  errno = 0;
  const long code = std::strtol(numbers, &end, 10);
  const bool code_ok =
      end != numbers && *end == ' ' && errno == 0 && code >= 0 && code <= 255;
  const char* count_text = code_ok ? end + 1 : numbers;
  char* count_end = nullptr;
  const unsigned long long count =
      code_ok ? std::strtoull(count_text, &count_end, 10) : 0;
  if (!code_ok || count_end == count_text || *count_end != '\0' ||
      count > kMaxStdoutBytes || *count_text == '-') {
    return Unexpected(ErrorCode::kPlannerFailed,
                      "malformed end line '" + line.substr(0, 80) +
                          "' (expected '" + std::string(prefix) +
                          "<exit-code> <stderr-byte-count>')");
  }
  Response response;
  response.stdout_end = at;
  response.exit_code = static_cast<int>(code);
  response.stderr_begin = eol + 1;
  response.stderr_end = eol + 1 + static_cast<std::size_t>(count);
  if (data.size() < response.stderr_end) return std::optional<Response>();
  if (data.size() > response.stderr_end) {
    return Unexpected(ErrorCode::kPlannerFailed,
                      std::to_string(data.size() - response.stderr_end) +
                          " bytes after the response");
  }
  return std::optional<Response>(response);
}

// Moves the server to the CPU the caller runs on, when that changed since
// the last request (`*server_cpu`). A request and its answer then pass
// between two processes of one CPU: neither hand-over has to wake an idle
// CPU, which on a virtual machine can take milliseconds (measured with
// planner_spawn_bench: p90 of a session answer 4.7 ms across two CPUs,
// 0.8 ms on one). Only a hint: where affinity cannot be set (a CPU set that
// forbids it, a seccomp filter), the request is served all the same.
void RunOnCallersCpu(pid_t server, int* server_cpu) {
  const int cpu = ::sched_getcpu();
  if (cpu < 0 || cpu == *server_cpu || cpu >= CPU_SETSIZE) return;
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(cpu, &set);
  if (::sched_setaffinity(server, sizeof(set), &set) == 0) *server_cpu = cpu;
}

// Writes `text` over the file at `path` (made if missing) and cuts it to
// that length. Not opened with O_TRUNC: truncating a file to nothing and
// writing it again makes ext4 write it to disk when it is closed
// (auto_da_alloc), in every cycle; rewritten in place, it stays in the page
// cache.
Expected<void> Overwrite(const fs::path& path, const std::string& text) {
  const auto failed = [&](const char* what) -> Expected<void> {
    const int err = errno;
    return Unexpected(ErrorCode::kIo, "cannot write " + path.string() + ": " +
                                          what + ": " + ErrnoText(err));
  };
  UniqueFd fd(::open(path.c_str(), O_WRONLY | O_CREAT | O_CLOEXEC, 0600));
  if (!fd.valid()) return failed("open");
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd.get(), text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return failed("write");
    done += static_cast<std::size_t>(n);
  }
  if (::ftruncate(fd.get(), static_cast<off_t>(text.size())) != 0) {
    return failed("ftruncate");
  }
  if (::close(fd.Release()) != 0) return failed("close");
  return {};
}

}  // namespace

struct PlannerSession::Folder {
  internal::PrivateDir dir;
};

struct PlannerSession::Server {
  explicit Server(pid_t pid) : child(pid) {}
  Child child;
  UniqueFd request;  // our end of the server's stdin
  Stream out;
  Stream err;  // the server's own stderr (not ffplan's), its tail
  UniqueFd pidfd;
  int cpu = -1;  // the one CPU it may run on, -1 while any
};

PlannerSession::PlannerSession(std::vector<std::string> server,
                               std::vector<std::string> arguments)
    : server_argv_(std::move(server)), arguments_(std::move(arguments)) {
  if (!server_argv_.empty()) {
    server_name_ = server_argv_.front();
    std::error_code ec;
    if (server_name_.find('/') != std::string::npos) {
      server_name_ = fs::absolute(server_name_, ec).string();
    }
  }
}

PlannerSession::~PlannerSession() { Stop(); }

pid_t PlannerSession::server_pid() const {
  return server_ ? server_->child.pid() : -1;
}

fs::path PlannerSession::folder() const {
  return folder_ ? folder_->dir.path() : fs::path();
}

Expected<void> PlannerSession::Start() {
  int sv[2];
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sv) != 0) {
    return Unexpected(ErrorCode::kIo, "socketpair: " + ErrnoText(errno));
  }
  UniqueFd request(sv[0]);
  UniqueFd server_stdin(sv[1]);
  int out_pipe[2];
  if (::pipe2(out_pipe, O_CLOEXEC) != 0) {
    return Unexpected(ErrorCode::kIo, "pipe: " + ErrnoText(errno));
  }
  UniqueFd out_read(out_pipe[0]);
  UniqueFd out_write(out_pipe[1]);
  int err_pipe[2];
  if (::pipe2(err_pipe, O_CLOEXEC) != 0) {
    return Unexpected(ErrorCode::kIo, "pipe: " + ErrnoText(errno));
  }
  UniqueFd err_read(err_pipe[0]);
  UniqueFd err_write(err_pipe[1]);

  Expected<pid_t> pid = internal::SpawnInOwnGroup(
      server_argv_, server_stdin.get(), out_write.get(), err_write.get(),
      folder_->dir.path());
  if (!pid) return Unexpected(pid.error());
  ++starts_;
  auto server = std::make_unique<Server>(*pid);
  server->request = std::move(request);
  server->out.fd = std::move(out_read);
  server->err.fd = std::move(err_read);
  for (int fd :
       {server->request.get(), server->out.fd.get(), server->err.fd.get()}) {
    internal::SetNonBlocking(fd);
  }
  server->pidfd = internal::OpenPidFd(*pid);
  server_ = std::move(server);
  return {};
}

std::string PlannerSession::Discard() {
  if (!server_) return "not running";
  server_->child.KillGroup();
  int status = 0;
  const int reap_error = server_->child.Reap(&status);
  Drain(&server_->err, true);
  std::string what = reap_error != 0
                         ? "cannot be reaped: " + ErrnoText(reap_error) +
                               " (SIGCHLD ignored, or reaped "
                               "elsewhere?)"
                         : DescribeStatus(status);
  what += "; " + StderrTail(server_->err);
  server_.reset();
  return what;
}

int PlannerSession::Stop(std::chrono::milliseconds grace) {
  if (!server_) return -1;
  server_->request.Reset();  // end of file on the server's stdin
  const Clock::time_point deadline = Clock::now() + grace;
  while (!server_->child.Exited()) {
    const Clock::time_point now = Clock::now();
    if (now >= deadline) break;
    Drain(&server_->out, false);
    Drain(&server_->err, true);
    auto wait = deadline - now;
    if (!server_->pidfd.valid() && wait > kExitPollPeriod) {
      wait = kExitPollPeriod;
    }
    const timespec ts = Timespec(wait);
    std::array<pollfd, 3> fds{};
    nfds_t n = 0;
    if (server_->pidfd.valid()) {
      fds[n++] = pollfd{server_->pidfd.get(), POLLIN, 0};
    }
    for (Stream* s : {&server_->out, &server_->err}) {
      if (!s->eof) fds[n++] = pollfd{s->fd.get(), POLLIN, 0};
    }
    if (::ppoll(fds.data(), n, &ts, nullptr) < 0 && errno != EINTR) break;
  }
  // Exited or not: what is left of its group goes.
  server_->child.KillGroup();
  int status = 0;
  const int reap_error = server_->child.Reap(&status);
  server_.reset();
  return reap_error != 0 ? -1 : status;
}

Expected<Plan> PlannerSession::Solve(const std::string& domain_file,
                                     const std::string& problem_pddl,
                                     std::chrono::milliseconds timeout) {
  const Clock::time_point start = Clock::now();
  if (server_argv_.empty() || server_argv_.front().empty()) {
    return Unexpected(ErrorCode::kInvalidArgument,
                      "planner server command is empty");
  }
  if (timeout.count() <= 0) {
    return Unexpected(ErrorCode::kInvalidArgument,
                      "planner timeout must be positive, got " +
                          std::to_string(timeout.count()) + " ms");
  }
  std::error_code ec;
  const fs::path domain = fs::absolute(domain_file, ec);
  if (ec || !fs::is_regular_file(domain, ec)) {
    return Unexpected(ErrorCode::kIo, "domain file '" + domain_file +
                                          "' does not exist or is not a file");
  }
  if (!folder_) {
    Expected<internal::PrivateDir> dir = internal::PrivateDir::Create("nmr_planner");
    if (!dir) return Unexpected(dir.error());
    folder_ = std::make_unique<Folder>(Folder{std::move(*dir)});
  }
  const fs::path problem = folder_->dir.path() / "problem.pddl";
  if (Expected<void> written = Overwrite(problem, problem_pddl); !written) {
    return Unexpected(written.error());
  }
  std::vector<std::string> request_args;
  request_args.reserve(arguments_.size());
  for (const std::string& arg : arguments_) {
    std::string value = ReplaceAll(ReplaceAll(arg, "{domain}", domain.string()),
                                   "{problem}", problem.string());
    if (value.find_first_of("\t\n") != std::string::npos) {
      return Unexpected(ErrorCode::kInvalidArgument,
                        "planner argument '" + value.substr(0, 80) +
                            "' holds a tab or a line feed, which the "
                            "server's protocol cannot carry");
    }
    request_args.push_back(std::move(value));
  }
  // A server that died while idle (the request not sent yet) is replaced
  // at once.
  if (server_ && server_->child.Exited()) Discard();
  return SolveOnce(request_args, start, timeout);
}

Expected<Plan> PlannerSession::SolveOnce(
    const std::vector<std::string>& request_args, Clock::time_point start,
    std::chrono::milliseconds timeout) {
  const Clock::time_point deadline = start + timeout;
  if (!server_) {
    if (Expected<void> started = Start(); !started) {
      return Unexpected(started.error());
    }
  }
  std::string request;
  for (std::size_t i = 0; i < request_args.size(); ++i) {
    if (i > 0) request += '\t';
    request += request_args[i];
  }
  request += '\n';
  const std::string server = "planner server '" + server_name_ + "'";
  const auto failed = [&](const std::string& what) -> Expected<Plan> {
    const std::string status = Discard();
    return Unexpected(ErrorCode::kPlannerFailed,
                      server + " " + what + " (" + status + ")");
  };

  Server& s = *server_;
  RunOnCallersCpu(s.child.pid(), &s.cpu);
  s.out.data.clear();
  std::size_t sent = 0;
  bool exited = false;
  while (true) {
    while (sent < request.size()) {
      const ssize_t n = ::send(s.request.get(), request.data() + sent,
                               request.size() - sent, MSG_NOSIGNAL);
      if (n > 0) {
        sent += static_cast<std::size_t>(n);
        continue;
      }
      if (n < 0 && errno == EINTR) continue;
      if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) break;
      return failed("stopped reading requests: " + ErrnoText(errno));
    }
    if (!Drain(&s.out, false)) {
      return failed("printed more than " +
                    std::to_string(kMaxStdoutBytes >> 20) +
                    " MiB in one response");
    }
    Drain(&s.err, true);
    Expected<std::optional<Response>> found = FindResponse(s.out.data);
    if (!found) return failed("broke the protocol: " + found.error().message);
    if (found->has_value()) {
      if (sent < request.size()) {
        return failed("answered before the whole request was sent");
      }
      const Response r = **found;
      const std::string_view stdout_part =
          std::string_view(s.out.data).substr(0, r.stdout_end);
      const std::string_view stderr_part =
          std::string_view(s.out.data)
              .substr(r.stderr_begin, r.stderr_end - r.stderr_begin);
      Expected<Plan> plan = ParseFfOutput(stdout_part);
      if (plan) {
        s.out.data.clear();
        return plan;
      }
      Error error{plan.error().code,
                  "planner '" + server_name_ + "' exit status " +
                      std::to_string(r.exit_code) + ": " +
                      plan.error().message + "; " + StderrTail(stderr_part)};
      s.out.data.clear();
      return Unexpected(std::move(error));
    }
    if (exited || s.out.eof) {
      return failed("ended before a complete response (" +
                    std::to_string(s.out.data.size()) + " bytes read)");
    }
    const Clock::time_point now = Clock::now();
    if (now >= deadline) {
      const long long after = MillisecondsSince(start);
      const std::string status = Discard();
      return Unexpected(ErrorCode::kTimeout,
                        server + " killed after " + std::to_string(after) +
                            " ms (timeout " + std::to_string(timeout.count()) +
                            " ms) without a complete response; " + status);
    }
    auto wait = deadline - now;
    if (!s.pidfd.valid() && wait > kExitPollPeriod) wait = kExitPollPeriod;
    const timespec ts = Timespec(wait);
    std::array<pollfd, 4> fds{};
    nfds_t n = 0;
    fds[n++] = pollfd{s.out.fd.get(), POLLIN, 0};
    if (!s.err.eof) fds[n++] = pollfd{s.err.fd.get(), POLLIN, 0};
    if (s.pidfd.valid()) fds[n++] = pollfd{s.pidfd.get(), POLLIN, 0};
    if (sent < request.size()) {
      fds[n++] = pollfd{s.request.get(), POLLOUT, 0};
    }
    if (::ppoll(fds.data(), n, &ts, nullptr) < 0 && errno != EINTR) {
      return Unexpected(ErrorCode::kInternal, "ppoll: " + ErrnoText(errno));
    }
    if (s.child.Exited()) {
      // All it wrote is in the pipe: one more look for the response.
      exited = true;
    }
  }
}

}  // namespace nmr_deliberation::planning
