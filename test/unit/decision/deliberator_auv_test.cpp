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
    deliberator_ = MakeDeliberator(planner_);
  }

  // A Deliberator on the shipped theory, mission and domain with `planner`.
  std::unique_ptr<Deliberator> MakeDeliberator(Planner& planner) {
    auto mission =
        LoadMission(NMR_SOURCE_DIR "/config/missions/two_transects.yaml");
    EXPECT_TRUE(mission.ok()) << mission.error().message;
    auto writer = ProblemWriter::FromDomainFile(kDomain, mission->Objects());
    EXPECT_TRUE(writer.ok()) << writer.error().message;
    DeliberatorOptions options;
    options.rules_hash = hash_;
    return std::make_unique<Deliberator>(options, *mission, *writer, *engine_,
                                         planner, clock_);
  }

  // The vehicle at home, at the surface, everything healthy.
  void ObserveStart(double t, double battery = 100.0) {
    ObserveStart(deliberator_->observations(), t, battery);
  }
  static void ObserveStart(ObservationStore& store, double t,
                           double battery = 100.0) {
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
  EXPECT_EQ(d.outcome, Outcome::kPlan) << Summary(d);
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
  EXPECT_EQ(next.outcome, Outcome::kContinue) << Summary(next);
  EXPECT_EQ(next.trigger_id, 0u);
  EXPECT_EQ(ActionTerm(next), ActionTerm(d));
}

TEST_F(AuvCycleTest, WaterIngressShutsDownAtOnce) {
  ObserveStart(1.0);
  deliberator_->observations().UpdateResource("water_ingress", "detected", 1.0);
  const Decision d = deliberator_->Cycle(1.0);
  EXPECT_EQ(d.outcome, Outcome::kSafety) << Summary(d);
  EXPECT_EQ(ActionTerm(d), "shut_down");
  EXPECT_TRUE(d.plan.empty());
}

// planner_command may name any planner: its answer is validated against
// the domain and the problem written before its first step is verified. An
// unknown action or object is the fallback planner_failed, never a trigger
// the skill layer would refuse.
TEST_F(AuvCycleTest, AnotherPlannersInvalidPlanIsAPlannerFailure) {
  const std::vector<std::pair<std::string, std::string>> answers = {
      {"TELEPORT HOME T1_START", "no action 'teleport' in the domain"},
      {"MOVE_TO HOME ATLANTIS", "no object 'atlantis'"}};
  for (const auto& [step, why] : answers) {
    ProcessPlanner fake(
        {NMR_SOURCE_DIR "/test/data/fake_planners/prints_given_plan.sh", step,
         "-o", "{domain}", "-f", "{problem}"},
        kDomain, std::chrono::milliseconds(5000));
    auto deliberator = MakeDeliberator(fake);
    for (double t = 1.0; t <= 3.0; t += 1.0) {
      ObserveStart(deliberator->observations(), t);
      const Decision d = deliberator->Cycle(t);
      // The fallback, then the same fallback action running on.
      EXPECT_EQ(d.outcome, t == 1.0 ? Outcome::kFallback : Outcome::kContinue)
          << Summary(d);
      EXPECT_EQ(d.fallback_cause, "planner_failed") << Summary(d);
      EXPECT_NE(d.reason.find(why), std::string::npos) << d.reason;
      // At the surface the fallback holds; it is sent once, then runs.
      EXPECT_EQ(ActionTerm(d), "hold") << Summary(d);
      if (d.trigger_id != 0) {
        deliberator->observations().UpdateSkillStatus(
            d.trigger_id, SkillCall{d.action, d.action_args},
            SkillState::kRunning, "");
      }
      EXPECT_EQ(d.trigger_id != 0, t == 1.0) << Summary(d);
    }
  }
}

// A planned step the skill layer refuses at once is not sent again: the
// theory does not verify a step that failed (v_failed), so the planner's
// answer, the same every cycle, becomes the fallback, sent once.
TEST_F(AuvCycleTest, ARefusedStepIsNotSentEveryCycle) {
  int move_triggers = 0;
  int triggers = 0;
  for (double t = 1.0; t <= 6.0; t += 1.0) {
    ObserveStart(t);
    const Decision d = deliberator_->Cycle(t);
    if (d.trigger_id == 0) continue;
    ++triggers;
    const SkillCall call{d.action, d.action_args};
    if (d.action == "move_to") {
      ++move_triggers;
      deliberator_->observations().UpdateSkillStatus(
          d.trigger_id, call, SkillState::kFailure, "refused: motors busy");
    } else {
      EXPECT_EQ(d.outcome, Outcome::kFallback) << Summary(d);
      EXPECT_EQ(d.fallback_cause, "no_verified_action") << Summary(d);
      EXPECT_NE(d.reason.find("next_action(move_to(home,"), std::string::npos)
          << d.reason;
      deliberator_->observations().UpdateSkillStatus(d.trigger_id, call,
                                                     SkillState::kRunning, "");
    }
  }
  EXPECT_EQ(move_triggers, 1);
  EXPECT_EQ(triggers, 2);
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
