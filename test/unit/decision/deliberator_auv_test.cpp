// The cycle on the shipped AUV theory, mission and domain, with the real
// ffplan as the planner: the first cycles of the paper's mission.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <memory>

#include "nmr_deliberation/decision/deliberator.h"
#include "nmr_deliberation/decision/options.h"

namespace nmr_deliberation::decision {
namespace {

class AuvCycleTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    reasoning::EngineOptions options;
    options.nmr_dir = NMR_SOURCE_DIR "/rules/nmr";
    auto engine = reasoning::Engine::Create(options);
    ASSERT_TRUE(engine.ok()) << engine.error().message;
    engine_ = std::move(engine).value().release();
    auto files = RuleFiles(NMR_SOURCE_DIR "/rules/auv");
    ASSERT_TRUE(files.ok()) << files.error().message;
    auto theory = engine_->LoadTheory(*files);
    ASSERT_TRUE(theory.ok()) << theory.error().message;
    hash_ = theory->hash;
  }

  void SetUp() override {
    ASSERT_NE(engine_, nullptr);
    auto mission =
        LoadMission(NMR_SOURCE_DIR "/config/missions/two_transects.yaml");
    ASSERT_TRUE(mission.ok()) << mission.error().message;
    auto writer = ProblemWriter::FromDomainFile(kDomain, mission->Objects());
    ASSERT_TRUE(writer.ok()) << writer.error().message;
    DeliberatorOptions options;
    options.rules_hash = hash_;
    deliberator_ = std::make_unique<Deliberator>(options, *mission, *writer,
                                                 *engine_, planner_, clock_);
  }

  // The vehicle at home, at the surface, everything healthy.
  void ObserveStart(double t, double battery = 100.0) {
    ObservationStore& store = deliberator_->observations();
    const std::vector<std::pair<std::string, std::string>> resources = {
        {"gps", "captured"},
        {"usbl", "not_captured"},
        {"localization", "precise"},
        {"camera", "off"},
        {"vertical_mode", "surface"},
        {"motors", "idle"},
        {"temperature_sensor", "ok"},
        {"pressure_sensor", "ok"},
        {"leak_sensor", "ok"},
        {"water_ingress", "dry"},
        {"place", "home"}};
    for (const auto& [name, state] : resources) {
      store.UpdateResource(name, state, t);
    }
    store.UpdateDatum("position", {0.0, 0.0, 0.0}, t);
    store.UpdateDatum("battery", {battery}, t);
    store.UpdateDatum("localization_precision", {0.5}, t);
  }

  static constexpr const char* kDomain = NMR_SOURCE_DIR "/pddl/auv_domain.pddl";
  static reasoning::Engine* engine_;
  static std::string hash_;
  SteadyClock clock_;
  ProcessPlanner planner_{{NMR_FFPLAN, "-o", "{domain}", "-f", "{problem}"},
                          kDomain,
                          std::chrono::milliseconds(5000)};
  std::unique_ptr<Deliberator> deliberator_;
};

reasoning::Engine* AuvCycleTest::engine_ = nullptr;
std::string AuvCycleTest::hash_;

TEST_F(AuvCycleTest, TheMissionStartsWithAMoveToATransect) {
  ObserveStart(1.0);
  const Decision d = deliberator_->Cycle(1.0);
  EXPECT_EQ(d.outcome, outcome::kPlan) << Summary(d);
  // Both transects are goals; the order is the planner's (doc/decision_node.md:
  // the rule files, not the node, choose among goals).
  ASSERT_EQ(d.action, "move_to") << Summary(d);
  ASSERT_EQ(d.action_args.size(), 2u);
  EXPECT_EQ(d.action_args[0], "home");
  EXPECT_TRUE(d.action_args[1] == "t1_start" || d.action_args[1] == "t2_start")
      << Summary(d);
  EXPECT_EQ(d.trigger_id, 1u);
  ASSERT_FALSE(d.plan.empty());
  EXPECT_EQ(d.plan.front(), "(move_to home " + d.action_args[1] + ")");
  EXPECT_NE(std::find(d.goals.begin(), d.goals.end(),
                      "transect_done(t1_start,t1_end)"),
            d.goals.end())
      << Summary(d);
  EXPECT_EQ(d.rules_hash, hash_);
  // Next cycle, the move runs: nothing new is sent.
  deliberator_->observations().UpdateSkillStatus(
      1, SkillCall{d.action, d.action_args}, SkillState::kRunning, "");
  ObserveStart(2.0);
  const Decision next = deliberator_->Cycle(2.0);
  EXPECT_EQ(next.outcome, outcome::kContinue) << Summary(next);
  EXPECT_EQ(next.trigger_id, 0u);
  EXPECT_EQ(ActionTerm(next), ActionTerm(d));
}

TEST_F(AuvCycleTest, WaterIngressShutsDownAtOnce) {
  ObserveStart(1.0);
  deliberator_->observations().UpdateResource("water_ingress", "detected", 1.0);
  const Decision d = deliberator_->Cycle(1.0);
  EXPECT_EQ(d.outcome, outcome::kSafety) << Summary(d);
  EXPECT_EQ(ActionTerm(d), "shut_down");
  EXPECT_TRUE(d.plan.empty());
}

TEST_F(AuvCycleTest, EveryFallbackCauseHasAnAction) {
  for (const char* cause :
       {"planner_failed", "planner_timeout", "unsolvable", "no_verified_action",
        "skill_layer_silent", "no_skill_status"}) {
    ObserveStart(1.0);
    auto set = engine_->SetObservations(
        {"resource(vertical_mode,surface)", "resource(place,home)",
         "waypoint(home)", std::string("decision_failure(") + cause + ")"});
    ASSERT_TRUE(set.ok());
    auto result = engine_->ComputeExtension();
    ASSERT_TRUE(result.ok()) << result.error().message;
    EXPECT_FALSE(result->extension.SafeActions().empty()) << cause;
  }
}

}  // namespace
}  // namespace nmr_deliberation::decision
