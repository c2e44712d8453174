// SessionPlanner through the cycle's Planner interface.
#include "nmr_deliberation/decision/session_planner.h"

#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "../common/test_files.h"

#include "nmr_deliberation/decision/options.h"

namespace nmr_deliberation::decision {
namespace {

namespace fs = std::filesystem;
using std::chrono::milliseconds;
using ::testing::HasSubstr;
using testing_files::ReadFile;

const fs::path kSourceDir = NMR_SOURCE_DIR;
const fs::path kData = kSourceDir / "test/data/planner_session";
const fs::path kFake = kSourceDir / "test/data/fake_planners/serve_fake.sh";
const std::vector<std::string> kArguments = {"-o", "{domain}", "-f",
                                             "{problem}"};

#ifdef NMR_FFPLAN_SERVE
TEST(SessionPlannerTest, PlansThroughThePlannerInterface) {
  auto session = std::make_unique<SessionPlanner>(
      std::vector<std::string>{NMR_FFPLAN_SERVE}, kArguments,
      (kData / "domain.pddl").string(), milliseconds(20000));
  const SessionPlanner& view = *session;
  std::unique_ptr<Planner> planner = std::move(session);

  const Expected<planning::Plan> plan =
      planner->Solve(ReadFile(kData / "plan.pddl"));
  ASSERT_TRUE(plan) << ToString(plan.error());
  ASSERT_EQ(plan->steps.size(), 3u);
  EXPECT_EQ(plan->steps[1].action, "drive");
  EXPECT_EQ(plan->steps[1].args, (std::vector<std::string>{"b", "c"}));

  const Expected<planning::Plan> unsolvable =
      planner->Solve(ReadFile(kData / "unsolvable.pddl"));
  ASSERT_FALSE(unsolvable);
  EXPECT_EQ(unsolvable.error().code, ErrorCode::kUnsolvable);

  const Expected<planning::Plan> empty =
      planner->Solve(ReadFile(kData / "goal_true.pddl"));
  ASSERT_TRUE(empty) << ToString(empty.error());
  EXPECT_TRUE(empty->steps.empty());
  EXPECT_EQ(view.session().starts(), 1);
}
#endif

TEST(SessionPlannerTest, TimeoutThroughThePlannerInterface) {
  const fs::path marker =
      fs::temp_directory_path() /
      ("session_planner_test." + std::to_string(::getpid()) + ".marker");
  fs::remove(marker);
  {
    SessionPlanner session({kFake.string(), "hangs_once", marker.string()},
                           kArguments, (kData / "domain.pddl").string(),
                           milliseconds(300));
    Planner& planner = session;
    const Expected<planning::Plan> plan = planner.Solve("(problem)");
    ASSERT_FALSE(plan);
    EXPECT_EQ(plan.error().code, ErrorCode::kTimeout);
    EXPECT_THAT(plan.error().message, HasSubstr("(timeout 300 ms)"));
    const Expected<planning::Plan> again = planner.Solve("(problem)");
    EXPECT_TRUE(again) << ToString(again.error());
    EXPECT_EQ(session.session().starts(), 2);
  }
  fs::remove(marker);
  fs::remove(marker.string() + ".pid");
}

TEST(PlannerModeTest, DefaultIsSessionForThePackagesFfplanOnly) {
  // A folder with an executable ffplan_serve in it.
  const fs::path dir =
      fs::temp_directory_path() /
      ("session_planner_test." + std::to_string(::getpid()) + ".bin");
  fs::create_directories(dir);
  const std::string ffplan = (dir / "ffplan").string();
  { std::ofstream(dir / "ffplan_serve") << "#!/bin/sh\n"; }
  fs::permissions(dir / "ffplan_serve", fs::perms::owner_all);
  const std::vector<std::string> package = {ffplan, "-o", "{domain}", "-f",
                                            "{problem}"};
  const std::vector<std::string> other = {"/usr/bin/ff", "-o", "{domain}", "-f",
                                          "{problem}"};
  EXPECT_EQ(*ResolvePlannerMode("", package, ffplan), PlannerMode::kSession);
  EXPECT_EQ(*ResolvePlannerMode("session", package, ffplan),
            PlannerMode::kSession);
  EXPECT_EQ(*ResolvePlannerMode("process", package, ffplan),
            PlannerMode::kProcess);
  EXPECT_EQ(*ResolvePlannerMode("", other, ffplan), PlannerMode::kProcess);
  EXPECT_EQ(*ResolvePlannerMode("process", other, ffplan),
            PlannerMode::kProcess);
  const Expected<PlannerMode> wrong =
      ResolvePlannerMode("session", other, ffplan);
  ASSERT_FALSE(wrong);
  EXPECT_EQ(wrong.error().code, ErrorCode::kInvalidArgument);
  EXPECT_THAT(wrong.error().message, HasSubstr("~planner_mode"));
  EXPECT_THAT(wrong.error().message, HasSubstr("/usr/bin/ff"));
  const Expected<PlannerMode> word =
      ResolvePlannerMode("fast", package, ffplan);
  ASSERT_FALSE(word);
  EXPECT_THAT(word.error().message, HasSubstr("\"fast\""));
  EXPECT_EQ(FfplanServePath(ffplan), (dir / "ffplan_serve").string());
  EXPECT_EQ(FfplanServePath("ffplan"), "ffplan_serve");

  fs::remove(dir / "ffplan_serve");
  // No server next to ffplan: the default is a process per cycle, and
  // "session" is refused.
  EXPECT_EQ(*ResolvePlannerMode("", package, ffplan), PlannerMode::kProcess);
  const Expected<PlannerMode> missing =
      ResolvePlannerMode("session", package, ffplan);
  ASSERT_FALSE(missing);
  EXPECT_THAT(missing.error().message, HasSubstr("ffplan_serve"));
  fs::remove_all(dir);
}

TEST(PlannerModeTest, MakePlannerBuildsTheResolvedKind) {
  const std::vector<std::string> argv = {"/opt/x/ffplan", "-o", "{domain}",
                                         "-f", "{problem}"};
  const std::unique_ptr<Planner> session =
      MakePlanner(PlannerMode::kSession, argv, "d.pddl", milliseconds(1000));
  const auto* as_session = dynamic_cast<const SessionPlanner*>(session.get());
  ASSERT_NE(as_session, nullptr);
  EXPECT_EQ(as_session->session().starts(), 0);  // started at the first Solve
  const std::unique_ptr<Planner> process =
      MakePlanner(PlannerMode::kProcess, argv, "d.pddl", milliseconds(1000));
  EXPECT_NE(dynamic_cast<const ProcessPlanner*>(process.get()), nullptr);
}

#ifdef NMR_FFPLAN_SERVE
TEST(PlannerModeTest, SessionFromTheNodesCommandPlans) {
  // The node's default command, with ffplan resolved to the built one.
  const fs::path ffplan = fs::path(NMR_FFPLAN_SERVE).parent_path() / "ffplan";
  const std::unique_ptr<Planner> planner =
      MakePlanner(PlannerMode::kSession,
                  {ffplan.string(), "-o", "{domain}", "-f", "{problem}"},
                  (kData / "domain.pddl").string(), milliseconds(20000));
  const Expected<planning::Plan> plan =
      planner->Solve(ReadFile(kData / "plan.pddl"));
  ASSERT_TRUE(plan) << ToString(plan.error());
  EXPECT_EQ(plan->steps.size(), 3u);
}
#endif

TEST(PlannerModeTest, NodeParameterIsResolvedAndChecked) {
  const fs::path dir =
      fs::temp_directory_path() /
      ("session_planner_test." + std::to_string(::getpid()) + ".options");
  fs::create_directories(dir / "rules");
  fs::create_directories(dir / "nmr");
  std::ofstream(dir / "rules" / "a.pl") << "a :: true -> a.\n";
  std::ofstream(dir / "domain.pddl") << "(define (domain d))\n";
  std::ofstream(dir / "mission.yaml") << "name: m\n";
  for (const char* name : {"ffplan", "ffplan_serve"}) {
    std::ofstream(dir / name) << "#!/bin/sh\n";
    fs::permissions(dir / name, fs::perms::owner_all);
  }
  Options defaults;
  defaults.rules_dir = (dir / "rules").string();
  defaults.nmr_dir = (dir / "nmr").string();
  defaults.domain = (dir / "domain.pddl").string();
  defaults.mission = (dir / "mission.yaml").string();
  defaults.planner_command = "ffplan -o {domain} -f {problem}";
  const std::string ffplan = (dir / "ffplan").string();

  auto by_default = OptionsFromParameters({}, defaults, ffplan);
  ASSERT_TRUE(by_default.ok()) << by_default.error().message;
  EXPECT_EQ(by_default->planner_mode, PlannerMode::kSession);
  auto process = OptionsFromParameters(
      {{"planner_mode", std::string("process")}}, defaults, ffplan);
  ASSERT_TRUE(process.ok()) << process.error().message;
  EXPECT_EQ(process->planner_mode, PlannerMode::kProcess);
  auto other = OptionsFromParameters(
      {{"planner_command", std::string("/bin/true {problem}")}}, defaults,
      ffplan);
  ASSERT_TRUE(other.ok()) << other.error().message;
  EXPECT_EQ(other->planner_mode, PlannerMode::kProcess);
  auto refused = OptionsFromParameters(
      {{"planner_command", std::string("/bin/true {problem}")},
       {"planner_mode", std::string("session")}},
      defaults, ffplan);
  ASSERT_FALSE(refused.ok());
  EXPECT_THAT(refused.error().message, HasSubstr("~planner_mode"));
  auto wrong_type =
      OptionsFromParameters({{"planner_mode", 1}}, defaults, ffplan);
  ASSERT_FALSE(wrong_type.ok());
  EXPECT_THAT(wrong_type.error().message, HasSubstr("~planner_mode"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace nmr_deliberation::decision
