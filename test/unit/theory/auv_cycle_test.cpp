// The AUV theory with the domain and the package's planner, in the order of
// one decision cycle (doc/design.md, "One decision cycle"): the extension's
// do_safe, or its state and goals written as a PDDL problem by the cycle's
// ProblemWriter, solved by ffplan, and the plan's first step verified with
// next_action. Stages of the paper's simulated run (Fig. 2) and faults end
// to end, the domain's actions against the skills, and the sample problems
// of test/data/auv/ (each exactly what the cycle writes for its case). Then
// the same with decision::Deliberator itself running the cycle.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "auv_fixture.h"
#include "nmr_deliberation/decision/deliberator.h"
#include "nmr_deliberation/decision/problem_writer.h"
#include "nmr_deliberation/planning/pddl.h"
#include "nmr_deliberation/planning/planner_client.h"

namespace nmr_deliberation::theory_testing {
namespace {

using ::testing::ElementsAre;
using ::testing::UnorderedElementsAre;

const char* const kDataDir = NMR_SOURCE_DIR "/test/data/auv";

const std::vector<std::string>& FfplanCommand() {
  static const std::vector<std::string> command = {NMR_FFPLAN, "-o", "{domain}",
                                                   "-f", "{problem}"};
  return command;
}

std::string StepTerm(const planning::PlanStep& step) {
  std::string term = step.action;
  if (!step.args.empty()) {
    term += "(";
    for (std::size_t i = 0; i < step.args.size(); ++i) {
      term += (i ? "," : "") + step.args[i];
    }
    term += ")";
  }
  return term;
}

const decision::ProblemWriter& Writer() {
  static const decision::ProblemWriter writer = [] {
    auto made = decision::ProblemWriter::FromDomainFile(
        kDomainFile, TwoTransects().Objects());
    if (!made) Die("cannot read the domain: " + ToString(made.error()));
    return *made;
  }();
  return writer;
}

// The problem the cycle writes for `e`.
std::string ProblemOf(const reasoning::Extension& e) {
  auto problem = Writer().Write(e.State(), e.Goals());
  EXPECT_TRUE(problem.ok()) << (problem.ok() ? "" : ToString(problem.error()));
  return problem.ok() ? *problem : "";
}

struct Outcome {
  std::string action;  // "" when the mission is complete
  std::vector<std::string> plan;
};

// One decision cycle on `obs`, as the Deliberator runs it.
Outcome Cycle(const Obs& obs) {
  const auto e = ExtensionOf(obs);
  if (!e.SafeActions().empty()) return {e.SafeActions().front(), {}};
  const auto state = e.State();
  const std::set<std::string> state_set(state.begin(), state.end());
  bool all_hold = true;
  for (const auto& goal : e.Goals()) all_hold &= state_set.count(goal) > 0;
  if (all_hold) return {};
  auto plan = planning::RunPlanner(FfplanCommand(), kDomainFile, ProblemOf(e),
                                   std::chrono::seconds(10));
  EXPECT_TRUE(plan.ok()) << (plan.ok() ? "" : ToString(plan.error()));
  if (!plan.ok() || plan->steps.empty()) return {"(no plan)", {}};
  Outcome outcome;
  for (const auto& step : plan->steps) outcome.plan.push_back(StepTerm(step));
  auto literals = obs.Literals();
  literals.push_back("next_action(" + outcome.plan.front() + ")");
  const auto verified = ExtensionOf(literals);
  EXPECT_EQ(verified.SafeActions().size(), 1u)
      << Joined(verified.SafeActions());
  outcome.action = verified.SafeActions().empty()
                       ? "(none)"
                       : verified.SafeActions().front();
  return outcome;
}

// --- the paper's run (Fig. 2) ----------------------------------------------

Obs Survey() { return Obs().Underwater().Set("camera", "on"); }

TEST(AuvCycle, PaperRunStageByStage) {
  const std::string t1_done = "succeeded(do_transect(t1_start,t1_end))";
  struct Stage {
    const char* what;
    Obs obs;
    const char* action;
  };
  const std::vector<Stage> stages = {
      {"at home, surface", Obs(), "move_to(home,t1_start)"},
      {"moving to the first transect",
       Obs().At("in_transit").Add("skill(move_to(home,t1_start),running)"),
       "move_to(home,t1_start)"},
      {"at the first transect",
       Obs().At("t1_start").Add("skill(move_to(home,t1_start),success)"),
       "dive"},
      {"diving",
       Obs()
           .At("t1_start")
           .Set("vertical_mode", "diving")
           .Set("gps", "not_captured")
           .Add("skill(dive,running)"),
       "dive"},
      {"at depth", Obs().Underwater().At("t1_start").Add("skill(dive,success)"),
       "camera_on"},
      {"camera on", Survey().At("t1_start").Add("skill(camera_on,success)"),
       "do_transect(t1_start,t1_end)"},
      {"filming the first transect",
       Survey()
           .At("in_transit")
           .Add("skill(do_transect(t1_start,t1_end),running)"),
       "do_transect(t1_start,t1_end)"},
      {"first transect done",
       Survey().At("t1_end").Add(t1_done).Add(
           "skill(do_transect(t1_start,t1_end),success)"),
       "move_to(t1_end,t2_start)"},
      {"moving to the second transect",
       Survey()
           .At("in_transit")
           .Add(t1_done)
           .Add("skill(move_to(t1_end,t2_start),running)"),
       "move_to(t1_end,t2_start)"},
      {"at the second transect",
       Survey()
           .At("t2_start")
           .Add(t1_done)
           .Add("skill(move_to(t1_end,t2_start),success)"),
       "do_transect(t2_start,t2_end)"},
      {"filming the second transect",
       Survey()
           .At("in_transit")
           .Add(t1_done)
           .Add("skill(do_transect(t2_start,t2_end),running)"),
       "do_transect(t2_start,t2_end)"},
      {"localisation lost: the transect is cancelled",
       Survey()
           .At("in_transit")
           .Set("usbl", "not_captured")
           .Set("localization", "imprecise")
           .Add("was(localization,imprecise)")
           .Add(t1_done)
           .Add("skill(do_transect(t2_start,t2_end),running)"),
       "go_home"},
      {"going home, localisation precise again at the surface",
       Obs()
           .At("in_transit")
           .Set("camera", "on")
           .Add("was(usbl,captured)")
           .Add("was(localization,imprecise)")
           .Add(t1_done)
           .Add("skill(go_home,running)"),
       "go_home"},
      {"home: mission complete",
       Obs()
           .Set("camera", "on")
           .Add("was(usbl,captured)")
           .Add("was(localization,imprecise)")
           .Add(t1_done)
           .Add("skill(go_home,success)")
           .Add("succeeded(go_home)"),
       ""},
  };
  for (const Stage& stage : stages) {
    const Outcome outcome = Cycle(stage.obs);
    EXPECT_EQ(outcome.action, stage.action)
        << stage.what << "; plan: " << Joined(outcome.plan);
  }
}

TEST(AuvCycle, OneTransectAtATimeInMissionOrder) {
  const Outcome outcome = Cycle(Obs());
  EXPECT_THAT(outcome.plan,
              ::testing::Contains("do_transect(t1_start,t1_end)"));
  EXPECT_THAT(
      outcome.plan,
      ::testing::Not(::testing::Contains("do_transect(t2_start,t2_end)")));
  EXPECT_EQ(outcome.action, "move_to(home,t1_start)");
}

TEST(AuvCycle, DiveAwayFromTheTransectBecomesTheMoveThere) {
  // Whichever order the planner puts them in, the vehicle travels at the
  // surface and dives at the transect's start.
  auto literals = Obs().Literals();
  literals.push_back("next_action(dive)");
  const auto e = ExtensionOf(literals);
  EXPECT_THAT(e.SafeActions(), ElementsAre("move_to(home,t1_start)"));
  EXPECT_TRUE(e.Contains("~do_safe(dive)"));
  EXPECT_TRUE(e.Contains("enough_energy(dive)"));
}

TEST(AuvCycle, EndsHomeAtTheSurfaceAfterTheLastTransect) {
  const Outcome outcome =
      Cycle(Survey()
                .At("t2_end")
                .Add("succeeded(do_transect(t1_start,t1_end))")
                .Add("succeeded(do_transect(t2_start,t2_end))"));
  EXPECT_THAT(outcome.plan, ElementsAre("go_home"));
}

// --- faults end to end
// --------------------------------------------------------

TEST(AuvCycle, CameraFailureGoesHome) {
  EXPECT_EQ(
      Cycle(Obs().Underwater().At("t1_start").Set("camera", "failure")).action,
      "go_home");
}

TEST(AuvCycle, LowBatteryGoesToTheBoatInsteadOfTheTransect) {
  const Outcome outcome = Cycle(Survey().At("t1_start").Battery(15));
  EXPECT_EQ(outcome.plan.front(), "do_transect(t1_start,t1_end)");
  EXPECT_EQ(outcome.action, "go_boat");
}

TEST(AuvCycle, NoGpsFixHoldsAtTheSurface) {
  const Outcome outcome =
      Cycle(Obs().At("t1_start").Set("gps", "not_captured"));
  EXPECT_EQ(outcome.plan.front(), "dive");
  EXPECT_EQ(outcome.action, "hold");
}

TEST(AuvCycle, BetweenWaypointsWithoutASkillGoesHomeFirst) {
  // E.g. after a fallback interrupted a move: only go_home can anchor the
  // vehicle again; the mission then resumes from home.
  const Outcome outcome =
      Cycle(Obs().At("in_transit").Add("skill(hold,interrupted)"));
  EXPECT_EQ(outcome.action, "go_home");
  EXPECT_THAT(outcome.plan, ::testing::Contains("move_to(home,t1_start)"));
}

TEST(AuvCycle, ASuccessAheadOfTheResourcesPlansFromTheDestination) {
  // The SUCCESS of a move came before the resources that show the
  // arrival: `place` still says in_transit for that moment. The next step
  // is planned from the destination, not from go_home.
  const Outcome moved = Cycle(Obs()
                                  .At("in_transit")
                                  .Add("skill(move_to(home,t1_start),success)")
                                  .Add("succeeded(move_to(home,t1_start))"));
  EXPECT_EQ(moved.action, "dive");
  const Outcome filmed =
      Cycle(Survey()
                .At("in_transit")
                .Add("skill(do_transect(t1_start,t1_end),success)")
                .Add("succeeded(do_transect(t1_start,t1_end))"));
  EXPECT_EQ(filmed.action, "move_to(t1_end,t2_start)");
}

// --- the domain
// ----------------------------------------------------------------

TEST(AuvDomain, OneActionPerSkillWithItsArity) {
  auto domain = planning::ParseDomainFile(kDomainFile);
  ASSERT_TRUE(domain.ok()) << ToString(domain.error());
  std::vector<std::string> actions;
  for (const auto& action : domain->actions) {
    actions.push_back(action.name + "/" +
                      std::to_string(action.parameters.size()));
  }
  EXPECT_THAT(actions, UnorderedElementsAre(
                           "move_to/2", "dive/0", "surface/0", "camera_on/0",
                           "camera_off/0", "do_transect/2", "go_home/0",
                           "go_boat/0", "shut_down/0", "hold/0"));
  for (const char* requirement :
       {":strips", ":typing", ":negative-preconditions"}) {
    EXPECT_THAT(domain->requirements, ::testing::Contains(requirement));
  }
  EXPECT_EQ(domain->requirements.size(), 3u);
}

TEST(AuvDomain, EveryPredicateIsALiteralOfTheTheory) {
  // Each predicate is derived in some case, so the cycle can put it in :init.
  auto domain = planning::ParseDomainFile(kDomainFile);
  ASSERT_TRUE(domain.ok()) << ToString(domain.error());
  std::set<std::string> derived;
  for (const Obs& obs :
       {Obs(),
        Survey().At("t1_end").Add("succeeded(do_transect(t1_start,t1_end))"),
        Obs().Set("camera", "failure").Set("motors", "failure"),
        Obs().Add("succeeded(shut_down)")}) {
    for (const auto& literal : ExtensionOf(obs).literals) {
      derived.insert(literal.substr(0, literal.find('(')));
    }
  }
  for (const auto& predicate : domain->predicates) {
    EXPECT_EQ(derived.count(predicate.name), 1u) << predicate.name;
  }
}

// --- the sample problems
// ----------------------------------------------------------

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The file without its leading comment lines.
std::string ProblemText(const std::string& path) {
  std::istringstream in(ReadFile(path));
  std::string line, text;
  bool header = true;
  while (std::getline(in, line)) {
    if (header && (line.empty() || line[0] == ';')) continue;
    header = false;
    text += line + "\n";
  }
  return text;
}

struct Sample {
  const char* file;
  Obs obs;
  const char* first_step;
};

std::vector<Sample> Samples() {
  return {
      {"start.pddl", Obs(), "move_to(home,t1_start)"},
      {"diving.pddl",
       Obs()
           .At("t1_start")
           .Set("vertical_mode", "diving")
           .Set("gps", "not_captured")
           .Add("skill(dive,running)"),
       "dive"},
      {"after_first_transect.pddl",
       Survey().At("t1_end").Add("succeeded(do_transect(t1_start,t1_end))"),
       "move_to(t1_end,t2_start)"},
      {"lost_localization.pddl",
       Survey()
           .At("in_transit")
           .Set("usbl", "not_captured")
           .Set("localization", "imprecise")
           .Add("succeeded(do_transect(t1_start,t1_end))")
           .Add("skill(do_transect(t2_start,t2_end),running)"),
       "go_home"},
      {"camera_failed.pddl",
       Obs().Underwater().At("t1_start").Set("camera", "failure"), "go_home"},
  };
}

TEST(AuvSamples, AreWhatTheCycleWritesAndFfplanSolvesThem) {
  for (const Sample& sample : Samples()) {
    const std::string path = std::string(kDataDir) + "/" + sample.file;
    const std::string written = ProblemOf(ExtensionOf(sample.obs));
    EXPECT_EQ(ProblemText(path), written) << sample.file;
    auto plan = planning::RunPlanner(FfplanCommand(), kDomainFile,
                                     ReadFile(path), std::chrono::seconds(10));
    ASSERT_TRUE(plan.ok()) << sample.file << ": " << ToString(plan.error());
    ASSERT_FALSE(plan->steps.empty()) << sample.file;
    EXPECT_EQ(StepTerm(plan->steps.front()), sample.first_step) << sample.file;
  }
}

TEST(AuvSamples, TransectWithAFailedCameraIsUnsolvable) {
  // Why g_camera drops the transects: the planner cannot switch on a failed
  // camera, so the cycle would otherwise fall back on `unsolvable`.
  auto plan = planning::RunPlanner(
      FfplanCommand(), kDomainFile,
      ReadFile(std::string(kDataDir) + "/unsolvable_camera_failed.pddl"),
      std::chrono::seconds(10));
  ASSERT_FALSE(plan.ok());
  EXPECT_EQ(plan.error().code, ErrorCode::kUnsolvable)
      << ToString(plan.error());
}

TEST(AuvSamples, UndeclaredPredicateIsRejected) {
  // `localized` is a literal of the theory, not a predicate of the domain.
  auto plan = planning::RunPlanner(
      FfplanCommand(), kDomainFile,
      ReadFile(std::string(kDataDir) + "/malformed_undeclared_predicate.pddl"),
      std::chrono::seconds(10));
  ASSERT_FALSE(plan.ok());
  EXPECT_EQ(plan.error().code, ErrorCode::kPlannerFailed)
      << ToString(plan.error());
}

// --- the Deliberator on the shipped theory, mission and domain ---------------

// The cycle itself (decision::Deliberator) with the real ffplan: the first
// cycles of the mission, a safety action, faults of the planner and of the
// skill layer.
class AuvDeliberatorTest : public ::testing::Test {
 protected:
  void SetUp() override { deliberator_ = MakeDeliberator(planner_); }
  // The next test starts from W_obs without the mission's facts, as the
  // other suites of this file expect.
  void TearDown() override {
    ASSERT_TRUE(Theory().engine->SetStaticFacts({}).ok());
  }

  // A Deliberator on the shipped theory, mission and domain with `planner`.
  std::unique_ptr<decision::Deliberator> MakeDeliberator(
      decision::Planner& planner) {
    auto writer = decision::ProblemWriter::FromDomainFile(
        kDomainFile, TwoTransects().Objects());
    EXPECT_TRUE(writer.ok()) << writer.error().message;
    decision::DeliberatorOptions options;
    options.rules_hash = Theory().info.hash;
    return std::make_unique<decision::Deliberator>(
        options, TwoTransects(), *writer, *Theory().engine, planner, clock_);
  }

  // The vehicle at home, at the surface, everything healthy.
  void ObserveStart(double t, double battery = 100.0) {
    ObserveStart(deliberator_->observations(), t, battery);
  }
  static void ObserveStart(decision::ObservationStore& store, double t,
                           double battery = 100.0) {
    for (const auto& [name, state] : NominalResources()) {
      store.UpdateResource(name, state, t);
    }
    store.UpdateDatum("position", {0.0, 0.0, 0.0}, t);
    store.UpdateDatum("battery", {battery}, t);
    store.UpdateDatum("localization_precision", {0.5}, t);
  }

  decision::SteadyClock clock_;
  decision::ProcessPlanner planner_{FfplanCommand(), kDomainFile,
                                    std::chrono::milliseconds(5000)};
  std::unique_ptr<decision::Deliberator> deliberator_;
};

TEST_F(AuvDeliberatorTest, TheMissionStartsWithAMoveToATransect) {
  ObserveStart(1.0);
  const decision::Decision d = deliberator_->Cycle(1.0);
  EXPECT_EQ(d.outcome, decision::Outcome::kPlan) << decision::Summary(d);
  // Both transects are goals; the order is the planner's (doc/decision_node.md:
  // the rule files, not the node, choose among goals).
  ASSERT_EQ(d.action, "move_to") << decision::Summary(d);
  ASSERT_EQ(d.action_args.size(), 2u);
  EXPECT_EQ(d.action_args[0], "home");
  EXPECT_TRUE(d.action_args[1] == "t1_start" || d.action_args[1] == "t2_start")
      << decision::Summary(d);
  EXPECT_EQ(d.trigger_id, 1u);
  ASSERT_FALSE(d.plan.empty());
  EXPECT_EQ(d.plan.front(), "(move_to home " + d.action_args[1] + ")");
  EXPECT_NE(std::find(d.goals.begin(), d.goals.end(),
                      "transect_done(t1_start,t1_end)"),
            d.goals.end())
      << decision::Summary(d);
  EXPECT_EQ(d.rules_hash, Theory().info.hash);
  // Next cycle, the move runs: nothing new is sent.
  deliberator_->observations().UpdateSkillStatus(
      1, decision::SkillCall{d.action, d.action_args},
      decision::SkillState::kRunning, "");
  ObserveStart(2.0);
  const decision::Decision next = deliberator_->Cycle(2.0);
  EXPECT_EQ(next.outcome, decision::Outcome::kContinue)
      << decision::Summary(next);
  EXPECT_EQ(next.trigger_id, 0u);
  EXPECT_EQ(decision::ActionTerm(next), decision::ActionTerm(d));
}

TEST_F(AuvDeliberatorTest, WaterIngressShutsDownAtOnce) {
  ObserveStart(1.0);
  deliberator_->observations().UpdateResource("water_ingress", "detected", 1.0);
  const decision::Decision d = deliberator_->Cycle(1.0);
  EXPECT_EQ(d.outcome, decision::Outcome::kSafety) << decision::Summary(d);
  EXPECT_EQ(decision::ActionTerm(d), "shut_down");
  EXPECT_TRUE(d.plan.empty());
}

// planner_command may name any planner: its answer is validated against
// the domain and the problem written before its first step is verified. An
// unknown action or object is the fallback planner_failed, never a trigger
// the skill layer would refuse.
TEST_F(AuvDeliberatorTest, AnotherPlannersInvalidPlanIsAPlannerFailure) {
  const std::vector<std::pair<std::string, std::string>> answers = {
      {"TELEPORT HOME T1_START", "no action 'teleport' in the domain"},
      {"MOVE_TO HOME ATLANTIS", "no object 'atlantis'"}};
  for (const auto& [step, why] : answers) {
    decision::ProcessPlanner fake(
        {std::string(NMR_SOURCE_DIR) +
             "/test/data/fake_planners/prints_given_plan.sh",
         step, "-o", "{domain}", "-f", "{problem}"},
        kDomainFile, std::chrono::milliseconds(5000));
    auto deliberator = MakeDeliberator(fake);
    for (double t = 1.0; t <= 3.0; t += 1.0) {
      ObserveStart(deliberator->observations(), t);
      const decision::Decision d = deliberator->Cycle(t);
      // The fallback, then the same fallback action running on.
      EXPECT_EQ(d.outcome, t == 1.0 ? decision::Outcome::kFallback
                                    : decision::Outcome::kContinue)
          << decision::Summary(d);
      EXPECT_EQ(d.fallback_cause, "planner_failed") << decision::Summary(d);
      EXPECT_NE(d.reason.find(why), std::string::npos) << d.reason;
      // At the surface the fallback holds; it is sent once, then runs.
      EXPECT_EQ(decision::ActionTerm(d), "hold") << decision::Summary(d);
      if (d.trigger_id != 0) {
        deliberator->observations().UpdateSkillStatus(
            d.trigger_id, decision::SkillCall{d.action, d.action_args},
            decision::SkillState::kRunning, "");
      }
      EXPECT_EQ(d.trigger_id != 0, t == 1.0) << decision::Summary(d);
    }
  }
}

// A planned step the skill layer refuses at once is not sent again: the
// theory does not verify a step that failed (v_failed), so the planner's
// answer, the same every cycle, becomes the fallback, sent once.
TEST_F(AuvDeliberatorTest, ARefusedStepIsNotSentEveryCycle) {
  int move_triggers = 0;
  int triggers = 0;
  for (double t = 1.0; t <= 6.0; t += 1.0) {
    ObserveStart(t);
    const decision::Decision d = deliberator_->Cycle(t);
    if (d.trigger_id == 0) continue;
    ++triggers;
    const decision::SkillCall call{d.action, d.action_args};
    if (d.action == "move_to") {
      ++move_triggers;
      deliberator_->observations().UpdateSkillStatus(
          d.trigger_id, call, decision::SkillState::kFailure,
          "refused: motors busy");
    } else {
      EXPECT_EQ(d.outcome, decision::Outcome::kFallback)
          << decision::Summary(d);
      EXPECT_EQ(d.fallback_cause, "no_verified_action") << decision::Summary(d);
      EXPECT_NE(d.reason.find("next_action(move_to(home,"), std::string::npos)
          << d.reason;
      deliberator_->observations().UpdateSkillStatus(
          d.trigger_id, call, decision::SkillState::kRunning, "");
    }
  }
  EXPECT_EQ(move_triggers, 1);
  EXPECT_EQ(triggers, 2);
}

TEST_F(AuvDeliberatorTest, EveryFallbackCauseHasAnAction) {
  for (const char* cause :
       {"planner_failed", "planner_timeout", "unsolvable", "no_verified_action",
        "skill_layer_silent", "no_skill_status"}) {
    ObserveStart(1.0);
    auto set = Theory().engine->SetObservations(
        {"resource(vertical_mode,surface)", "resource(place,home)",
         "waypoint(home)", std::string("decision_failure(") + cause + ")"});
    ASSERT_TRUE(set.ok());
    auto result = Theory().engine->ComputeExtension();
    ASSERT_TRUE(result.ok()) << result.error().message;
    EXPECT_FALSE(result->extension.SafeActions().empty()) << cause;
  }
}

}  // namespace
}  // namespace nmr_deliberation::theory_testing
