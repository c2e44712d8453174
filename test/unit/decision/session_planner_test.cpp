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

namespace nmr_deliberation::decision {
namespace {

namespace fs = std::filesystem;
using std::chrono::milliseconds;
using ::testing::HasSubstr;

const fs::path kSourceDir = NMR_SOURCE_DIR;
const fs::path kData = kSourceDir / "test/data/planner_session";
const fs::path kFake = kSourceDir / "test/data/fake_planners/serve_fake.sh";
const std::vector<std::string> kArguments = {"-o", "{domain}", "-f",
                                             "{problem}"};

std::string ReadFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  EXPECT_TRUE(in.good()) << "cannot read " << path;
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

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

}  // namespace
}  // namespace nmr_deliberation::decision
