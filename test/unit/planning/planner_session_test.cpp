// ffplan_serve's protocol, and PlannerSession around it and around fake
// servers (test/data/fake_planners/serve_fake.sh).
#include "nmr_deliberation/planning/planner_session.h"

#include <sched.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "../common/test_files.h"

#include "nmr_deliberation/planning/planner_client.h"

namespace nmr_deliberation::planning {
namespace {

namespace fs = std::filesystem;
using std::chrono::milliseconds;
using ::testing::HasSubstr;
using testing_files::ReadFile;
using testing_files::WriteFile;

const fs::path kSourceDir = NMR_SOURCE_DIR;
const fs::path kData = kSourceDir / "test/data/planner_session";
const fs::path kFake = kSourceDir / "test/data/fake_planners/serve_fake.sh";
const fs::path kDomain = kData / "domain.pddl";

std::string Describe(const Expected<Plan>& result) {
  return result ? "a plan of " + std::to_string(result->steps.size()) + " steps"
                : ToString(result.error());
}

std::string Quoted(const fs::path& path) { return "'" + path.string() + "'"; }

// Runs `command` with /bin/sh; returns its exit code (-1: not an exit).
int Shell(const std::string& command) {
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// Is `pid` gone (or a zombie waiting for its new parent)? Waits at most ten
// seconds for a SIGKILL already sent to take effect.
bool ProcessIsDead(pid_t pid) {
  for (int i = 0; i < 1000; ++i) {
    std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
    if (!stat) return true;
    std::string pid_field, comm, state;
    stat >> pid_field >> comm >> state;
    if (state == "Z" || state == "X") return true;
    std::this_thread::sleep_for(milliseconds(10));
  }
  return false;
}

// stdout without the lines that hold times, which differ between runs.
std::string WithoutTimes(const std::string& text) {
  std::istringstream in(text);
  std::string out;
  for (std::string line; std::getline(in, line);) {
    if (line.find("seconds") == std::string::npos) out += line + "\n";
  }
  return out;
}

struct Answer {
  std::string out;
  int code = -1;
  std::string err;
};

class TempDir {
 public:
  TempDir() {
    std::string templ =
        (fs::temp_directory_path() / "planner_session_test.XXXXXX").string();
    EXPECT_NE(::mkdtemp(templ.data()), nullptr);
    path_ = templ;
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

// ---------------------------------------------------------------------------
// The server's protocol, with the server alone on files.

#ifdef NMR_FFPLAN_SERVE
const std::vector<std::string> kProblems = {"plan", "goal_true", "unsolvable",
                                            "syntax_error", "plan"};

// Splits the server's output into its responses.
std::vector<Answer> ReadResponses(const std::string& text) {
  std::vector<Answer> answers;
  std::size_t pos = 0;
  const std::string prefix = kServeEndPrefix;
  while (pos < text.size()) {
    std::size_t at = pos;
    while ((at = text.find(prefix, at)) != std::string::npos) {
      if (at == 0 || text[at - 1] == '\n') break;
      ++at;
    }
    if (at == std::string::npos) {
      ADD_FAILURE() << "no end line in " << text.substr(pos);
      break;
    }
    const std::size_t line_start = at;
    const std::size_t eol = text.find('\n', line_start);
    EXPECT_NE(eol, std::string::npos);
    if (eol == std::string::npos) break;
    std::istringstream numbers(
        text.substr(line_start + prefix.size(), eol - line_start));
    Answer answer;
    std::size_t count = 0;
    numbers >> answer.code >> count;
    answer.out = text.substr(pos, line_start - pos);
    answer.err = text.substr(eol + 1, count);
    answers.push_back(answer);
    pos = eol + 1 + count;
  }
  return answers;
}

Answer FreshFfplan(const std::vector<std::string>& args, const TempDir& dir) {
  std::string command = Quoted(NMR_FFPLAN);
  for (const std::string& arg : args) command += " '" + arg + "'";
  const fs::path out = dir.path() / "fresh.out";
  const fs::path err = dir.path() / "fresh.err";
  Answer answer;
  answer.code =
      Shell(command + " >" + Quoted(out) + " 2>" + Quoted(err) + " </dev/null");
  answer.out = ReadFile(out);
  answer.err = ReadFile(err);
  return answer;
}

TEST(FfplanServeTest, AnswersEachRequestAsAFreshFfplanAndExitsAtEndOfFile) {
  TempDir dir;
  std::string requests;
  std::vector<std::vector<std::string>> all_args;
  all_args.reserve(kProblems.size());
  for (const std::string& name : kProblems) {
    all_args.push_back(
        {"-o", kDomain.string(), "-f", (kData / (name + ".pddl")).string()});
  }
  all_args.push_back({"-t"});  // a usage error: exit 1, a reason on stderr
  for (const auto& args : all_args) {
    for (std::size_t i = 0; i < args.size(); ++i) {
      requests += (i > 0 ? "\t" : "") + args[i];
    }
    requests += "\n";
  }
  WriteFile(dir.path() / "requests", requests);
  const int code = Shell(
      Quoted(NMR_FFPLAN_SERVE) + " <" + Quoted(dir.path() / "requests") + " >" +
      Quoted(dir.path() / "responses") + " 2>" + Quoted(dir.path() / "stderr"));
  EXPECT_EQ(code, 0);
  EXPECT_EQ(ReadFile(dir.path() / "stderr"), "");
  const std::vector<Answer> answers =
      ReadResponses(ReadFile(dir.path() / "responses"));
  ASSERT_EQ(answers.size(), all_args.size());
  for (std::size_t i = 0; i < all_args.size(); ++i) {
    const Answer fresh = FreshFfplan(all_args[i], dir);
    SCOPED_TRACE("request " + std::to_string(i));
    EXPECT_EQ(answers[i].code, fresh.code);
    EXPECT_EQ(WithoutTimes(answers[i].out), WithoutTimes(fresh.out));
    EXPECT_EQ(answers[i].err, fresh.err);
  }
  EXPECT_EQ(answers[0].code, 0);
  EXPECT_THAT(answers[0].out, HasSubstr("ff: found legal plan as follows"));
  EXPECT_EQ(answers[2].code, 3);  // unsolvable
  EXPECT_EQ(answers[3].code, 2);  // syntax error
  EXPECT_THAT(answers[3].err, HasSubstr("syntax_error.pddl:6:1"));
  EXPECT_EQ(answers[5].code, 1);
  // The same problem twice, the same answer.
  EXPECT_EQ(WithoutTimes(answers[0].out), WithoutTimes(answers[4].out));
}

TEST(FfplanServeTest, EmptyInputExitsAtOnce) {
  EXPECT_EQ(Shell(Quoted(NMR_FFPLAN_SERVE) + " </dev/null >/dev/null"), 0);
}

// ---------------------------------------------------------------------------
// PlannerSession around the real server.

TEST(PlannerSessionTest, SolvesSeveralProblemsWithOneServer) {
  PlannerSession session({NMR_FFPLAN_SERVE});
  EXPECT_EQ(session.server_pid(), -1);  // started lazily
  EXPECT_TRUE(session.folder().empty());
  const auto timeout = milliseconds(20000);
  pid_t pid = -1;
  for (const std::string& name : kProblems) {
    SCOPED_TRACE(name);
    const std::string problem = ReadFile(kData / (name + ".pddl"));
    const Expected<Plan> by_session =
        session.Solve(kDomain.string(), problem, timeout);
    const Expected<Plan> by_process =
        RunPlanner({NMR_FFPLAN, "-o", "{domain}", "-f", "{problem}"},
                   kDomain.string(), problem, timeout);
    ASSERT_EQ(by_session.ok(), by_process.ok())
        << Describe(by_session) << " / " << Describe(by_process);
    if (by_session) {
      ASSERT_EQ(by_session->steps.size(), by_process->steps.size());
      for (std::size_t i = 0; i < by_session->steps.size(); ++i) {
        EXPECT_EQ(by_session->steps[i].action, by_process->steps[i].action);
        EXPECT_EQ(by_session->steps[i].args, by_process->steps[i].args);
      }
    } else {
      EXPECT_EQ(by_session.error().code, by_process.error().code);
    }
    if (pid == -1) pid = session.server_pid();
    EXPECT_EQ(session.server_pid(), pid);
  }
  EXPECT_EQ(session.starts(), 1);
}

// The timeout holds whatever the problem: grounding a goal of 100^6 cases
// (each TRUE: no normal form grows, only time) is killed with the server at
// the deadline, by the session and by RunPlanner, and the next call plans.
TEST(PlannerSessionTest, TimeoutHoldsOnARunawayGrounding) {
  TempDir dir;
  const fs::path domain = dir.path() / "runaway.pddl";
  WriteFile(domain.string(),
            "(define (domain d) (:predicates (p ?x))\n"
            " (:action a :parameters (?x) :effect (p ?x)))\n");
  std::string objects;
  for (int i = 0; i < 100; ++i) objects += " o" + std::to_string(i);
  const std::string problem =
      "(define (problem q) (:domain d) (:objects" + objects +
      ")\n (:goal (forall (?a ?b ?c ?d ?e ?f) (or (= ?a ?b) (not (= ?a "
      "?b))))))\n";
  PlannerSession session({NMR_FFPLAN_SERVE});
  Expected<Plan> plan =
      session.Solve(domain.string(), problem, milliseconds(300));
  ASSERT_FALSE(plan);
  EXPECT_EQ(plan.error().code, ErrorCode::kTimeout) << plan.error().message;
  plan = RunPlanner({NMR_FFPLAN, "-o", "{domain}", "-f", "{problem}"},
                    domain.string(), problem, milliseconds(300));
  ASSERT_FALSE(plan);
  EXPECT_EQ(plan.error().code, ErrorCode::kTimeout) << plan.error().message;
  plan = session.Solve(kDomain.string(),
                       ReadFile(kData / (kProblems[0] + ".pddl")),
                       milliseconds(20000));
  EXPECT_TRUE(plan) << Describe(plan);
}

// The CPU of `pid`'s affinity when it holds exactly one, else -1.
int OnlyCpu(pid_t pid) {
  cpu_set_t set;
  if (::sched_getaffinity(pid, sizeof(set), &set) != 0) return -1;
  if (CPU_COUNT(&set) != 1) return -1;
  int cpu = 0;
  while (!CPU_ISSET(cpu, &set)) ++cpu;
  return cpu;
}

TEST(PlannerSessionTest, ServerFollowsTheCallerToItsCpu) {
  cpu_set_t ours;
  ASSERT_EQ(::sched_getaffinity(0, sizeof(ours), &ours), 0);
  if (CPU_COUNT(&ours) < 2) GTEST_SKIP() << "one CPU: nowhere to follow";
  const std::string problem = ReadFile(kData / (kProblems[0] + ".pddl"));
  PlannerSession session({NMR_FFPLAN_SERVE});
  ASSERT_TRUE(session.Solve(kDomain.string(), problem, milliseconds(20000)));
  const int before = OnlyCpu(session.server_pid());
  ASSERT_GE(before, 0) << "the server is not on one CPU";
  // The caller moves to another CPU of its own: so does the server.
  int other = 0;
  while (other == before || !CPU_ISSET(other, &ours)) ++other;
  cpu_set_t one;
  CPU_ZERO(&one);
  CPU_SET(other, &one);
  ASSERT_EQ(::sched_setaffinity(0, sizeof(one), &one), 0);
  const Expected<Plan> plan =
      session.Solve(kDomain.string(), problem, milliseconds(20000));
  const int after = OnlyCpu(session.server_pid());
  ASSERT_EQ(::sched_setaffinity(0, sizeof(ours), &ours), 0);
  ASSERT_TRUE(plan) << Describe(plan);
  EXPECT_EQ(after, other);
  EXPECT_EQ(session.starts(), 1);
}

TEST(PlannerSessionTest, JudgesAnswersAsRunPlannerDoes) {
  PlannerSession session({NMR_FFPLAN_SERVE});
  const auto timeout = milliseconds(20000);
  const Expected<Plan> plan =
      session.Solve(kDomain.string(), ReadFile(kData / "plan.pddl"), timeout);
  ASSERT_TRUE(plan) << Describe(plan);
  ASSERT_EQ(plan->steps.size(), 3u);
  EXPECT_EQ(plan->steps[0].action, "drive");
  EXPECT_EQ(plan->steps[0].args, (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(plan->steps[2].args, (std::vector<std::string>{"c", "d"}));

  const Expected<Plan> empty = session.Solve(
      kDomain.string(), ReadFile(kData / "goal_true.pddl"), timeout);
  ASSERT_TRUE(empty) << Describe(empty);
  EXPECT_TRUE(empty->steps.empty());

  const Expected<Plan> unsolvable = session.Solve(
      kDomain.string(), ReadFile(kData / "unsolvable.pddl"), timeout);
  ASSERT_FALSE(unsolvable);
  EXPECT_EQ(unsolvable.error().code, ErrorCode::kUnsolvable);
  EXPECT_THAT(unsolvable.error().message, HasSubstr("simplified to FALSE"));

  const Expected<Plan> broken = session.Solve(
      kDomain.string(), ReadFile(kData / "syntax_error.pddl"), timeout);
  ASSERT_FALSE(broken);
  EXPECT_EQ(broken.error().code, ErrorCode::kPlannerFailed);
  EXPECT_THAT(broken.error().message, HasSubstr("exit status 2"));
  EXPECT_THAT(broken.error().message,
              HasSubstr("problem.pddl:6:1: syntax error"));
  // A wrong problem is the planner's answer, not a broken server.
  EXPECT_EQ(session.starts(), 1);
  EXPECT_TRUE(
      session.Solve(kDomain.string(), ReadFile(kData / "plan.pddl"), timeout));
  EXPECT_EQ(session.starts(), 1);
}

TEST(PlannerSessionTest, ProblemFileIsOverwrittenEachCall) {
  PlannerSession session({NMR_FFPLAN_SERVE});
  const auto timeout = milliseconds(20000);
  ASSERT_TRUE(
      session.Solve(kDomain.string(), ReadFile(kData / "plan.pddl"), timeout));
  const std::string second = ReadFile(kData / "goal_true.pddl");
  ASSERT_TRUE(session.Solve(kDomain.string(), second, timeout));
  EXPECT_EQ(ReadFile(session.folder() / "problem.pddl"), second);
}

TEST(PlannerSessionTest, StopClosesStdinAndTheServerExitsZero) {
  fs::path folder;
  {
    PlannerSession session({NMR_FFPLAN_SERVE});
    ASSERT_TRUE(session.Solve(kDomain.string(), ReadFile(kData / "plan.pddl"),
                              milliseconds(20000)));
    folder = session.folder();
    EXPECT_TRUE(fs::exists(folder / "problem.pddl"));
    const pid_t pid = session.server_pid();
    const int status = session.Stop(milliseconds(5000));
    ASSERT_TRUE(WIFEXITED(status)) << status;
    EXPECT_EQ(WEXITSTATUS(status), 0);
    EXPECT_TRUE(ProcessIsDead(pid));
    EXPECT_EQ(session.server_pid(), -1);
    EXPECT_EQ(session.Stop(), -1);
    // A new server on the next call.
    EXPECT_TRUE(session.Solve(kDomain.string(), ReadFile(kData / "plan.pddl"),
                              milliseconds(20000)));
    EXPECT_EQ(session.starts(), 2);
  }
  EXPECT_FALSE(fs::exists(folder));
}

TEST(PlannerSessionTest, DestructorStopsTheServer) {
  pid_t pid = -1;
  {
    PlannerSession session({NMR_FFPLAN_SERVE});
    ASSERT_TRUE(session.Solve(kDomain.string(), ReadFile(kData / "plan.pddl"),
                              milliseconds(20000)));
    pid = session.server_pid();
  }
  EXPECT_TRUE(ProcessIsDead(pid));
}

TEST(PlannerSessionTest, ServerKilledWhileIdleIsReplaced) {
  PlannerSession session({NMR_FFPLAN_SERVE});
  const std::string problem = ReadFile(kData / "plan.pddl");
  ASSERT_TRUE(session.Solve(kDomain.string(), problem, milliseconds(20000)));
  const pid_t pid = session.server_pid();
  ASSERT_EQ(::kill(pid, SIGKILL), 0);
  // Dead, not reaped: the session reaps it.
  for (int i = 0; i < 1000; ++i) {
    std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
    std::string pid_field, comm, state;
    stat >> pid_field >> comm >> state;
    if (state == "Z") break;
    std::this_thread::sleep_for(milliseconds(10));
  }
  const Expected<Plan> plan =
      session.Solve(kDomain.string(), problem, milliseconds(20000));
  EXPECT_TRUE(plan) << Describe(plan);
  EXPECT_EQ(session.starts(), 2);
  EXPECT_NE(session.server_pid(), pid);
}
#endif  // NMR_FFPLAN_SERVE

// ---------------------------------------------------------------------------
// PlannerSession around fake servers.

TEST(PlannerSessionFakeTest, TimeoutKillsTheGroupAndTheNextCallRestarts) {
  TempDir dir;
  const fs::path marker = dir.path() / "marker";
  PlannerSession session({kFake.string(), "hangs_once", marker.string()});
  const Expected<Plan> plan =
      session.Solve(kDomain.string(), "(problem)", milliseconds(1500));
  ASSERT_FALSE(plan);
  EXPECT_EQ(plan.error().code, ErrorCode::kTimeout) << plan.error().message;
  EXPECT_THAT(plan.error().message, HasSubstr("killed after "));
  EXPECT_THAT(plan.error().message, HasSubstr("(timeout 1500 ms)"));
  EXPECT_THAT(plan.error().message, HasSubstr("searching forever"));
  EXPECT_EQ(session.server_pid(), -1);
  // The background sleep of the server's group went with it.
  const std::string sleep_pid = ReadFile(marker.string() + ".pid");
  ASSERT_FALSE(sleep_pid.empty());
  EXPECT_TRUE(ProcessIsDead(std::stoi(sleep_pid)));

  const Expected<Plan> again =
      session.Solve(kDomain.string(), "(problem)", milliseconds(20000));
  ASSERT_TRUE(again) << Describe(again);
  ASSERT_EQ(again->steps.size(), 1u);
  EXPECT_EQ(again->steps[0].action, "move");
  EXPECT_EQ(session.starts(), 2);
}

TEST(PlannerSessionFakeTest, CrashIsAFailureAndTheNextCallRestarts) {
  TempDir dir;
  PlannerSession session(
      {kFake.string(), "crashes_once", (dir.path() / "marker").string()});
  const Expected<Plan> plan =
      session.Solve(kDomain.string(), "(problem)", milliseconds(20000));
  ASSERT_FALSE(plan);
  EXPECT_EQ(plan.error().code, ErrorCode::kPlannerFailed);
  EXPECT_THAT(plan.error().message, HasSubstr("killed by signal 11 (SIGSEGV)"));
  EXPECT_THAT(plan.error().message, HasSubstr("about to crash"));
  EXPECT_THAT(plan.error().message, HasSubstr("serve_fake.sh"));
  EXPECT_EQ(session.server_pid(), -1);
  const Expected<Plan> again =
      session.Solve(kDomain.string(), "(problem)", milliseconds(20000));
  EXPECT_TRUE(again) << Describe(again);
  EXPECT_EQ(session.starts(), 2);
}

TEST(PlannerSessionFakeTest, GarbageBreaksTheProtocolAndRestarts) {
  PlannerSession session({kFake.string(), "garbage"});
  for (int i = 0; i < 2; ++i) {
    const Expected<Plan> plan =
        session.Solve(kDomain.string(), "(problem)", milliseconds(20000));
    ASSERT_FALSE(plan);
    EXPECT_EQ(plan.error().code, ErrorCode::kPlannerFailed);
    EXPECT_THAT(plan.error().message, HasSubstr("broke the protocol"));
    EXPECT_THAT(plan.error().message, HasSubstr("malformed end line"));
    EXPECT_EQ(session.server_pid(), -1);
  }
  EXPECT_EQ(session.starts(), 2);
}

TEST(PlannerSessionFakeTest, ExitWithoutAnswerIsAFailure) {
  PlannerSession session({kFake.string(), "exits"});
  const Expected<Plan> plan =
      session.Solve(kDomain.string(), "(problem)", milliseconds(20000));
  ASSERT_FALSE(plan);
  EXPECT_EQ(plan.error().code, ErrorCode::kPlannerFailed);
  EXPECT_THAT(plan.error().message,
              HasSubstr("ended before a complete response"));
  EXPECT_THAT(plan.error().message, HasSubstr("exit status 0"));
}

TEST(PlannerSessionFakeTest, StopKillsAServerThatIgnoresEndOfFile) {
  PlannerSession session({kFake.string(), "lingers"});
  ASSERT_TRUE(
      session.Solve(kDomain.string(), "(problem)", milliseconds(20000)));
  const pid_t pid = session.server_pid();
  const int status = session.Stop(milliseconds(200));
  ASSERT_TRUE(WIFSIGNALED(status)) << status;
  EXPECT_EQ(WTERMSIG(status), SIGKILL);
  EXPECT_TRUE(ProcessIsDead(pid));
}

TEST(PlannerSessionFakeTest, StopLetsAScriptServerEndAtEndOfFile) {
  PlannerSession session({kFake.string(), "plan"});
  ASSERT_TRUE(
      session.Solve(kDomain.string(), "(problem)", milliseconds(20000)));
  const int status = session.Stop(milliseconds(5000));
  ASSERT_TRUE(WIFEXITED(status)) << status;
  EXPECT_EQ(WEXITSTATUS(status), 0);
}

TEST(PlannerSessionFakeTest, MissingServerIsNamed) {
  PlannerSession session({"/nonexistent/ffplan_serve"});
  const Expected<Plan> plan =
      session.Solve(kDomain.string(), "(problem)", milliseconds(1000));
  ASSERT_FALSE(plan);
  EXPECT_EQ(plan.error().code, ErrorCode::kPlannerFailed);
  EXPECT_THAT(plan.error().message, HasSubstr("'/nonexistent/ffplan_serve'"));
  EXPECT_EQ(session.starts(), 0);
}

TEST(PlannerSessionFakeTest, RejectsWhatTheProtocolCannotCarry) {
  PlannerSession tabbed({kFake.string(), "plan"},
                        {"-o", "{domain}", "-f", "{problem}", "a\tb"});
  const Expected<Plan> plan =
      tabbed.Solve(kDomain.string(), "(problem)", milliseconds(1000));
  ASSERT_FALSE(plan);
  EXPECT_EQ(plan.error().code, ErrorCode::kInvalidArgument);
  PlannerSession session({kFake.string(), "plan"});
  EXPECT_EQ(session.Solve(kDomain.string(), "(problem)", milliseconds(0))
                .error()
                .code,
            ErrorCode::kInvalidArgument);
  EXPECT_EQ(session.Solve("/nonexistent.pddl", "(problem)", milliseconds(1000))
                .error()
                .code,
            ErrorCode::kIo);
}

}  // namespace
}  // namespace nmr_deliberation::planning
