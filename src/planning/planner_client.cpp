#include "nmr_deliberation/planning/planner_client.h"

#include <fcntl.h>
#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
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
using internal::PrivateDir;
using internal::SignalName;
using internal::StderrTail;
using internal::Stream;
using internal::Trim;
using internal::UniqueFd;

constexpr std::string_view kPlanLine = "ff: found legal plan as follows";
constexpr std::string_view kTrueLine =
    "ff: goal can be simplified to TRUE. The empty plan solves it";
constexpr std::string_view kFalseLine =
    "ff: goal can be simplified to FALSE. No plan will solve it";
constexpr std::string_view kEmptyLine =
    "best first search space empty! problem proven unsolvable.";
constexpr std::string_view kStatisticsPrefix = "time spent:";

// Without a pidfd, how often the child's exit is checked.
constexpr auto kExitPollPeriod = std::chrono::milliseconds(5);

std::vector<std::string_view> SplitLines(std::string_view text) {
  std::vector<std::string_view> lines;
  while (!text.empty()) {
    const std::size_t end = text.find('\n');
    if (end == std::string_view::npos) {
      lines.push_back(text);
      break;
    }
    lines.push_back(text.substr(0, end));
    text.remove_prefix(end + 1);
  }
  return lines;
}

std::vector<std::string> SplitWords(std::string_view s) {
  std::vector<std::string> words;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
    const std::size_t start = i;
    while (i < s.size() && !std::isspace(static_cast<unsigned char>(s[i]))) ++i;
    if (i > start) words.emplace_back(s.substr(start, i - start));
  }
  return words;
}

std::string Lower(std::string s) {
  for (char& c : s)
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// "'text'" cut to a readable length, for messages.
std::string Quote(std::string_view s) {
  constexpr std::size_t kMax = 80;
  std::string out = "'";
  out.append(s.substr(0, kMax));
  if (s.size() > kMax) out += "...";
  out += "'";
  return out;
}

// Reads "N: ACTION ARG ..." (the text after "step" on the first line).
// Returns false if `text` does not start with a number and a colon.
bool ParseNumberedStep(std::string_view text, long* index, PlanStep* step) {
  text = Trim(text);
  std::size_t digits = 0;
  while (digits < text.size() &&
         std::isdigit(static_cast<unsigned char>(text[digits]))) {
    ++digits;
  }
  if (digits == 0 || digits > 9 || digits >= text.size() ||
      text[digits] != ':') {
    return false;
  }
  *index =
      std::strtol(std::string(text.substr(0, digits)).c_str(), nullptr, 10);
  std::vector<std::string> words = SplitWords(text.substr(digits + 1));
  step->action.clear();
  step->args.clear();
  if (!words.empty()) {
    step->action = Lower(std::move(words.front()));
    for (std::size_t i = 1; i < words.size(); ++i) {
      step->args.push_back(Lower(std::move(words[i])));
    }
  }
  return true;
}

// Reads the step list that follows the "found legal plan" line at
// lines[first - 1].
Expected<Plan> ParsePlanSteps(const std::vector<std::string_view>& lines,
                              std::size_t first) {
  std::size_t i = first;
  while (i < lines.size() && Trim(lines[i]).empty()) ++i;
  if (i == lines.size()) {
    return Unexpected(ErrorCode::kPlannerFailed,
                      "truncated output: 'found legal plan' is not followed "
                      "by a step list");
  }
  std::string_view line = Trim(lines[i]);
  if (line.substr(0, 4) != "step") {
    return Unexpected(ErrorCode::kPlannerFailed,
                      "line " + std::to_string(i + 1) +
                          ": expected 'step' after 'found legal plan', got " +
                          Quote(line));
  }
  Plan plan;
  std::string_view rest = Trim(line.substr(4));
  bool ended = false;
  if (rest.empty()) {
    ended = true;  // "step " alone: the goal holds in the initial state.
    ++i;
  }
  for (; !ended && i < lines.size(); ++i) {
    line = Trim(lines[i]);
    if (plan.steps.empty()) line = rest;  // the "step" line's remainder
    if (line.empty()) {
      ended = true;
      ++i;
      break;
    }
    long index = -1;
    PlanStep step;
    if (!ParseNumberedStep(line, &index, &step)) {
      return Unexpected(ErrorCode::kPlannerFailed,
                        "line " + std::to_string(i + 1) +
                            ": expected plan step " +
                            std::to_string(plan.steps.size()) +
                            " ('N: ACTION ARG ...'), got " + Quote(line));
    }
    if (index != static_cast<long>(plan.steps.size())) {
      return Unexpected(ErrorCode::kPlannerFailed,
                        "line " + std::to_string(i + 1) + ": plan step " +
                            std::to_string(index) + " where step " +
                            std::to_string(plan.steps.size()) +
                            " was expected (steps must be numbered 0, 1, 2, "
                            "... without a gap)");
    }
    if (step.action.empty()) {
      return Unexpected(ErrorCode::kPlannerFailed,
                        "line " + std::to_string(i + 1) + ": plan step " +
                            std::to_string(index) + " has no action name");
    }
    plan.steps.push_back(std::move(step));
  }
  if (!ended) {
    return Unexpected(ErrorCode::kPlannerFailed,
                      "truncated output: the plan list (" +
                          std::to_string(plan.steps.size()) +
                          " steps read) does not end with a blank line");
  }
  for (; i < lines.size(); ++i) {
    if (Trim(lines[i]).substr(0, kStatisticsPrefix.size()) ==
        kStatisticsPrefix) {
      return plan;
    }
  }
  return Unexpected(ErrorCode::kPlannerFailed,
                    "truncated output: the plan (" +
                        std::to_string(plan.steps.size()) +
                        " steps) is not followed by the 'time spent:' "
                        "statistics block");
}

// The checks RunProgram and RunPlanner make before anything else.
Expected<void> CheckCommand(const std::vector<std::string>& argv,
                            std::chrono::milliseconds timeout,
                            const std::string& role) {
  if (argv.empty() || argv.front().empty()) {
    return Unexpected(ErrorCode::kInvalidArgument, role + " command is empty");
  }
  if (timeout.count() <= 0) {
    return Unexpected(ErrorCode::kInvalidArgument,
                      role + " timeout must be positive, got " +
                          std::to_string(timeout.count()) + " ms");
  }
  return {};
}

std::string ReplaceAll(std::string s, std::string_view from,
                       const std::string& to) {
  std::size_t pos = 0;
  while ((pos = s.find(from, pos)) != std::string::npos) {
    s.replace(pos, from.size(), to);
    pos += to.size();
  }
  return s;
}

}  // namespace

Expected<Plan> ParseFfOutput(std::string_view output) {
  const std::vector<std::string_view> lines = SplitLines(output);
  std::optional<std::size_t> plan_line;
  std::optional<std::size_t> true_line;
  std::optional<std::size_t> unsolvable_line;
  int answers = 0;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string_view line = Trim(lines[i]);
    if (line == kPlanLine) {
      if (!plan_line) ++answers;
      plan_line = plan_line.value_or(i);
    } else if (line == kTrueLine) {
      if (!true_line) ++answers;
      true_line = true_line.value_or(i);
    } else if (line == kFalseLine || line == kEmptyLine) {
      if (!unsolvable_line) ++answers;
      unsolvable_line = unsolvable_line.value_or(i);
    }
  }
  if (answers > 1) {
    return Unexpected(ErrorCode::kPlannerFailed,
                      "the output holds contradicting answers (a plan, the "
                      "empty plan, or unsolvable)");
  }
  if (unsolvable_line) {
    return Unexpected(ErrorCode::kUnsolvable,
                      "planner: " + std::string(Trim(lines[*unsolvable_line])));
  }
  if (true_line) return Plan{};
  if (plan_line) return ParsePlanSteps(lines, *plan_line + 1);

  std::string message;
  const std::string_view trimmed = Trim(output);
  if (trimmed.empty()) {
    message = "empty output";
  } else {
    const std::size_t last_nl = trimmed.rfind('\n');
    const std::string_view last = last_nl == std::string_view::npos
                                      ? trimmed
                                      : trimmed.substr(last_nl + 1);
    message = "no planner answer in " + std::to_string(output.size()) +
              " bytes of output (last line " + Quote(Trim(last)) + ")";
  }
  return Unexpected(ErrorCode::kPlannerFailed,
                    message + "; expected '" + std::string(kPlanLine) + "', '" +
                        std::string(kTrueLine) + "', '" +
                        std::string(kFalseLine) + "' or '" +
                        std::string(kEmptyLine) + "'");
}

Expected<ProgramOutput> RunProgram(const std::vector<std::string>& argv,
                                   const std::filesystem::path& cwd,
                                   std::chrono::milliseconds timeout,
                                   const std::string& role) {
  if (Expected<void> ok = CheckCommand(argv, timeout, role); !ok) {
    return Unexpected(ok.error());
  }
  std::error_code ec;
  // For messages: the program as the child is started (a relative path is
  // resolved against the caller's working directory).
  std::string program = argv.front();
  if (program.find('/') != std::string::npos) {
    program = fs::absolute(program, ec).string();
  }

  int out_pipe[2];
  int err_pipe[2];
  if (::pipe2(out_pipe, O_CLOEXEC) != 0) {
    return Unexpected(ErrorCode::kIo, "pipe: " + ErrnoText(errno));
  }
  Stream out{UniqueFd(out_pipe[0]), {}, false};
  UniqueFd out_write(out_pipe[1]);
  if (::pipe2(err_pipe, O_CLOEXEC) != 0) {
    return Unexpected(ErrorCode::kIo, "pipe: " + ErrnoText(errno));
  }
  Stream err{UniqueFd(err_pipe[0]), {}, false};
  UniqueFd err_write(err_pipe[1]);

  const Clock::time_point start = Clock::now();
  const Clock::time_point deadline = start + timeout;
  Expected<pid_t> spawned = internal::SpawnInOwnGroup(argv, -1, out_write.get(),
                                                      err_write.get(), cwd);
  if (!spawned) return Unexpected(spawned.error());
  const pid_t pid = *spawned;
  Child child(pid);
  out_write.Reset();
  err_write.Reset();
  for (Stream* s : {&out, &err}) internal::SetNonBlocking(s->fd.get());
  // Readable when the child exits (Linux 5.3); otherwise checked
  // periodically.
  UniqueFd pidfd = internal::OpenPidFd(pid);

  bool exited = false;
  while (!(exited && out.eof && err.eof)) {
    const Clock::time_point now = Clock::now();
    if (now >= deadline) {
      if (exited) break;  // leftovers escaped the group still hold a pipe
      child.KillGroup();
      const long long after = MillisecondsSince(start);
      int status = 0;
      child.Reap(&status);
      Drain(&err, true);
      return Unexpected(ErrorCode::kTimeout,
                        role + " '" + program + "' killed after " +
                            std::to_string(after) + " ms (timeout " +
                            std::to_string(timeout.count()) + " ms); " +
                            StderrTail(err));
    }
    auto wait = deadline - now;
    if (!exited && !pidfd.valid() && wait > kExitPollPeriod) {
      wait = kExitPollPeriod;
    }
    const auto ns =
        std::chrono::duration_cast<std::chrono::nanoseconds>(wait).count();
    const timespec ts{static_cast<time_t>(ns / 1000000000),
                      static_cast<long>(ns % 1000000000)};
    std::array<pollfd, 3> fds{};
    nfds_t n = 0;
    for (Stream* s : {&out, &err}) {
      if (!s->eof) fds[n++] = pollfd{s->fd.get(), POLLIN, 0};
    }
    if (!exited && pidfd.valid()) fds[n++] = pollfd{pidfd.get(), POLLIN, 0};
    if (::ppoll(fds.data(), n, &ts, nullptr) < 0 && errno != EINTR) {
      return Unexpected(ErrorCode::kInternal, "ppoll: " + ErrnoText(errno));
    }
    bool within_limit = Drain(&out, false);
    Drain(&err, true);
    if (within_limit && !exited && child.Exited()) {
      exited = true;
      // All the child wrote is in the pipes; what else of its group is left
      // goes now, so that the pipes reach end of file.
      within_limit = Drain(&out, false);
      Drain(&err, true);
      child.KillGroup();
    }
    if (!within_limit) {
      return Unexpected(ErrorCode::kPlannerFailed,
                        role + " '" + program + "' printed more than " +
                            std::to_string(kMaxStdoutBytes >> 20) +
                            " MiB on stdout");
    }
  }

  int status = 0;
  const int reap_error = child.Reap(&status);
  if (reap_error != 0) {
    return Unexpected(ErrorCode::kInternal,
                      "cannot reap " + role + " '" + program +
                          "': " + ErrnoText(reap_error) +
                          " (SIGCHLD ignored, or reaped elsewhere?)");
  }
  if (WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    return Unexpected(ErrorCode::kPlannerFailed,
                      role + " '" + program + "' killed by signal " +
                          std::to_string(sig) + " (" + SignalName(sig) + ")" +
                          (WCOREDUMP(status) ? ", core dumped" : "") + "; " +
                          StderrTail(err));
  }
  ProgramOutput output;
  output.program = program;
  output.exit_status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  output.out = std::move(out.data);
  output.err = std::move(err.data);
  output.err_dropped = err.dropped;
  return output;
}

Expected<Plan> RunPlanner(const std::vector<std::string>& command,
                          const std::string& domain_file,
                          const std::string& problem_pddl,
                          std::chrono::milliseconds timeout) {
  if (Expected<void> ok = CheckCommand(command, timeout, "planner"); !ok) {
    return Unexpected(ok.error());
  }
  std::error_code ec;
  const fs::path domain = fs::absolute(domain_file, ec);
  if (ec || !fs::is_regular_file(domain, ec)) {
    return Unexpected(ErrorCode::kIo, "domain file '" + domain_file +
                                          "' does not exist or is not a file");
  }

  Expected<PrivateDir> dir = PrivateDir::Create("nmr_planner");
  if (!dir) return Unexpected(dir.error());
  const fs::path problem = dir->path() / "problem.pddl";
  {
    std::ofstream out(problem, std::ios::binary);
    out << problem_pddl;
    out.close();
    if (!out) {
      return Unexpected(ErrorCode::kIo, "cannot write " + problem.string());
    }
  }

  std::vector<std::string> argv_strings;
  argv_strings.reserve(command.size());
  for (const std::string& arg : command) {
    argv_strings.push_back(
        ReplaceAll(ReplaceAll(arg, "{domain}", domain.string()), "{problem}",
                   problem.string()));
  }
  Expected<ProgramOutput> run =
      RunProgram(argv_strings, dir->path(), timeout, "planner");
  if (!run) return Unexpected(run.error());
  Expected<Plan> plan = ParseFfOutput(run->out);
  if (plan) return plan;
  const std::string context = "planner '" + run->program + "' exit status " +
                              std::to_string(run->exit_status) + ": ";
  return Unexpected(plan.error().code,
                    context + plan.error().message + "; " +
                        StderrTail(run->err, run->err_dropped));
}

}  // namespace nmr_deliberation::planning
