// The decision cycle against the real engine, with small inline theories,
// a fake planner and a fake clock.
#include "nmr_deliberation/decision/deliberator.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <memory>
#include <mutex>

#include "nmr_deliberation/decision/live_theory.h"
#include "nmr_deliberation/decision/options.h"

namespace nmr_deliberation::decision {
namespace {

namespace fs = std::filesystem;

// One engine per process (SWI-Prolog is embedded once).
reasoning::Engine& SharedEngine() {
  static std::unique_ptr<reasoning::Engine> engine = [] {
    reasoning::EngineOptions options;
    options.nmr_dir = NMR_SOURCE_DIR "/rules/nmr";
    auto created = reasoning::Engine::Create(options);
    if (!created.ok()) {
      ADD_FAILURE() << created.error().message;
      std::abort();
    }
    return std::move(created).value();
  }();
  return *engine;
}

// Advances by 1 ms at every reading; Advance() adds time spent "inside" a
// stage.
class FakeClock : public Clock {
 public:
  double NowMs() override { return now_ += 1.0; }
  void Advance(double ms) { now_ += ms; }

 private:
  double now_ = 0.0;
};

// Answers with a queued plan or error; records the problems it was given.
class FakePlanner : public Planner {
 public:
  explicit FakePlanner(FakeClock& clock) : clock_(clock) {}
  Expected<planning::Plan> Solve(const std::string& problem) override {
    problems.push_back(problem);
    if (hang) return hang();
    clock_.Advance(250.0);
    if (!errors.empty()) {
      Error error = errors.front();
      errors.erase(errors.begin());
      return Unexpected(error);
    }
    return plan;
  }
  planning::Plan plan;
  std::vector<Error> errors;
  std::vector<std::string> problems;
  // When set, Solve() answers what it returns (and touches nothing else).
  std::function<Expected<planning::Plan>()> hang;

 private:
  FakeClock& clock_;
};

planning::Plan PlanOf(std::vector<planning::PlanStep> steps) {
  return planning::Plan{std::move(steps)};
}

// The observation mapping, a safety default, goals, verification with an
// energy exception, and a fallback; every test starts from it.
const char* kTheory = R"(
o_at      :: resource(place, W), waypoint(W) -> at(W).
o_fail    :: resource(S, failure), sensor(S) -> sensor_failure(S).
f_sensor  :: true -> sensor(temperature_sensor).
o_low     :: data(battery, B), B < 20 -> low_battery.
o_x       :: resource(x, on) -> p.
o_y       :: resource(y, on) -> ~p.
o_done    :: succeeded(go(boat, home)) -> came_back.
d_shut    :: sensor_failure(S) :> do_safe(shut_down).
g_home    :: true :> goal(at(home)).
g_back    :: came_back -> ~goal(at(home)).
v_next    :: next_action(A) :> do_safe(A).
v_energy  :: next_action(A), low_battery -> do_safe(go_boat).
v_not_a   :: next_action(A), low_battery -> ~do_safe(A).
v_motors  :: next_action(A), resource(motors, failure) -> ~do_safe(A).
)";
const char* kFallback = R"(
f_hold    :: decision_failure(C) :> do_safe(hold).
f_surface :: decision_failure(inconsistent_observations) :> do_safe(surface).
)";

// The planning model of the plans the fake planner answers.
const char* kDomain = R"((define (domain test)
  (:requirements :strips :typing)
  (:types waypoint)
  (:predicates (at ?w - waypoint))
  (:action go
    :parameters (?from ?to - waypoint)
    :precondition (at ?from)
    :effect (and (not (at ?from)) (at ?to)))
  (:action rest :parameters () :precondition (and) :effect (and)))
)";

class DeliberatorTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("nmr_deliberator_test_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    LoadTheory(std::string(kTheory) + kFallback);
    deliberator_ = MakeDeliberator();
    planner_.plan = PlanOf({{"go", {"boat", "home"}}, {"rest", {}}});
  }
  // A cycle over the mission home-boat, with this fixture's planner and
  // clock. The fake clock's wall time advances by milliseconds while the
  // tests' ROS time advances by seconds: the wall bound of the status
  // timeout is 0 but where a test tries it.
  std::unique_ptr<Deliberator> MakeDeliberator(
      Seconds status_timeout_wall = 0.0) {
    auto mission = ParseMission(
        "name: t\nwaypoints:\n  home: [0, 0, 0]\n  boat: [30, 40, 0]\n",
        "t.yaml");
    EXPECT_TRUE(mission.ok()) << mission.error().message;
    auto domain = planning::ParseDomain(kDomain, "test.pddl");
    EXPECT_TRUE(domain.ok()) << domain.error().message;
    DeliberatorOptions options;
    options.max_observation_age = 3.0;
    options.status_timeout_wall = status_timeout_wall;
    options.rules_hash = "h";
    return std::make_unique<Deliberator>(
        options, *mission, ProblemWriter(*domain, mission->Objects()),
        SharedEngine(), planner_, clock_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  void LoadTheory(const std::string& text) {
    const fs::path file = dir_ / "theory.pl";
    std::ofstream(file) << text;
    auto info = SharedEngine().LoadTheory({file.string()});
    ASSERT_TRUE(info.ok()) << info.error().message;
  }

  // The vehicle at `place`, battery at `battery` percent, read at `t`.
  void Observe(double t, const std::string& place, double battery = 90.0) {
    store().UpdateResource("place", place, t);
    store().UpdateDatum("battery", {battery}, t);
  }
  ObservationStore& store() { return deliberator_->observations(); }

  fs::path dir_;
  FakeClock clock_;
  FakePlanner planner_{clock_};
  std::unique_ptr<Deliberator> deliberator_;
};

bool Has(const std::vector<std::string>& items, const std::string& item) {
  return std::find(items.begin(), items.end(), item) != items.end();
}

// Writes down what the Deliberator tells about its stages.
class StageRecorder : public StageObserver {
 public:
  void StageBegan(Stage stage) override {
    events.push_back("began " + std::string(StageName(stage)));
  }
  void StageEnded(Stage stage, double wall_ms) override {
    events.push_back("ended " + std::string(StageName(stage)));
    ended_ms[static_cast<std::size_t>(stage)] = wall_ms;
  }
  std::vector<std::string> events;
  double ended_ms[std::size(kStages)] = {};
};

// Each stage is told where it begins and ends, nested in the cycle, with
// the span the Decision records; none for a stage that did not run.
TEST_F(DeliberatorTest, StagesAreReportedAsTheyRun) {
  StageRecorder recorder;
  deliberator_->SetStageObserver(&recorder);
  Observe(10.0, "boat");
  const Decision planned = deliberator_->Cycle(10.5);
  ASSERT_EQ(planned.outcome, Outcome::kPlan);
  EXPECT_EQ(recorder.events,
            (std::vector<std::string>{"began total", "began extension",
                                      "ended extension", "began planning",
                                      "ended planning", "began verification",
                                      "ended verification", "ended total"}));
  for (const Stage stage : kStages) {
    EXPECT_EQ(recorder.ended_ms[static_cast<std::size_t>(stage)],
              StageMs(planned, stage))
        << StageName(stage);
  }

  recorder = StageRecorder();
  planner_.errors.push_back(Error{ErrorCode::kTimeout, "killed"});
  Observe(11.0, "boat");
  const Decision fallback = deliberator_->Cycle(11.5);
  ASSERT_EQ(fallback.outcome, Outcome::kFallback);
  EXPECT_EQ(recorder.events,
            (std::vector<std::string>{"began total", "began extension",
                                      "ended extension", "began planning",
                                      "ended planning", "began fallback",
                                      "ended fallback", "ended total"}));
  EXPECT_EQ(recorder.ended_ms[static_cast<std::size_t>(Stage::kFallback)],
            fallback.fallback_ms);

  deliberator_->SetStageObserver(nullptr);
  recorder = StageRecorder();
  deliberator_->Cycle(12.0);
  EXPECT_TRUE(recorder.events.empty());
}

TEST_F(DeliberatorTest, PlanStepVerifiedAndTriggered) {
  Observe(10.0, "boat");
  const Decision d = deliberator_->Cycle(10.5);
  EXPECT_EQ(d.cycle, 1u);
  EXPECT_EQ(d.stamp, 10.5);
  EXPECT_EQ(d.outcome, Outcome::kPlan);
  EXPECT_EQ(d.action, "go");
  EXPECT_EQ(d.action_args, (std::vector<std::string>{"boat", "home"}));
  EXPECT_EQ(d.reason, "verified step 0 of 2");
  EXPECT_EQ(d.trigger_id, 1u);
  EXPECT_EQ(d.goals, std::vector<std::string>{"at(home)"});
  EXPECT_EQ(d.plan, (std::vector<std::string>{"(go boat home)", "(rest)"}));
  EXPECT_TRUE(Has(d.observations, "resource(place,boat)"));
  EXPECT_TRUE(Has(d.observations, "waypoint_at(boat,30.0,40.0,0.0)"));
  EXPECT_TRUE(Has(d.extension, "at(boat)"));
  EXPECT_TRUE(Has(d.applied_defaults, "g_home: goal(at(home))"));
  EXPECT_TRUE(Has(d.action_extension, "do_safe(go(boat,home))"));
  EXPECT_TRUE(d.fallback_cause.empty());
  EXPECT_EQ(d.rules_hash, "h");
  EXPECT_GT(d.inferences, 0);
  // Fake clock: 1 ms per reading, 250 ms inside the planner.
  EXPECT_EQ(d.extension_ms, 1.0);
  EXPECT_EQ(d.planning_ms, 251.0);
  EXPECT_EQ(d.verification_ms, 1.0);
  EXPECT_EQ(d.fallback_ms, 0.0);
  // The cycle's span holds every stage's span, however often the cycle
  // reads the clock between them.
  EXPECT_GE(d.total_ms,
            d.extension_ms + d.planning_ms + d.verification_ms + d.fallback_ms);
  ASSERT_EQ(planner_.problems.size(), 1u);
  EXPECT_EQ(planner_.problems[0],
            "(define (problem nmr_cycle)\n  (:domain test)\n"
            "  (:objects home boat - waypoint)\n  (:init\n    (at boat))\n"
            "  (:goal (and\n    (at home))))\n");
  EXPECT_EQ(Summary(d),
            "[cycle 1] plan: go(boat,home) (verified step 0 of 2) | goals: "
            "at(home) | ext 1 ms, plan 251 ms, verify 1 ms");
  // The store counts the trigger as the latest skill.
  ASSERT_TRUE(store().LatestSkill().has_value());
  EXPECT_EQ(store().LatestSkill()->id, 1u);
}

TEST_F(DeliberatorTest, SafetyActionSkipsThePlanner) {
  Observe(10.0, "boat");
  store().UpdateResource("temperature_sensor", "failure", 10.0);
  const Decision d = deliberator_->Cycle(10.0);
  EXPECT_EQ(d.outcome, Outcome::kSafety);
  EXPECT_EQ(d.action, "shut_down");
  EXPECT_TRUE(d.action_args.empty());
  EXPECT_EQ(d.reason, "do_safe(shut_down) by default d_shut");
  EXPECT_EQ(d.trigger_id, 1u);
  EXPECT_TRUE(planner_.problems.empty());
  EXPECT_EQ(d.planning_ms, 0.0);
  EXPECT_EQ(d.action_extension, d.extension);
}

// The planner hangs (until its timeout) while a sensor failure arrives:
// the safety action is sent at once, not after the planner gives up.
TEST_F(DeliberatorTest, ASafetyActionArrivingWhileThePlannerHangsIsNotDelayed) {
  std::mutex mutex;
  std::condition_variable changed;
  bool planning = false;
  bool released = false;
  planner_.hang = [&] {
    std::unique_lock<std::mutex> lock(mutex);
    planning = true;
    changed.notify_all();
    // Its "timeout": long enough that nothing else ends the wait first.
    changed.wait_for(lock, std::chrono::seconds(60), [&] { return released; });
    return Expected<planning::Plan>(
        Unexpected(ErrorCode::kTimeout, "killed at its timeout"));
  };
  int polls = 0;
  deliberator_->SetObservationPoll([&] {
    ++polls;
    {
      std::unique_lock<std::mutex> lock(mutex);
      changed.wait(lock, [&] { return planning; });
    }
    // The message the node received while the planner ran.
    store().UpdateResource("temperature_sensor", "failure", 10.5);
    return true;
  });
  Observe(10.0, "boat");
  const Decision d = deliberator_->Cycle(10.0);
  {
    std::unique_lock<std::mutex> lock(mutex);
    EXPECT_FALSE(released);
    released = true;
    changed.notify_all();
  }
  EXPECT_EQ(d.outcome, Outcome::kSafety) << Summary(d);
  EXPECT_EQ(d.action, "shut_down");
  EXPECT_NE(d.trigger_id, 0u);
  EXPECT_NE(d.reason.find("observed while the planner ran"), std::string::npos)
      << d.reason;
  EXPECT_TRUE(Has(d.observations, "resource(temperature_sensor,failure)"));
  EXPECT_EQ(polls, 1);
  // The next cycle, still in danger, does not plan; once safe again it
  // waits for the dropped answer, then plans afresh.
  const Decision next = deliberator_->Cycle(11.0);
  EXPECT_EQ(next.outcome, Outcome::kContinue) << Summary(next);
  EXPECT_EQ(planner_.problems.size(), 1u);
  planner_.hang = nullptr;
  deliberator_->SetObservationPoll([] { return false; });
  store().UpdateResource("temperature_sensor", "ok", 12.0);
  Observe(12.0, "boat");
  const Decision safe = deliberator_->Cycle(12.0);
  EXPECT_EQ(safe.outcome, Outcome::kPlan) << Summary(safe);
  EXPECT_EQ(planner_.problems.size(), 2u);
}

TEST_F(DeliberatorTest, VerificationCanOverrideThePlannedStep) {
  Observe(10.0, "boat", 12.0);
  const Decision d = deliberator_->Cycle(10.0);
  EXPECT_EQ(d.outcome, Outcome::kOverride);
  EXPECT_EQ(d.action, "go_boat");
  EXPECT_EQ(d.reason,
            "plan step 0 of 2 go(boat,home) replaced by do_safe(go_boat) by a "
            "W rule");
  EXPECT_EQ(d.trigger_id, 1u);
  EXPECT_FALSE(Has(d.action_extension, "do_safe(go(boat,home))"));
}

TEST_F(DeliberatorTest, MissionCompleteIsNewsOnceAndResumes) {
  Observe(10.0, "home");
  Decision d = deliberator_->Cycle(10.0);
  EXPECT_EQ(d.outcome, Outcome::kMissionComplete);
  EXPECT_EQ(d.reason, "every goal holds in the state");
  EXPECT_TRUE(d.mission_complete_news);
  EXPECT_EQ(d.trigger_id, 0u);
  EXPECT_TRUE(d.action.empty());
  EXPECT_TRUE(planner_.problems.empty());
  d = deliberator_->Cycle(11.0);
  EXPECT_EQ(d.outcome, Outcome::kMissionComplete);
  EXPECT_FALSE(d.mission_complete_news);
  // Away from home again: planning resumes, and a later completion is news.
  Observe(12.0, "boat");
  d = deliberator_->Cycle(12.0);
  EXPECT_EQ(d.outcome, Outcome::kPlan);
  Observe(13.0, "home");
  d = deliberator_->Cycle(13.0);
  EXPECT_TRUE(d.mission_complete_news);
}

TEST_F(DeliberatorTest, NoGoalIsMissionComplete) {
  Observe(10.0, "boat");
  store().RecordTrigger(4, SkillCall{"go", {"boat", "home"}}, 9.0);
  store().UpdateSkillStatus(4, SkillCall{"go", {"boat", "home"}},
                            SkillState::kSuccess, "");
  const Decision d = deliberator_->Cycle(10.0);
  EXPECT_EQ(d.outcome, Outcome::kMissionComplete);
  EXPECT_EQ(d.reason, "no goal in the extension");
  EXPECT_TRUE(d.goals.empty());
}

TEST_F(DeliberatorTest, RunningSkillContinuesAndAnotherDecisionInterrupts) {
  Observe(10.0, "boat");
  Decision d = deliberator_->Cycle(10.0);
  ASSERT_EQ(d.trigger_id, 1u);
  // No status yet, within max_observation_age: not sent again.
  Observe(11.0, "boat");
  d = deliberator_->Cycle(11.0);
  EXPECT_EQ(d.outcome, Outcome::kContinue);
  EXPECT_EQ(d.trigger_id, 0u);
  EXPECT_EQ(d.reason, "plan (verified step 0 of 2), sent as trigger 1");
  store().UpdateSkillStatus(1, SkillCall{"go", {"boat", "home"}},
                            SkillState::kRunning, "");
  Observe(20.0, "boat");
  d = deliberator_->Cycle(20.0);
  EXPECT_EQ(d.outcome, Outcome::kContinue);
  EXPECT_EQ(d.action, "go");
  EXPECT_EQ(d.trigger_id, 0u);
  EXPECT_EQ(d.reason, "plan (verified step 0 of 2), running as trigger 1");
  EXPECT_TRUE(Has(d.observations, "skill(go(boat,home),running)"));
  // A safety action differs from the running skill: a new trigger.
  store().UpdateResource("temperature_sensor", "failure", 21.0);
  Observe(21.0, "boat");
  d = deliberator_->Cycle(21.0);
  EXPECT_EQ(d.outcome, Outcome::kSafety);
  EXPECT_EQ(d.trigger_id, 2u);
  EXPECT_EQ(d.action, "shut_down");
}

TEST_F(DeliberatorTest, FinishedSkillsAreSentAgain) {
  Observe(10.0, "boat");
  ASSERT_EQ(deliberator_->Cycle(10.0).trigger_id, 1u);
  store().UpdateSkillStatus(1, SkillCall{"go", {"boat", "home"}},
                            SkillState::kInterrupted, "");
  Observe(14.0, "boat");
  Decision d = deliberator_->Cycle(14.0);
  EXPECT_EQ(d.outcome, Outcome::kPlan);
  EXPECT_EQ(d.trigger_id, 2u);
  store().UpdateSkillStatus(2, SkillCall{"go", {"boat", "home"}},
                            SkillState::kFailure, "motors");
  Observe(15.0, "boat");
  d = deliberator_->Cycle(15.0);
  EXPECT_EQ(d.trigger_id, 3u);
  EXPECT_TRUE(Has(d.observations, "failed(go(boat,home))"));
  store().UpdateSkillStatus(3, SkillCall{"go", {"boat", "home"}},
                            SkillState::kInterrupted, "");
  Observe(16.0, "boat");
  EXPECT_EQ(deliberator_->Cycle(16.0).trigger_id, 4u);
}

TEST_F(DeliberatorTest, ATriggerWithoutStatusIsSentOnceMoreThenGivenUp) {
  Observe(10.0, "boat");
  ASSERT_EQ(deliberator_->Cycle(10.0).trigger_id, 1u);
  // No status for 3 s (status_timeout): still taken as running.
  Observe(13.0, "boat");
  Decision d = deliberator_->Cycle(13.0);
  EXPECT_EQ(d.outcome, Outcome::kContinue);
  EXPECT_EQ(d.trigger_id, 0u);
  EXPECT_TRUE(Has(d.observations, "skill(go(boat,home),running)"));
  // Past it: the same trigger, same id, once more.
  Observe(14.0, "boat");
  d = deliberator_->Cycle(14.0);
  EXPECT_EQ(d.outcome, Outcome::kContinue);
  EXPECT_EQ(d.trigger_id, 1u);
  EXPECT_EQ(d.unacknowledged, "resent");
  EXPECT_EQ(d.reason,
            "plan (verified step 0 of 2), sent as trigger 1, sent again: no "
            "status within 3.0 s");
  EXPECT_TRUE(Has(d.observations, "skill(go(boat,home),running)"));
  Observe(17.0, "boat");
  d = deliberator_->Cycle(17.0);
  EXPECT_EQ(d.outcome, Outcome::kContinue);
  EXPECT_EQ(d.trigger_id, 0u);
  EXPECT_EQ(d.unacknowledged, "");
  // No status 3 s after that either: given up, the fallback of its own
  // cause, and W_obs no longer says it runs.
  Observe(17.5, "boat");
  d = deliberator_->Cycle(17.5);
  EXPECT_EQ(d.outcome, Outcome::kFallback);
  EXPECT_EQ(d.fallback_cause, "no_skill_status");
  EXPECT_EQ(d.unacknowledged, "given_up");
  EXPECT_EQ(d.action, "hold");
  EXPECT_EQ(d.trigger_id, 2u);
  EXPECT_FALSE(Has(d.observations, "skill(go(boat,home),running)"));
  EXPECT_NE(d.reason.find("no_skill_status: trigger 1 (go(boat,home)) got no "
                          "status within 3.0 s of being sent, nor of being "
                          "sent again"),
            std::string::npos)
      << d.reason;
  // The fallback's trigger is a trigger like any other.
  store().UpdateSkillStatus(2, SkillCall{"hold", {}}, SkillState::kRunning, "");
  Observe(18.5, "boat");
  d = deliberator_->Cycle(18.5);
  EXPECT_EQ(d.outcome, Outcome::kPlan);
  EXPECT_EQ(d.trigger_id, 3u);
  EXPECT_EQ(d.unacknowledged, "");
}

TEST_F(DeliberatorTest, TheStatusTimeoutLastsItsWallTimeToo) {
  // At time scale 20, the 3 s of status_timeout pass in 0.15 s of wall
  // time: a status merely late on a loaded machine is waited for until
  // status_timeout_wall (1 s) of wall time passed as well.
  deliberator_ = MakeDeliberator(1.0);
  Observe(10.0, "boat");
  ASSERT_EQ(deliberator_->Cycle(10.0).trigger_id, 1u);
  clock_.Advance(50.0);
  Observe(14.0, "boat");
  Decision d = deliberator_->Cycle(14.0);
  EXPECT_EQ(d.outcome, Outcome::kContinue);
  EXPECT_EQ(d.trigger_id, 0u);
  EXPECT_EQ(d.unacknowledged, "");
  EXPECT_TRUE(Has(d.observations, "skill(go(boat,home),running)"));
  clock_.Advance(1000.0);
  Observe(14.2, "boat");
  d = deliberator_->Cycle(14.2);
  EXPECT_EQ(d.trigger_id, 1u);
  EXPECT_EQ(d.unacknowledged, "resent");
  // Given up the same way: 3 s of ROS time and 1 s of wall time after the
  // resend.
  clock_.Advance(100.0);
  Observe(18.0, "boat");
  d = deliberator_->Cycle(18.0);
  EXPECT_EQ(d.outcome, Outcome::kContinue);
  EXPECT_EQ(d.unacknowledged, "");
  clock_.Advance(1000.0);
  Observe(18.2, "boat");
  d = deliberator_->Cycle(18.2);
  EXPECT_EQ(d.unacknowledged, "given_up");
  EXPECT_EQ(d.fallback_cause, "no_skill_status");
}

TEST_F(DeliberatorTest, AStatusAfterTheResendEndsTheWait) {
  Observe(10.0, "boat");
  ASSERT_EQ(deliberator_->Cycle(10.0).trigger_id, 1u);
  Observe(14.0, "boat");
  ASSERT_EQ(deliberator_->Cycle(14.0).unacknowledged, "resent");
  store().UpdateSkillStatus(1, SkillCall{"go", {"boat", "home"}},
                            SkillState::kRunning, "");
  Observe(30.0, "boat");
  const Decision d = deliberator_->Cycle(30.0);
  EXPECT_EQ(d.outcome, Outcome::kContinue);
  EXPECT_EQ(d.trigger_id, 0u);
  EXPECT_EQ(d.unacknowledged, "");
}

TEST_F(DeliberatorTest, StatusesOfTriggersNeverSentAreIgnored) {
  Observe(10.0, "boat");
  ASSERT_EQ(deliberator_->Cycle(10.0).trigger_id, 1u);
  store().UpdateSkillStatus(1, SkillCall{"go", {"boat", "home"}},
                            SkillState::kRunning, "");
  // A forged SUCCESS of an id this node never sent, and one of its own id
  // for another skill: neither is the latest skill, the move goes on.
  EXPECT_EQ(store().UpdateSkillStatus(7, SkillCall{"go", {"boat", "home"}},
                                      SkillState::kSuccess, ""),
            StatusUse::kNotSent);
  EXPECT_EQ(store().UpdateSkillStatus(1, SkillCall{"rest", {}},
                                      SkillState::kFailure, "forged"),
            StatusUse::kOtherSkill);
  Observe(11.0, "boat");
  const Decision d = deliberator_->Cycle(11.0);
  EXPECT_EQ(d.outcome, Outcome::kContinue);
  EXPECT_EQ(d.trigger_id, 0u);
  EXPECT_TRUE(Has(d.observations, "skill(go(boat,home),running)"));
  EXPECT_FALSE(Has(d.observations, "succeeded(go(boat,home))"));
  EXPECT_FALSE(Has(d.observations, "failed(rest)"));
  // The next id is still larger than every id seen.
  EXPECT_EQ(store().NextTriggerId(), 8u);
}

TEST_F(DeliberatorTest, ResetStartsANewMission) {
  // The first mission ends at home: nothing left to do.
  Observe(10.0, "boat");
  ASSERT_EQ(deliberator_->Cycle(10.0).trigger_id, 1u);
  store().UpdateSkillStatus(1, SkillCall{"go", {"boat", "home"}},
                            SkillState::kSuccess, "");
  Observe(11.0, "home");
  Decision d = deliberator_->Cycle(11.0);
  ASSERT_EQ(d.outcome, Outcome::kMissionComplete);
  ASSERT_TRUE(d.mission_complete_news);
  // A new mission from the boat: without a reset, succeeded(go(boat,home))
  // keeps the goal away for ever.
  Observe(12.0, "boat");
  ASSERT_EQ(deliberator_->Cycle(12.0).outcome, Outcome::kMissionComplete);
  deliberator_->Reset();
  EXPECT_FALSE(store().HasReceived());
  Observe(13.0, "boat");
  d = deliberator_->Cycle(13.0);
  EXPECT_EQ(d.outcome, Outcome::kPlan);
  EXPECT_FALSE(Has(d.observations, "succeeded(go(boat,home))"));
  EXPECT_FALSE(Has(d.observations, "was(place,home)"));
  // Ids go on: the skill layer must not take it for a repeat of trigger 1.
  EXPECT_EQ(d.trigger_id, 2u);
  store().UpdateSkillStatus(2, SkillCall{"go", {"boat", "home"}},
                            SkillState::kSuccess, "");
  Observe(14.0, "home");
  d = deliberator_->Cycle(14.0);
  EXPECT_EQ(d.outcome, Outcome::kMissionComplete);
  EXPECT_TRUE(d.mission_complete_news);
}

TEST_F(DeliberatorTest, ASucceededSkillDecidedAgainIsNotRepeated) {
  Observe(10.0, "boat");
  store().UpdateResource("temperature_sensor", "failure", 10.0);
  ASSERT_EQ(deliberator_->Cycle(10.0).trigger_id, 1u);
  store().UpdateSkillStatus(1, SkillCall{"shut_down", {}}, SkillState::kSuccess,
                            "");
  store().UpdateResource("temperature_sensor", "failure", 11.0);
  Observe(11.0, "boat");
  const Decision d = deliberator_->Cycle(11.0);
  EXPECT_EQ(d.outcome, Outcome::kContinue);
  EXPECT_EQ(d.trigger_id, 0u);
  EXPECT_EQ(d.reason,
            "safety (do_safe(shut_down) by default d_shut), succeeded as "
            "trigger 1");
}

TEST_F(DeliberatorTest, PlannerErrorsMapToTheirCauses) {
  const std::vector<std::pair<ErrorCode, std::string>> cases = {
      {ErrorCode::kTimeout, "planner_timeout"},
      {ErrorCode::kUnsolvable, "unsolvable"},
      {ErrorCode::kPlannerFailed, "planner_failed"},
      {ErrorCode::kIo, "planner_failed"}};
  double t = 10.0;
  for (const auto& [code, cause] : cases) {
    planner_.errors = {Error{code, "what the planner said"}};
    Observe(t, "boat");
    const Decision d = deliberator_->Cycle(t);
    t += 1.0;
    // The same fallback action as the cycle before: it goes on.
    EXPECT_EQ(d.outcome, d.cycle == 1 ? Outcome::kFallback : Outcome::kContinue)
        << cause;
    EXPECT_EQ(d.fallback_cause, cause);
    EXPECT_EQ(d.action, "hold") << cause;
    EXPECT_NE(d.reason.find("what the planner said"), std::string::npos)
        << d.reason;
    EXPECT_NE(d.reason.find("fallback do_safe(hold) by default f_hold"),
              std::string::npos)
        << d.reason;
    EXPECT_TRUE(Has(d.action_extension, "decision_failure(" + cause + ")"));
    EXPECT_EQ(d.fallback_ms, 1.0);
    EXPECT_TRUE(d.plan.empty());
  }
}

TEST_F(DeliberatorTest, AnEmptyPlanWhileGoalsDoNotHoldIsAFailure) {
  planner_.plan = PlanOf({});
  Observe(10.0, "boat");
  const Decision d = deliberator_->Cycle(10.0);
  EXPECT_EQ(d.outcome, Outcome::kFallback);
  EXPECT_EQ(d.fallback_cause, "planner_failed");
  EXPECT_NE(d.reason.find("empty plan"), std::string::npos) << d.reason;
}

// A plan is validated against the domain and the problem before its first
// step is verified: none of these reaches the verification.
TEST_F(DeliberatorTest, APlanThatDoesNotValidateIsAPlannerFailure) {
  const std::vector<std::pair<planning::Plan, std::string>> cases = {
      {PlanOf({{"teleport", {"boat", "home"}}}),
       "no action 'teleport' in the domain"},
      {PlanOf({{"go", {"boat", "atlantis"}}}), "no object 'atlantis'"},
      {PlanOf({{"go", {"home", "boat"}}}), "precondition not satisfied"},
      {PlanOf({{"go", {"boat"}}}), "takes 2 argument(s), found 1"},
      {PlanOf({{"rest", {}}}), "goal not satisfied"},
  };
  double t = 10.0;
  for (const auto& [plan, why] : cases) {
    planner_.plan = plan;
    Observe(t, "boat");
    const Decision d = deliberator_->Cycle(t);
    t += 1.0;
    // The hold sent at the first cycle goes on (continue) while pending.
    EXPECT_TRUE(d.outcome == Outcome::kFallback ||
                d.outcome == Outcome::kContinue)
        << Summary(d);
    EXPECT_EQ(d.fallback_cause, "planner_failed") << why;
    EXPECT_EQ(d.action, "hold") << why;
    EXPECT_NE(d.reason.find("does not validate"), std::string::npos)
        << d.reason;
    EXPECT_NE(d.reason.find(why), std::string::npos) << d.reason;
    EXPECT_EQ(d.verification_ms, 0.0) << why;
  }
}

TEST_F(DeliberatorTest, AGoalOutsideTheDomainIsAPlannerFailure) {
  LoadTheory(std::string(kTheory) + kFallback +
             "g_film :: true :> goal(filmed(fish)).\n");
  Observe(10.0, "boat");
  const Decision d = deliberator_->Cycle(10.0);
  EXPECT_EQ(d.outcome, Outcome::kFallback);
  EXPECT_EQ(d.fallback_cause, "planner_failed");
  EXPECT_NE(d.reason.find("'filmed' is not a predicate of domain test"),
            std::string::npos)
      << d.reason;
  EXPECT_TRUE(planner_.problems.empty());
}

TEST_F(DeliberatorTest, NoVerifiedActionFallsBack) {
  Observe(10.0, "boat");
  store().UpdateResource("motors", "failure", 10.0);
  const Decision d = deliberator_->Cycle(10.0);
  EXPECT_EQ(d.outcome, Outcome::kFallback);
  EXPECT_EQ(d.fallback_cause, "no_verified_action");
  EXPECT_EQ(d.action, "hold");
  EXPECT_EQ(d.plan.size(), 2u);
  EXPECT_NE(d.reason.find("next_action(go(boat,home)) has no do_safe"),
            std::string::npos)
      << d.reason;
}

TEST_F(DeliberatorTest, InconsistentObservationsFallBackOnMissionFacts) {
  Observe(10.0, "boat");
  store().UpdateResource("x", "on", 10.0);
  store().UpdateResource("y", "on", 10.0);
  const Decision d = deliberator_->Cycle(10.0);
  EXPECT_TRUE(d.inconsistent);
  EXPECT_TRUE(d.extension.empty());
  EXPECT_NE(d.conflict.find("p (o_x)"), std::string::npos) << d.conflict;
  EXPECT_EQ(d.outcome, Outcome::kFallback);
  EXPECT_EQ(d.fallback_cause, "inconsistent_observations");
  // f_hold comes before f_surface in file order: the first do_safe.
  EXPECT_EQ(d.action, "hold");
  EXPECT_TRUE(
      Has(d.action_extension, "decision_failure(inconsistent_observations)"));
  EXPECT_TRUE(Has(d.action_extension, "waypoint(home)"));
  EXPECT_FALSE(Has(d.action_extension, "resource(place,boat)"));
  EXPECT_TRUE(planner_.problems.empty());
}

// The engine, except that clearing the observations (SetObservations of
// none) fails once `fail_clearing` is set.
class ClearingFails : public reasoning::Reasoner {
 public:
  explicit ClearingFails(reasoning::Reasoner& engine) : engine_(engine) {}
  Expected<void> SetStaticFacts(
      const std::vector<reasoning::Literal>& literals) override {
    return engine_.SetStaticFacts(literals);
  }
  Expected<void> SetObservations(
      const std::vector<reasoning::Literal>& literals) override {
    if (fail_clearing && literals.empty()) {
      return Unexpected(ErrorCode::kResource, "out of stack");
    }
    return engine_.SetObservations(literals);
  }
  Expected<reasoning::ExtensionResult> ComputeExtension() override {
    return engine_.ComputeExtension();
  }
  Expected<reasoning::ExtensionResult> ComputeExtensionWith(
      const std::vector<reasoning::Literal>& extra) override {
    return engine_.ComputeExtensionWith(extra);
  }
  Expected<reasoning::AllExtensionsResult> ComputeAllExtensions(
      std::size_t max_count) override {
    return engine_.ComputeAllExtensions(max_count);
  }
  Expected<reasoning::Derivation> Explain(
      const reasoning::Literal& literal) override {
    return engine_.Explain(literal);
  }
  bool fail_clearing = false;

 private:
  reasoning::Reasoner& engine_;
};

// When the observations are inconsistent and the engine then fails to
// clear them for the fallback, the cycle is a fallback with no action and
// the engine's error: its outcome was left empty.
TEST_F(DeliberatorTest, InconsistentObservationsThatCannotBeClearedFallBack) {
  auto mission = ParseMission(
      "name: t\nwaypoints:\n  home: [0, 0, 0]\n  boat: [30, 40, 0]\n",
      "t.yaml");
  ASSERT_TRUE(mission.ok()) << mission.error().message;
  auto domain = planning::ParseDomain(kDomain, "test.pddl");
  ASSERT_TRUE(domain.ok()) << domain.error().message;
  ClearingFails engine(SharedEngine());
  engine.fail_clearing = true;
  Deliberator deliberator({}, *mission,
                          ProblemWriter(*domain, mission->Objects()), engine,
                          planner_, clock_);
  deliberator.observations().UpdateResource("place", "boat", 10.0);
  deliberator.observations().UpdateResource("x", "on", 10.0);
  deliberator.observations().UpdateResource("y", "on", 10.0);
  const Decision d = deliberator.Cycle(10.0);
  EXPECT_TRUE(d.inconsistent);
  EXPECT_NE(d.conflict.find("p (o_x)"), std::string::npos) << d.conflict;
  EXPECT_EQ(d.outcome, Outcome::kFallback) << Summary(d);
  EXPECT_EQ(d.reason, "the reasoning engine failed: resource: out of stack");
  EXPECT_TRUE(d.action.empty());
  EXPECT_EQ(d.trigger_id, 0u);
  EXPECT_TRUE(planner_.problems.empty());
}

// The fallback cleared the engine's observations; the next cycle sets the
// store's again, and the mission's facts are still there.
TEST_F(DeliberatorTest, CycleAfterAnInconsistentOneSeesTheObservations) {
  Observe(10.0, "boat");
  store().UpdateResource("x", "on", 10.0);
  store().UpdateResource("y", "on", 10.0);
  ASSERT_TRUE(deliberator_->Cycle(10.0).inconsistent);
  store().UpdateResource("y", "off", 11.0);
  const Decision d = deliberator_->Cycle(11.0);
  EXPECT_FALSE(d.inconsistent) << d.conflict;
  EXPECT_TRUE(Has(d.extension, "resource(place,boat)"));
  EXPECT_TRUE(Has(d.extension, "p"));
  EXPECT_TRUE(Has(d.extension, "waypoint(home)"));
  EXPECT_NE(d.fallback_cause, "inconsistent_observations");
}

TEST_F(DeliberatorTest, SilentSkillLayerFallsBack) {
  Observe(10.0, "boat");
  const Decision d = deliberator_->Cycle(13.5);  // 3.5 s old: stale
  EXPECT_EQ(d.outcome, Outcome::kFallback);
  EXPECT_EQ(d.fallback_cause, "skill_layer_silent");
  EXPECT_EQ(d.action, "hold");
  EXPECT_FALSE(Has(d.observations, "resource(place,boat)"));
  EXPECT_TRUE(Has(d.observations, "was(place,boat)"));
  EXPECT_TRUE(planner_.problems.empty());
  // Nothing at all was ever received: the same.
  ObservationStore empty;
  EXPECT_FALSE(empty.HasFresh(0.0, 3.0));
}

TEST_F(DeliberatorTest, NoFallbackRuleLeavesTheActionEmpty) {
  LoadTheory(kTheory);
  planner_.errors = {Error{ErrorCode::kTimeout, "after 1000 ms"}};
  Observe(10.0, "boat");
  const Decision d = deliberator_->Cycle(10.0);
  EXPECT_EQ(d.outcome, Outcome::kFallback);
  EXPECT_EQ(d.fallback_cause, "planner_timeout");
  EXPECT_TRUE(d.action.empty());
  EXPECT_EQ(d.trigger_id, 0u);
  EXPECT_NE(d.reason.find("no fallback action: no rule derives a do_safe from "
                          "decision_failure(planner_timeout)"),
            std::string::npos)
      << d.reason;
}

TEST_F(DeliberatorTest, ExplainsWhatIsAndIsNotInTheExtension) {
  auto early = deliberator_->Explain("at(boat)");
  ASSERT_FALSE(early.ok());
  EXPECT_EQ(early.error().code, ErrorCode::kInvalidArgument);

  Observe(10.0, "boat");
  (void)deliberator_->Cycle(10.0);
  auto holds = deliberator_->Explain(" at( boat ) ");
  ASSERT_TRUE(holds.ok()) << holds.error().message;
  EXPECT_TRUE(holds->holds);
  EXPECT_EQ(holds->literal, "at(boat)");
  EXPECT_NE(holds->text.find("at(boat)   <- W rule o_at"), std::string::npos)
      << holds->text;
  EXPECT_NE(holds->text.find("resource(place,boat)   <- observation"),
            std::string::npos)
      << holds->text;

  auto absent = deliberator_->Explain("at(home)");
  ASSERT_TRUE(absent.ok()) << absent.error().message;
  EXPECT_FALSE(absent->holds);
  EXPECT_NE(absent->text.find("nothing derives it"), std::string::npos)
      << absent->text;

  auto bad = deliberator_->Explain("at(");
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().code, ErrorCode::kSyntax);
}

TEST_F(DeliberatorTest, ExplainsABlockedDefault) {
  Observe(10.0, "boat");
  store().RecordTrigger(3, SkillCall{"go", {"boat", "home"}}, 9.0);
  store().UpdateSkillStatus(3, SkillCall{"go", {"boat", "home"}},
                            SkillState::kSuccess, "");
  const Decision d = deliberator_->Cycle(10.0);
  ASSERT_EQ(d.outcome, Outcome::kMissionComplete);
  auto blocked = deliberator_->Explain("goal(at(home))");
  ASSERT_TRUE(blocked.ok()) << blocked.error().message;
  EXPECT_FALSE(blocked->holds);
  EXPECT_NE(blocked->text.find("default g_home would add it, but "
                               "~goal(at(home)) (by g_back) blocks it"),
            std::string::npos)
      << blocked->text;
  EXPECT_NE(blocked->text.find("its complement is in the extension"),
            std::string::npos)
      << blocked->text;
}

// Replay, given the store's part of each recorded W_obs, decides every
// kind of cycle as Cycle did, and leaves the store alone.
TEST_F(DeliberatorTest, ReplayDecidesAsTheCycleDid) {
  std::vector<Decision> recorded;
  Observe(10.0, "boat");
  recorded.push_back(deliberator_->Cycle(10.0));  // plan, trigger 1
  Observe(11.0, "boat");
  recorded.push_back(deliberator_->Cycle(11.0));  // continue: sent
  store().UpdateSkillStatus(1, {"go", {"boat", "home"}}, SkillState::kRunning,
                            "");
  Observe(12.0, "boat");
  recorded.push_back(deliberator_->Cycle(12.0));  // continue: running
  store().UpdateSkillStatus(1, {"go", {"boat", "home"}}, SkillState::kFailure,
                            "stuck");
  Observe(13.0, "boat");
  recorded.push_back(deliberator_->Cycle(13.0));  // plan again, trigger 2
  Observe(14.0, "boat", 10.0);
  recorded.push_back(deliberator_->Cycle(14.0));  // override: go_boat
  store().UpdateResource("x", "on", 15.0);
  store().UpdateResource("y", "on", 15.0);
  Observe(15.0, "boat");
  recorded.push_back(deliberator_->Cycle(15.0));  // inconsistent
  recorded.push_back(deliberator_->Cycle(30.0));  // skill layer silent
  store().UpdateResource("y", "off", 31.0);
  store().UpdateResource("temperature_sensor", "failure", 31.0);
  Observe(31.0, "boat");
  recorded.push_back(deliberator_->Cycle(31.0));  // safety
  // At 30 s the fallback's hold has had no status for 15 s: it is sent
  // again and goes on (continue).
  const std::vector<Outcome> outcomes = {Outcome::kPlan,     Outcome::kContinue,
                                         Outcome::kContinue, Outcome::kPlan,
                                         Outcome::kOverride, Outcome::kFallback,
                                         Outcome::kContinue, Outcome::kSafety};
  ASSERT_EQ(recorded.size(), outcomes.size());
  const auto latest = store().LatestSkill();
  const std::uint64_t next_id = store().NextTriggerId();
  const std::size_t mission_facts = deliberator_->mission().Facts().size();
  for (std::size_t i = 0; i < recorded.size(); ++i) {
    const Decision& old = recorded[i];
    EXPECT_EQ(old.outcome, outcomes[i]) << i << ": " << old.reason;
    ASSERT_GE(old.observations.size(), mission_facts);
    const std::vector<std::string> observations(
        old.observations.begin(),
        old.observations.end() - static_cast<std::ptrdiff_t>(mission_facts));
    const Decision now =
        deliberator_->Replay(old.cycle, old.stamp, observations);
    EXPECT_EQ(now.cycle, old.cycle);
    EXPECT_EQ(now.outcome, old.outcome) << i << ": " << now.reason;
    EXPECT_EQ(now.action, old.action) << i;
    EXPECT_EQ(now.action_args, old.action_args) << i;
    EXPECT_EQ(now.fallback_cause, old.fallback_cause) << i;
    EXPECT_EQ(now.goals, old.goals) << i;
    EXPECT_EQ(now.observations, old.observations) << i;
    EXPECT_EQ(now.extension, old.extension) << i;
    EXPECT_EQ(now.action_extension, old.action_extension) << i;
    EXPECT_EQ(now.trigger_id, 0u) << i;
    if (old.outcome != Outcome::kContinue) {
      EXPECT_EQ(now.reason, old.reason) << i;
    }
  }
  EXPECT_EQ(recorded[2].reason,
            "plan (verified step 0 of 2), running as trigger 1");
  EXPECT_EQ(
      deliberator_
          ->Replay(3, 12.0,
                   {"resource(place,boat)", "skill(go(boat,home),running)"})
          .reason,
      "plan (verified step 0 of 2), running as the latest skill");
  ASSERT_TRUE(store().LatestSkill().has_value());
  EXPECT_EQ(store().LatestSkill()->id, latest->id);
  EXPECT_EQ(store().NextTriggerId(), next_id);
}

// ExplainWith adds literals to the latest W_obs: the fallback's or the
// verifying extension; after an inconsistent cycle, to none of it.
TEST_F(DeliberatorTest, ExplainsInTheExtensionWithAddedLiterals) {
  Observe(10.0, "boat");
  deliberator_->Cycle(10.0);
  auto plain = deliberator_->Explain("do_safe(hold)");
  ASSERT_TRUE(plain.ok()) << plain.error().message;
  EXPECT_FALSE(plain->holds);
  auto with = deliberator_->ExplainWith("do_safe(hold)",
                                        {"decision_failure(unsolvable)"});
  ASSERT_TRUE(with.ok()) << with.error().message;
  EXPECT_TRUE(with->holds);
  EXPECT_EQ(with->text,
            "do_safe(hold)   <- default f_hold\n"
            "  decision_failure(unsolvable)   <- observation\n");
  auto blocked = deliberator_->ExplainWith(
      "do_safe(go(boat,home))", {"next_action(go(boat,home))", "low_battery"});
  ASSERT_TRUE(blocked.ok()) << blocked.error().message;
  EXPECT_FALSE(blocked->holds);
  EXPECT_NE(blocked->text.find("its complement is in the extension:\n"
                               "~do_safe(go(boat,home))   <- W rule v_not_a"),
            std::string::npos)
      << blocked->text;

  store().UpdateResource("x", "on", 11.0);
  store().UpdateResource("y", "on", 11.0);
  Observe(11.0, "boat");
  ASSERT_TRUE(deliberator_->Cycle(11.0).inconsistent);
  auto after = deliberator_->ExplainWith(
      "do_safe(surface)", {"decision_failure(inconsistent_observations)"});
  ASSERT_TRUE(after.ok()) << after.error().message;
  // Without the store's clashing literals the fallback's extension exists.
  EXPECT_TRUE(after->holds);
  EXPECT_EQ(after->text,
            "do_safe(surface)   <- default f_surface\n"
            "  decision_failure(inconsistent_observations)   <- observation\n");
}

// The node reports how many extensions there are and where they differ
// when the priority order chose among several.
TEST_F(DeliberatorTest, SummarizesTheExtensions) {
  auto early = deliberator_->SummarizeExtensions(16);
  ASSERT_FALSE(early.ok());
  EXPECT_EQ(early.error().code, ErrorCode::kInvalidArgument);

  Observe(10.0, "boat");
  deliberator_->Cycle(10.0);
  auto one = deliberator_->SummarizeExtensions(16);
  ASSERT_TRUE(one.ok()) << one.error().message;
  EXPECT_FALSE(one->several());
  EXPECT_EQ(one->count, 1u);
  EXPECT_TRUE(one->disputed.empty());

  LoadTheory(std::string(kTheory) + kFallback +
             "n_calm  :: at(boat) :> calm.\n"
             "n_rough :: at(boat) :> ~calm.\n");
  Observe(11.0, "boat");
  deliberator_->Cycle(11.0);
  auto several = deliberator_->SummarizeExtensions(16);
  ASSERT_TRUE(several.ok()) << several.error().message;
  EXPECT_TRUE(several->several());
  EXPECT_EQ(several->count, 2u);
  EXPECT_FALSE(several->cut);
  EXPECT_EQ(several->disputed, (std::vector<std::string>{"calm", "~calm"}));
  auto bounded = deliberator_->SummarizeExtensions(1);
  ASSERT_TRUE(bounded.ok()) << bounded.error().message;
  EXPECT_TRUE(bounded->several());
  EXPECT_TRUE(bounded->cut);
}

// --- what if ---------------------------------------------------------------

TEST_F(DeliberatorTest, WhatIfDecidesWithoutActing) {
  // A twin that runs the same cycles without the question, for comparison.
  std::unique_ptr<Deliberator> twin_owner = MakeDeliberator();
  Deliberator& twin = *twin_owner;
  twin.observations().UpdateResource("place", "boat", 10.0);
  twin.observations().UpdateDatum("battery", {90.0}, 10.0);
  twin.Cycle(10.0);

  Observe(10.0, "boat");
  const Decision before = deliberator_->Cycle(10.0);
  ASSERT_EQ(before.outcome, Outcome::kPlan);
  const std::size_t problems = planner_.problems.size();

  // A mission fact removed as well: the static facts must come back too.
  auto answer =
      deliberator_->WhatIf({"resource(temperature_sensor,failure)"},
                           {"resource(place,boat)", "waypoint(boat)"});
  ASSERT_TRUE(answer.ok()) << answer.error().message;
  const Decision& d = answer->decision;
  EXPECT_EQ(d.outcome, Outcome::kSafety);
  EXPECT_EQ(d.action, "shut_down");
  EXPECT_EQ(answer->safety_action, "shut_down");
  EXPECT_EQ(d.trigger_id, 0u);
  EXPECT_EQ(d.cycle, before.cycle);
  EXPECT_TRUE(Has(d.observations, "resource(temperature_sensor,failure)"));
  EXPECT_FALSE(Has(d.observations, "resource(place,boat)"));
  EXPECT_TRUE(Has(answer->added, "do_safe(shut_down)"));
  EXPECT_TRUE(Has(answer->added, "sensor_failure(temperature_sensor)"));
  EXPECT_TRUE(Has(answer->removed, "at(boat)"));
  EXPECT_TRUE(Has(answer->removed, "waypoint(boat)"));
  EXPECT_FALSE(Has(d.observations, "waypoint(boat)"));
  EXPECT_TRUE(Has(answer->now_applied, "d_shut: do_safe(shut_down)"));
  // A safety action needs no plan.
  EXPECT_EQ(planner_.problems.size(), problems);

  // Nothing of the node's state moved: the latest record, the store and
  // the trigger ids.
  ASSERT_TRUE(deliberator_->last().has_value());
  EXPECT_EQ(deliberator_->last()->outcome, Outcome::kPlan);
  EXPECT_EQ(store().LatestSkill()->id, before.trigger_id);
  const Decision next = deliberator_->Cycle(11.0);
  const Decision expected = twin.Cycle(11.0);
  EXPECT_EQ(next.outcome, Outcome::kContinue);
  EXPECT_EQ(next.outcome, expected.outcome);
  EXPECT_EQ(next.reason, expected.reason);
  EXPECT_EQ(next.extension, expected.extension);
  EXPECT_EQ(next.observations, expected.observations);
  EXPECT_EQ(next.trigger_id, 0u);
}

TEST_F(DeliberatorTest, WhatIfPlansAndNormalisesLiterals) {
  Observe(10.0, "boat");
  store().UpdateResource("temperature_sensor", "failure", 10.0);
  ASSERT_EQ(deliberator_->Cycle(10.0).outcome, Outcome::kSafety);
  // Written with blanks: removed all the same.
  auto answer = deliberator_->WhatIf({}, {"resource( temperature_sensor , "
                                          "failure )"});
  ASSERT_TRUE(answer.ok()) << answer.error().message;
  EXPECT_EQ(answer->decision.outcome, Outcome::kPlan);
  EXPECT_EQ(answer->decision.action, "go");
  EXPECT_EQ(answer->decision.action_args,
            (std::vector<std::string>{"boat", "home"}));
  EXPECT_EQ(answer->decision.plan,
            (std::vector<std::string>{"(go boat home)", "(rest)"}));
  EXPECT_TRUE(answer->safety_action.empty());
  EXPECT_TRUE(Has(answer->removed, "do_safe(shut_down)"));
  EXPECT_TRUE(Has(answer->no_longer_applied, "d_shut: do_safe(shut_down)"));
  // The next cycle still sees the failure.
  EXPECT_EQ(deliberator_->Cycle(11.0).outcome, Outcome::kContinue);
  EXPECT_EQ(deliberator_->last()->action, "shut_down");
}

TEST_F(DeliberatorTest, WhatIfRefusesBadInput) {
  auto early = deliberator_->WhatIf({"p"}, {});
  ASSERT_FALSE(early.ok());
  EXPECT_EQ(early.error().code, ErrorCode::kInvalidArgument);
  Observe(10.0, "boat");
  deliberator_->Cycle(10.0);
  auto bad = deliberator_->WhatIf({"resource(gps"}, {});
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().code, ErrorCode::kSyntax);
  EXPECT_NE(bad.error().message.find("'resource(gps'"), std::string::npos)
      << bad.error().message;
}

TEST_F(DeliberatorTest, WhatIfReportsInconsistency) {
  Observe(10.0, "boat");
  deliberator_->Cycle(10.0);
  auto answer = deliberator_->WhatIf({"resource(x,on)", "resource(y,on)"}, {});
  ASSERT_TRUE(answer.ok()) << answer.error().message;
  EXPECT_TRUE(answer->decision.inconsistent);
  EXPECT_EQ(answer->decision.fallback_cause, "inconsistent_observations");
  // As the cycle does (InconsistentObservationsFallBackOnMissionFacts).
  EXPECT_EQ(answer->decision.action, "hold");
  EXPECT_NE(answer->decision.conflict.find("p (o_x)"), std::string::npos);
  // The engine has the latest W_obs back.
  EXPECT_FALSE(deliberator_->Cycle(11.0).inconsistent);
}

// --- the live theory
// -----------------------------------------------------------

class LiveTheoryTest : public DeliberatorTest {
 protected:
  void SetUp() override {
    DeliberatorTest::SetUp();
    rules_ = dir_ / "rules";
    fs::create_directories(rules_);
    Write("10_theory.pl", kTheory);
    Write("20_fallback.pl", kFallback);
    auto snapshot = live_.Snapshot(rules_.string());
    ASSERT_TRUE(snapshot.ok()) << snapshot.error().message;
    auto installed = live_.Install(SharedEngine(), *snapshot);
    ASSERT_TRUE(installed.ok()) << installed.error().message;
    deliberator_->SetRulesHash(installed->hash);
  }
  void Write(const std::string& name, const std::string& text) {
    std::ofstream(rules_ / name) << text;
  }
  // Copies the folder, checks it on `w_obs` and installs it when it passes.
  TheoryCheck Reload(const std::vector<std::vector<std::string>>& w_obs) {
    auto snapshot = live_.Snapshot(rules_.string());
    if (!snapshot.ok())
      return TheoryCheck{false, "", {snapshot.error().message}};
    TheoryCheck check = live_.Check(*snapshot, w_obs);
    if (check.ok) {
      auto installed = live_.Install(SharedEngine(), *snapshot);
      EXPECT_TRUE(installed.ok()) << installed.error().message;
      if (installed.ok()) deliberator_->SetRulesHash(installed->hash);
    }
    return check;
  }

  fs::path rules_;
  LiveTheory live_{LiveTheoryOptions{NMR_EVAL, NMR_SOURCE_DIR "/rules/nmr", "",
                                     "", "", std::chrono::milliseconds(20000)}};
};

TEST_F(LiveTheoryTest, ReloadChangesTheNextCycleAndKeepsTheStore) {
  Observe(10.0, "boat");
  store().UpdateResource("camera", "on", 10.0);
  const Decision before = deliberator_->Cycle(10.0);
  ASSERT_EQ(before.outcome, Outcome::kPlan);
  const std::string old_hash = live_.current_hash();
  EXPECT_EQ(before.rules_hash, old_hash);

  // A rule that sends the vehicle to the boat whenever it is at the boat.
  Write("15_more.pl", "w_stay :: at(boat) -> do_safe(hold).\n");
  const TheoryCheck check = Reload({before.observations});
  ASSERT_TRUE(check.ok) << (check.errors.empty() ? "" : check.errors[0]);
  EXPECT_EQ(check.cases, 1);
  EXPECT_EQ(check.hash, live_.current_hash());
  EXPECT_NE(live_.current_hash(), old_hash);
  EXPECT_EQ(live_.previous_hash(), old_hash);
  EXPECT_EQ(live_.current()->source_files.size(), 3u);

  const Decision after = deliberator_->Cycle(11.0);
  EXPECT_EQ(after.outcome, Outcome::kSafety);
  EXPECT_EQ(after.action, "hold");
  EXPECT_EQ(after.rules_hash, live_.current_hash());
  // The store went on: the trigger ids and what was ever seen.
  EXPECT_EQ(after.trigger_id, before.trigger_id + 1);
  EXPECT_TRUE(Has(after.observations, "was(camera,on)"));

  // Back to the theory before, and forward again.
  auto back = live_.Rollback(SharedEngine());
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(back->hash, old_hash);
  deliberator_->SetRulesHash(back->hash);
  EXPECT_EQ(deliberator_->Cycle(12.0).outcome, Outcome::kPlan);
  auto forward = live_.Rollback(SharedEngine());
  ASSERT_TRUE(forward.ok()) << forward.error().message;
  EXPECT_EQ(forward->hash, check.hash);
}

TEST_F(LiveTheoryTest, ARejectedTheoryLeavesTheOneInForce) {
  Observe(10.0, "boat");
  const Decision before = deliberator_->Cycle(10.0);
  const std::string hash = live_.current_hash();

  Write("15_more.pl", "w_ok :: p -> q.\nw_bad :: p -> .\n");
  const TheoryCheck syntax = Reload({before.observations});
  EXPECT_FALSE(syntax.ok);
  ASSERT_FALSE(syntax.errors.empty());
  // Named as the user's file, with its line, not as the private copy.
  const std::string where = (rules_ / "15_more.pl").string() + ":2:";
  EXPECT_EQ(syntax.errors[0].compare(0, where.size(), where), 0)
      << syntax.errors[0];
  EXPECT_EQ(live_.current_hash(), hash);

  // It loads, but the engine fails on a recorded W_obs.
  Write("15_more.pl", "w_grow :: n(X) -> n(s(X)).\nf_n :: true -> n(z).\n");
  const TheoryCheck runaway = Reload({before.observations});
  EXPECT_FALSE(runaway.ok);
  ASSERT_FALSE(runaway.errors.empty());
  EXPECT_NE(runaway.errors[0].find("recorded cycle 1 of 1"), std::string::npos)
      << runaway.errors[0];
  EXPECT_EQ(live_.current_hash(), hash);
  EXPECT_FALSE(live_.previous().has_value());

  // The cycle goes on with the theory in force.
  const Decision after = deliberator_->Cycle(11.0);
  EXPECT_EQ(after.outcome, Outcome::kContinue);
  EXPECT_EQ(after.rules_hash, hash);
  auto none = live_.Rollback(SharedEngine());
  ASSERT_FALSE(none.ok());
  EXPECT_EQ(none.error().code, ErrorCode::kInvalidArgument);
}

TEST(LiveTheoryLintTest, TheLintersErrorsRejectATheory) {
  const fs::path dir = fs::temp_directory_path() /
                       ("nmr_live_lint_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "10_ok.pl") << "o_cam :: resource(camera, on) -> "
                                     "filming.\nd_hold :: filming :> "
                                     "do_safe(hold).\n";
  LiveTheory live(LiveTheoryOptions{NMR_EVAL, NMR_SOURCE_DIR "/rules/nmr",
                                    NMR_LINT,
                                    NMR_SOURCE_DIR "/config/contract/auv.yaml",
                                    NMR_SOURCE_DIR "/pddl/auv_domain.pddl",
                                    std::chrono::milliseconds(20000)});
  auto clean = live.Snapshot(dir.string());
  ASSERT_TRUE(clean.ok()) << clean.error().message;
  // Warnings (two do_safe without precedence) do not reject it.
  std::ofstream(dir / "20_more.pl") << "d_surface :: filming :> "
                                       "do_safe(surface).\n";
  auto warned = live.Snapshot(dir.string());
  ASSERT_TRUE(warned.ok()) << warned.error().message;
  const TheoryCheck with_warnings = live.Check(*warned, {});
  EXPECT_TRUE(with_warnings.ok)
      << (with_warnings.errors.empty() ? "" : with_warnings.errors[0]);

  // It loads and evaluates, but a body literal nothing produces is a typo.
  std::ofstream(dir / "20_more.pl") << "w_typo :: ~filmng -> "
                                       "do_safe(surface).\n";
  auto typo = live.Snapshot(dir.string());
  ASSERT_TRUE(typo.ok()) << typo.error().message;
  const TheoryCheck rejected = live.Check(*typo, {});
  EXPECT_FALSE(rejected.ok);
  ASSERT_EQ(rejected.errors.size(), 1u);
  const std::string where = (dir / "20_more.pl").string() + ":1: error:";
  EXPECT_EQ(rejected.errors[0].compare(0, where.size(), where), 0)
      << rejected.errors[0];
  EXPECT_NE(rejected.errors[0].find("[unproducible]"), std::string::npos);
  fs::remove_all(dir);
}

TEST_F(LiveTheoryTest, SnapshotIsACopy) {
  std::string root;
  {
    auto snapshot = live_.Snapshot(rules_.string());
    ASSERT_TRUE(snapshot.ok()) << snapshot.error().message;
    ASSERT_EQ(snapshot->files.size(), 2u);
    EXPECT_NE(snapshot->files[0], snapshot->source_files[0]);
    // Editing the folder afterwards changes nothing of what was copied.
    Write("10_theory.pl", "broken :: ->.\n");
    EXPECT_TRUE(live_.Check(*snapshot, {}).ok);
    root = snapshot->root;
    EXPECT_TRUE(fs::is_directory(root));
  }
  // The last copy of the snapshot took its folder with it.
  EXPECT_FALSE(fs::exists(root));

  auto missing = live_.Snapshot((dir_ / "none").string());
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().code, ErrorCode::kIo);
  fs::create_directories(dir_ / "empty");
  auto no_rules = live_.Snapshot((dir_ / "empty").string());
  ASSERT_FALSE(no_rules.ok());
  EXPECT_NE(no_rules.error().message.find("no .pl file"), std::string::npos);
}

TEST(FolderWatchTest, ReportsABurstOnceItIsQuiet) {
  const fs::path dir = fs::temp_directory_path() /
                       ("nmr_watch_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  auto watch = FolderWatch::Open(dir.string());
  ASSERT_TRUE(watch.ok()) << watch.error().message;
  using std::chrono::milliseconds;
  const auto t0 = std::chrono::steady_clock::now();
  std::ofstream(dir / "notes.txt") << "not a rule file";
  EXPECT_FALSE(watch->Poll(t0, milliseconds(500)));
  EXPECT_FALSE(watch->Poll(t0 + milliseconds(600), milliseconds(500)));
  std::ofstream(dir / "a.pl") << "w :: p -> q.\n";
  std::ofstream(dir / "b.pl") << "w2 :: q -> r.\n";
  EXPECT_FALSE(watch->Poll(t0 + milliseconds(700), milliseconds(500)));
  EXPECT_FALSE(watch->Poll(t0 + milliseconds(1100), milliseconds(500)));
  EXPECT_TRUE(watch->Poll(t0 + milliseconds(1200), milliseconds(500)));
  EXPECT_FALSE(watch->Poll(t0 + milliseconds(2000), milliseconds(500)));
  fs::remove(dir / "a.pl");
  EXPECT_FALSE(watch->Poll(t0 + milliseconds(2100), milliseconds(500)));
  EXPECT_TRUE(watch->Poll(t0 + milliseconds(2600), milliseconds(500)));
  auto gone = FolderWatch::Open((dir / "none").string());
  EXPECT_FALSE(gone.ok());
  fs::remove_all(dir);
}

}  // namespace
}  // namespace nmr_deliberation::decision
