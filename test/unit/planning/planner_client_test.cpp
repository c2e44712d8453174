#include "nmr_deliberation/planning/planner_client.h"

#include <fcntl.h>
#include <signal.h>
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

namespace nmr_deliberation::planning {
namespace {

namespace fs = std::filesystem;
using std::chrono::milliseconds;
using ::testing::HasSubstr;
using testing_files::ReadFile;
using testing_files::WriteFile;

const fs::path kSourceDir = NMR_SOURCE_DIR;
const fs::path kOutputs = kSourceDir / "test/data/ff_outputs";
const fs::path kFakes = kSourceDir / "test/data/fake_planners";

Expected<Plan> ParseSample(const std::string& name) {
  return ParseFfOutput(ReadFile(kOutputs / name));
}

std::string Describe(const Expected<Plan>& result) {
  return result ? "a plan of " + std::to_string(result->steps.size()) + " steps"
                : ToString(result.error());
}

// Is `pid` gone (or a zombie waiting for its new parent)? Waits for the
// SIGKILL already sent to take effect, for at most ten seconds.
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

// ---------------------------------------------------------------------------
// ParseFfOutput on FF 2.3's own outputs and on broken ones.

TEST(ParseFfOutputTest, ReadsFfsPlan) {
  const Expected<Plan> plan = ParseSample("found_plan.txt");
  ASSERT_TRUE(plan) << Describe(plan);
  ASSERT_EQ(plan->steps.size(), 11u);
  EXPECT_EQ(plan->steps[0].action, "pick");
  EXPECT_EQ(plan->steps[0].args,
            (std::vector<std::string>{"ball4", "rooma", "left"}));
  EXPECT_EQ(plan->steps[2].action, "move");
  EXPECT_EQ(plan->steps[2].args, (std::vector<std::string>{"rooma", "roomb"}));
  EXPECT_EQ(plan->steps[10].action, "drop");
  EXPECT_EQ(plan->steps[10].args,
            (std::vector<std::string>{"ball1", "roomb", "right"}));
}

TEST(ParseFfOutputTest, GoalTrueInTheInitialStateIsTheEmptyPlan) {
  const Expected<Plan> plan = ParseSample("true.txt");
  ASSERT_TRUE(plan) << Describe(plan);
  EXPECT_TRUE(plan->steps.empty());
}

TEST(ParseFfOutputTest, GoalSimplifiedToTrueIsTheEmptyPlan) {
  // FF exits 1 here: only the text tells it is a success.
  const Expected<Plan> plan = ParseSample("static_true.txt");
  ASSERT_TRUE(plan) << Describe(plan);
  EXPECT_TRUE(plan->steps.empty());
}

TEST(ParseFfOutputTest, GoalSimplifiedToFalseIsUnsolvable) {
  for (const char* name : {"static_false.txt", "unreachable.txt"}) {
    const Expected<Plan> plan = ParseSample(name);
    ASSERT_FALSE(plan) << name;
    EXPECT_EQ(plan.error().code, ErrorCode::kUnsolvable) << name;
    EXPECT_THAT(plan.error().message, HasSubstr("simplified to FALSE"));
  }
}

TEST(ParseFfOutputTest, ExhaustedSearchIsUnsolvable) {
  // FF exits 0 here.
  const Expected<Plan> plan = ParseSample("unsolvable.txt");
  ASSERT_FALSE(plan);
  EXPECT_EQ(plan.error().code, ErrorCode::kUnsolvable);
  EXPECT_THAT(plan.error().message, HasSubstr("proven unsolvable"));
}

TEST(ParseFfOutputTest, ErrorReportsAreNoAnswer) {
  for (const char* name : {"domain_syntax_err.txt", "problem_syntax_err.txt",
                           "missing_file.txt", "garbage.txt"}) {
    const Expected<Plan> plan = ParseSample(name);
    ASSERT_FALSE(plan) << name;
    EXPECT_EQ(plan.error().code, ErrorCode::kPlannerFailed) << name;
    EXPECT_THAT(plan.error().message, HasSubstr("no planner answer")) << name;
  }
}

TEST(ParseFfOutputTest, NamesTheLastLineOfAnUnrecognisedOutput) {
  const Expected<Plan> plan = ParseSample("missing_file.txt");
  ASSERT_FALSE(plan);
  EXPECT_THAT(plan.error().message, HasSubstr("'ff: parsing domain file'"));
}

TEST(ParseFfOutputTest, EmptyOutputIsNoAnswer) {
  for (const std::string& text :
       {ReadFile(kOutputs / "empty.txt"), std::string("\n  \n\n")}) {
    const Expected<Plan> plan = ParseFfOutput(text);
    ASSERT_FALSE(plan);
    EXPECT_EQ(plan.error().code, ErrorCode::kPlannerFailed);
    EXPECT_THAT(plan.error().message, HasSubstr("empty output"));
  }
}

TEST(ParseFfOutputTest, TruncatedPlansAreRejected) {
  for (const char* name :
       {"truncated_in_steps.txt", "truncated_after_last_step.txt",
        "truncated_before_statistics.txt"}) {
    const Expected<Plan> plan = ParseSample(name);
    ASSERT_FALSE(plan) << name << " gave " << Describe(plan);
    EXPECT_EQ(plan.error().code, ErrorCode::kPlannerFailed) << name;
    EXPECT_THAT(plan.error().message, HasSubstr("truncated")) << name;
  }
  const Expected<Plan> cut =
      ParseFfOutput("\nff: found legal plan as follows\n\n");
  ASSERT_FALSE(cut);
  EXPECT_THAT(cut.error().message, HasSubstr("truncated"));
}

TEST(ParseFfOutputTest, StepsMustBeNumberedWithoutGap) {
  const Expected<Plan> gap = ParseSample("gap_in_steps.txt");
  ASSERT_FALSE(gap);
  EXPECT_EQ(gap.error().code, ErrorCode::kPlannerFailed);
  EXPECT_THAT(gap.error().message,
              HasSubstr("plan step 4 where step 3 was expected"));

  const Expected<Plan> repeated = ParseSample("repeated_step.txt");
  ASSERT_FALSE(repeated);
  EXPECT_THAT(repeated.error().message,
              HasSubstr("plan step 2 where step 3 was expected"));

  const Expected<Plan> from_one = ParseFfOutput(
      "ff: found legal plan as follows\n\nstep    1: GO_BOAT HOME\n     \n\n"
      "time spent:    0.00 seconds total time\n");
  ASSERT_FALSE(from_one);
  EXPECT_THAT(from_one.error().message,
              HasSubstr("plan step 1 where step 0 was expected"));
}

TEST(ParseFfOutputTest, StepsNeedAnActionAndANumber) {
  const Expected<Plan> no_action = ParseFfOutput(
      "ff: found legal plan as follows\n\nstep    0: \n     \n\n"
      "time spent:    0.00 seconds total time\n");
  ASSERT_FALSE(no_action);
  EXPECT_THAT(no_action.error().message, HasSubstr("has no action name"));

  const Expected<Plan> no_number = ParseFfOutput(
      "ff: found legal plan as follows\n\nstep    0: GO_BOAT HOME\n"
      "        MOVE_TO A B\n     \n\ntime spent:    0.00 seconds total time\n");
  ASSERT_FALSE(no_number);
  EXPECT_THAT(no_number.error().message,
              HasSubstr("line 4: expected plan step 1"));

  const Expected<Plan> no_step_line = ParseFfOutput(
      "ff: found legal plan as follows\n\n0: GO_BOAT HOME\n     \n\n"
      "time spent:    0.00 seconds total time\n");
  ASSERT_FALSE(no_step_line);
  EXPECT_THAT(no_step_line.error().message, HasSubstr("expected 'step'"));
}

TEST(ParseFfOutputTest, ContradictingAnswersAreRejected) {
  const Expected<Plan> plan =
      ParseFfOutput(ReadFile(kOutputs / "found_plan.txt") +
                    "\nff: goal can be simplified to FALSE. No plan will "
                    "solve it\n");
  ASSERT_FALSE(plan);
  EXPECT_EQ(plan.error().code, ErrorCode::kPlannerFailed);
  EXPECT_THAT(plan.error().message, HasSubstr("contradicting answers"));
}

TEST(ParseFfOutputTest, AcceptsCarriageReturnsAndWideStepNumbers) {
  std::string text = "ff: found legal plan as follows\r\n\r\nstep ";
  for (int i = 0; i < 10001; ++i) {
    char line[64];
    std::snprintf(line, sizeof line, "%4d: NOOP X%d\r\n     ", i, i);
    text += line;
  }
  text += "\r\n\r\ntime spent:    0.00 seconds total time\r\n";
  const Expected<Plan> plan = ParseFfOutput(text);
  ASSERT_TRUE(plan) << Describe(plan);
  ASSERT_EQ(plan->steps.size(), 10001u);
  EXPECT_EQ(plan->steps[10000].action, "noop");
  EXPECT_EQ(plan->steps[10000].args, std::vector<std::string>{"x10000"});
}

// ---------------------------------------------------------------------------
// RunPlanner against fake planners.

class RunPlannerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string templ =
        (fs::temp_directory_path() / "planner_client_test.XXXXXX").string();
    ASSERT_NE(::mkdtemp(templ.data()), nullptr);
    dir_ = templ;
    domain_ = dir_ / "domain.pddl";
    WriteFile(domain_, "(define (domain fake))\n");
  }
  void TearDown() override { fs::remove_all(dir_); }

  Expected<Plan> Run(const std::vector<std::string>& command,
                     milliseconds timeout = milliseconds(30000)) {
    return RunPlanner(command, domain_.string(), kProblem, timeout);
  }
  static std::string Fake(const std::string& name) {
    return (kFakes / name).string();
  }

  static constexpr const char* kProblem =
      "(define (problem mission) (:domain fake))\n";
  fs::path dir_;
  fs::path domain_;
};

TEST_F(RunPlannerTest, ReturnsThePlannersPlan) {
  const Expected<Plan> plan =
      Run({Fake("prints_plan.sh"), "-o", "{domain}", "-f", "{problem}"});
  ASSERT_TRUE(plan) << Describe(plan);
  ASSERT_EQ(plan->steps.size(), 3u);
  EXPECT_EQ(plan->steps[0].action, "move_to");
  EXPECT_EQ(plan->steps[0].args,
            (std::vector<std::string>{"home", "t1_start"}));
  EXPECT_EQ(plan->steps[2].action, "go_boat");
}

TEST_F(RunPlannerTest, PassesPathsInAPrivateFolderAndRemovesIt) {
  const Expected<Plan> plan = Run({Fake("echo_args.sh"), "-o", "{domain}", "-f",
                                   "{problem}", "--both={domain},{problem}"});
  ASSERT_FALSE(plan);
  const std::string& message = plan.error().message;
  EXPECT_EQ(plan.error().code, ErrorCode::kPlannerFailed);
  EXPECT_THAT(message, HasSubstr("exit status 7"));
  EXPECT_THAT(message, HasSubstr("arg: " + domain_.string() + "\n"));
  EXPECT_THAT(message, HasSubstr("problem: (define (problem mission)"));

  const std::size_t cwd_at = message.find("cwd: ");
  ASSERT_NE(cwd_at, std::string::npos) << message;
  const std::size_t cwd_end = message.find('\n', cwd_at);
  const fs::path cwd = message.substr(cwd_at + 5, cwd_end - cwd_at - 5);
  EXPECT_THAT(cwd.filename().string(), HasSubstr("nmr_planner."));
  EXPECT_NE(cwd, fs::current_path());
  EXPECT_THAT(message, HasSubstr("arg: " + (cwd / "problem.pddl").string()));
  EXPECT_THAT(message, HasSubstr("arg: --both=" + domain_.string() + "," +
                                 (cwd / "problem.pddl").string()));
  EXPECT_FALSE(fs::exists(cwd)) << cwd << " left behind";
}

TEST_F(RunPlannerTest, RemovesThePrivateFolderAndWhatThePlannerLeftInIt) {
  const fs::path record = dir_ / "cwd.txt";
  const Expected<Plan> plan =
      Run({Fake("prints_plan.sh"), "--record", record.string(), "-o",
           "{domain}", "-f", "{problem}"});
  ASSERT_TRUE(plan) << Describe(plan);
  std::string cwd = ReadFile(record);
  ASSERT_FALSE(cwd.empty());
  cwd.pop_back();  // newline
  EXPECT_THAT(cwd, HasSubstr("nmr_planner."));
  EXPECT_FALSE(fs::exists(cwd)) << cwd << " left behind";
}

TEST_F(RunPlannerTest, RelativePathsAreTheCallersNotThePrivateFolders) {
  const fs::path caller_cwd = fs::current_path();
  fs::current_path(dir_);
  const std::string command =
      fs::relative(kFakes / "prints_plan.sh", dir_).string();
  ASSERT_NE(command.find('/'), std::string::npos);
  const Expected<Plan> plan =
      RunPlanner({command, "-o", "{domain}", "-f", "{problem}"}, "domain.pddl",
                 kProblem, milliseconds(30000));
  fs::current_path(caller_cwd);
  ASSERT_TRUE(plan) << Describe(plan);
  EXPECT_EQ(plan->steps.size(), 3u);
}

TEST_F(RunPlannerTest, ReadsAPlanLargerThanAPipeWhileStderrFillsUp) {
  const Expected<Plan> plan = Run({Fake("large_plan.sh"), "5000"});
  ASSERT_TRUE(plan) << Describe(plan);
  ASSERT_EQ(plan->steps.size(), 5000u);
  EXPECT_EQ(plan->steps[4999].action, "step_action");
  EXPECT_EQ(plan->steps[4999].args, std::vector<std::string>{"object_4999"});
}

TEST_F(RunPlannerTest, KillsAHangingPlannerWithItsGroupAtTheTimeout) {
  const fs::path record = dir_ / "pid.txt";
  const Expected<Plan> plan =
      Run({Fake("hangs.sh"), record.string()}, milliseconds(1500));
  ASSERT_FALSE(plan);
  EXPECT_EQ(plan.error().code, ErrorCode::kTimeout);
  EXPECT_THAT(plan.error().message, HasSubstr("killed after "));
  EXPECT_THAT(plan.error().message, HasSubstr("(timeout 1500 ms)"));
  EXPECT_THAT(plan.error().message, HasSubstr("searching forever"));

  std::ifstream in(record);
  pid_t background = 0;
  std::string cwd;
  in >> background >> cwd;
  ASSERT_GT(background, 0) << "the fake planner did not start in time";
  EXPECT_TRUE(ProcessIsDead(background))
      << "process " << background << " of the planner's group survived";
  EXPECT_FALSE(fs::exists(cwd)) << cwd << " left behind";
}

TEST_F(RunPlannerTest, APlannerThatClosedItsPipesIsStillWaitedFor) {
  const Expected<Plan> plan =
      Run({Fake("hangs_closed_pipes.sh")}, milliseconds(200));
  ASSERT_FALSE(plan);
  EXPECT_EQ(plan.error().code, ErrorCode::kTimeout) << plan.error().message;
}

TEST_F(RunPlannerTest, APlanCountsOnlyOnceThePlannerExited) {
  const Expected<Plan> plan =
      Run({Fake("prints_then_hangs.sh")}, milliseconds(200));
  ASSERT_FALSE(plan) << Describe(plan);
  EXPECT_EQ(plan.error().code, ErrorCode::kTimeout);
}

TEST_F(RunPlannerTest, KillsWhatAnExitedPlannerLeftInItsGroup) {
  const fs::path record = dir_ / "pid.txt";
  const Expected<Plan> plan =
      Run({Fake("exits_leaving_child.sh"), record.string()});
  ASSERT_TRUE(plan) << Describe(plan);
  EXPECT_EQ(plan->steps.size(), 1u);
  std::ifstream in(record);
  pid_t background = 0;
  in >> background;
  ASSERT_GT(background, 0);
  EXPECT_TRUE(ProcessIsDead(background))
      << "process " << background << " of the planner's group survived";
}

TEST_F(RunPlannerTest, ReportsACrashWithItsSignalAndStderr) {
  const Expected<Plan> plan = Run({Fake("crashes.sh")});
  ASSERT_FALSE(plan);
  EXPECT_EQ(plan.error().code, ErrorCode::kPlannerFailed);
  EXPECT_THAT(plan.error().message, HasSubstr("killed by signal 11 (SIGSEGV)"));
  EXPECT_THAT(plan.error().message, HasSubstr("about to crash"));
}

TEST_F(RunPlannerTest, ReportsGarbageWithTheExitStatus) {
  const Expected<Plan> plan = Run({Fake("garbage.sh")});
  ASSERT_FALSE(plan);
  EXPECT_EQ(plan.error().code, ErrorCode::kPlannerFailed);
  EXPECT_THAT(plan.error().message, HasSubstr("exit status 0"));
  EXPECT_THAT(plan.error().message, HasSubstr("no planner answer"));
  EXPECT_THAT(plan.error().message, HasSubstr("stderr empty"));
}

TEST_F(RunPlannerTest, KeepsTheExitStatusAndStderrOfAFailure) {
  const Expected<Plan> plan = Run({Fake("fails.sh")});
  ASSERT_FALSE(plan);
  EXPECT_EQ(plan.error().code, ErrorCode::kPlannerFailed);
  EXPECT_THAT(plan.error().message, HasSubstr("exit status 2"));
  EXPECT_THAT(plan.error().message,
              HasSubstr("domain.pddl:3:17: unknown requirement ':fluents'"));
}

TEST_F(RunPlannerTest, KeepsOnlyTheTailOfALongStderr) {
  const Expected<Plan> plan = Run({Fake("noisy_stderr.sh")});
  ASSERT_FALSE(plan);
  EXPECT_EQ(plan.error().code, ErrorCode::kPlannerFailed);
  EXPECT_THAT(plan.error().message, HasSubstr("exit status 5"));
  EXPECT_THAT(plan.error().message,
              HasSubstr("internal error: out of memory in search"));
  EXPECT_THAT(plan.error().message, HasSubstr("stderr: ..."));
  EXPECT_LT(plan.error().message.size(), 4000u);
}

TEST_F(RunPlannerTest, ReportsUnsolvable) {
  const Expected<Plan> plan = Run({Fake("unsolvable.sh")});
  ASSERT_FALSE(plan);
  EXPECT_EQ(plan.error().code, ErrorCode::kUnsolvable);
  EXPECT_THAT(plan.error().message, HasSubstr("exit status 3"));
  EXPECT_THAT(plan.error().message, HasSubstr("proven unsolvable"));
}

TEST_F(RunPlannerTest, NamesAMissingExecutable) {
  const Expected<Plan> by_path = Run({"/nonexistent/ffplan", "{domain}"});
  ASSERT_FALSE(by_path);
  EXPECT_EQ(by_path.error().code, ErrorCode::kPlannerFailed);
  EXPECT_THAT(by_path.error().message, HasSubstr("'/nonexistent/ffplan'"));
  EXPECT_THAT(by_path.error().message, HasSubstr("No such file or directory"));

  const Expected<Plan> on_path = Run({"nmr-no-such-planner"});
  ASSERT_FALSE(on_path);
  EXPECT_EQ(on_path.error().code, ErrorCode::kPlannerFailed);
  EXPECT_THAT(on_path.error().message, HasSubstr("'nmr-no-such-planner'"));
  EXPECT_THAT(on_path.error().message, HasSubstr("PATH"));
}

TEST_F(RunPlannerTest, NamesANonExecutableFile) {
  const Expected<Plan> plan = Run({Fake("not_executable.sh")});
  ASSERT_FALSE(plan);
  EXPECT_EQ(plan.error().code, ErrorCode::kPlannerFailed);
  EXPECT_THAT(plan.error().message, HasSubstr("not_executable.sh"));
  EXPECT_THAT(plan.error().message, HasSubstr("Permission denied"));
}

TEST_F(RunPlannerTest, ChildGetsNoDescriptorSignalSetupOrGroupOfTheCaller) {
  const int leaked = ::open("/dev/null", O_RDONLY);  // no O_CLOEXEC
  ASSERT_GE(leaked, 0);
  struct sigaction ignore {};
  struct sigaction old_pipe {};
  ignore.sa_handler = SIG_IGN;
  ::sigaction(SIGPIPE, &ignore, &old_pipe);
  sigset_t usr1;
  sigset_t old_mask;
  sigemptyset(&usr1);
  sigaddset(&usr1, SIGUSR1);
  ::pthread_sigmask(SIG_BLOCK, &usr1, &old_mask);

  const Expected<Plan> plan =
      Run({Fake("shows_process.sh"), std::to_string(leaked)});

  ::pthread_sigmask(SIG_SETMASK, &old_mask, nullptr);
  ::sigaction(SIGPIPE, &old_pipe, nullptr);
  ::close(leaked);
  ASSERT_FALSE(plan);
  const std::string& message = plan.error().message;
  EXPECT_THAT(message, HasSubstr("fd " + std::to_string(leaked) + ": closed"));
  // Signals 1-31 (glibc keeps its internal 32 and 33 ignored in the child).
  for (const std::string field : {"SigIgn:\t", "SigBlk:\t"}) {
    const std::size_t mask_at = message.find(field);
    ASSERT_NE(mask_at, std::string::npos) << message;
    const unsigned long long mask =
        std::stoull(message.substr(mask_at + field.size(), 16), nullptr, 16);
    EXPECT_EQ(mask & 0x7fffffffULL, 0u) << field << " of the planner";
  }
  const std::size_t at = message.find("pid ");
  ASSERT_NE(at, std::string::npos) << message;
  std::istringstream ids(message.substr(at));
  std::string word;
  long pid = 0;
  long pgrp = 0;
  ids >> word >> pid >> word >> pgrp;
  EXPECT_EQ(pid, pgrp) << "the planner does not lead a group of its own";
  EXPECT_NE(pgrp, static_cast<long>(::getpgrp()));
}

TEST_F(RunPlannerTest, RejectsAMissingDomainFile) {
  const Expected<Plan> plan =
      RunPlanner({Fake("prints_plan.sh")}, (dir_ / "nope.pddl").string(),
                 kProblem, milliseconds(1000));
  ASSERT_FALSE(plan);
  EXPECT_EQ(plan.error().code, ErrorCode::kIo);
  EXPECT_THAT(plan.error().message, HasSubstr("nope.pddl"));
}

TEST_F(RunPlannerTest, RejectsAnEmptyCommandOrTimeout) {
  const Expected<Plan> no_command = Run({});
  ASSERT_FALSE(no_command);
  EXPECT_EQ(no_command.error().code, ErrorCode::kInvalidArgument);
  const Expected<Plan> no_time = Run({Fake("prints_plan.sh")}, milliseconds(0));
  ASSERT_FALSE(no_time);
  EXPECT_EQ(no_time.error().code, ErrorCode::kInvalidArgument);
}

#ifdef NMR_FFPLAN
// ---------------------------------------------------------------------------
// RunPlanner with the package's own planner (the ffplan target, built
// before this test).

constexpr const char* kGripperDomain = R"((define (domain gripper)
  (:requirements :strips :typing)
  (:types room ball gripper)
  (:predicates (at-robby ?r - room) (at ?b - ball ?r - room)
               (free ?g - gripper) (carry ?b - ball ?g - gripper))
  (:action move
    :parameters (?from ?to - room)
    :precondition (at-robby ?from)
    :effect (and (at-robby ?to) (not (at-robby ?from))))
  (:action pick
    :parameters (?b - ball ?r - room ?g - gripper)
    :precondition (and (at ?b ?r) (at-robby ?r) (free ?g))
    :effect (and (carry ?b ?g) (not (at ?b ?r)) (not (free ?g))))
  (:action drop
    :parameters (?b - ball ?r - room ?g - gripper)
    :precondition (and (carry ?b ?g) (at-robby ?r))
    :effect (and (at ?b ?r) (free ?g) (not (carry ?b ?g)))))
)";

std::string GripperProblem(const std::string& goal) {
  return "(define (problem one-ball) (:domain gripper)\n"
         "  (:objects rooma roomb - room ball1 - ball left - gripper)\n"
         "  (:init (at-robby rooma) (at ball1 rooma) (free left))\n"
         "  (:goal " +
         goal + "))\n";
}

class RunFfplanTest : public RunPlannerTest {
 protected:
  void SetUp() override {
    RunPlannerTest::SetUp();
    WriteFile(domain_, kGripperDomain);
  }
  Expected<Plan> Solve(const std::string& problem) {
    return RunPlanner({NMR_FFPLAN, "-o", "{domain}", "-f", "{problem}"},
                      domain_.string(), problem, milliseconds(30000));
  }
};

TEST_F(RunFfplanTest, ReturnsFfplansPlan) {
  const Expected<Plan> plan = Solve(GripperProblem("(at ball1 roomb)"));
  ASSERT_TRUE(plan) << Describe(plan);
  ASSERT_EQ(plan->steps.size(), 3u);
  EXPECT_EQ(plan->steps[0].action, "pick");
  EXPECT_EQ(plan->steps[0].args,
            (std::vector<std::string>{"ball1", "rooma", "left"}));
  EXPECT_EQ(plan->steps[1].action, "move");
  EXPECT_EQ(plan->steps[1].args, (std::vector<std::string>{"rooma", "roomb"}));
  EXPECT_EQ(plan->steps[2].action, "drop");
  EXPECT_EQ(plan->steps[2].args,
            (std::vector<std::string>{"ball1", "roomb", "left"}));
}

TEST_F(RunFfplanTest, AGoalThatHoldsIsTheEmptyPlan) {
  const Expected<Plan> plan =
      Solve(GripperProblem("(and (at ball1 rooma) (free left))"));
  ASSERT_TRUE(plan) << Describe(plan);
  EXPECT_TRUE(plan->steps.empty());
}

TEST_F(RunFfplanTest, AnUnsolvableProblemIsUnsolvable) {
  // Both facts are reachable, never together.
  const Expected<Plan> plan =
      Solve(GripperProblem("(and (carry ball1 left) (free left))"));
  ASSERT_FALSE(plan) << Describe(plan);
  EXPECT_EQ(plan.error().code, ErrorCode::kUnsolvable) << plan.error().message;
  EXPECT_THAT(plan.error().message, HasSubstr("exit status 3"));
}

TEST_F(RunFfplanTest, AParseErrorKeepsFfplansLocatedMessage) {
  const Expected<Plan> plan =
      Solve("(define (problem broken) (:domain gripper)\n  (:init (at-robby");
  ASSERT_FALSE(plan) << Describe(plan);
  EXPECT_EQ(plan.error().code, ErrorCode::kPlannerFailed);
  EXPECT_THAT(plan.error().message, HasSubstr("exit status 2"));
  EXPECT_THAT(plan.error().message, HasSubstr("problem.pddl:"));
}
#endif  // NMR_FFPLAN

}  // namespace
}  // namespace nmr_deliberation::planning
