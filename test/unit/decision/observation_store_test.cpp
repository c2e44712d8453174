#include "nmr_deliberation/decision/observation_store.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace nmr_deliberation::decision {
namespace {

bool Has(const std::vector<std::string>& literals, const std::string& l) {
  return std::find(literals.begin(), literals.end(), l) != literals.end();
}

TEST(ObservationStoreTest, LatestValuesInAFixedOrder) {
  ObservationStore store;
  store.UpdateResource("usbl", "not_captured", 10.0);
  store.UpdateResource("gps", "captured", 10.0);
  store.UpdateDatum("battery", {87.5}, 10.0);
  store.UpdateDatum("position", {1.0, -2.0, 0.5}, 10.0);
  store.UpdateResource("gps", "not_captured", 11.0);
  EXPECT_EQ(store.Literals(11.0, 3.0),
            (std::vector<std::string>{
                "resource(gps,not_captured)", "resource(usbl,not_captured)",
                "data(battery,87.5)", "data(position,1.0,-2.0,0.5)",
                "was(gps,captured)", "was(gps,not_captured)",
                "was(usbl,not_captured)"}));
}

TEST(ObservationStoreTest, StaleValuesAreAbsentButHistoryStays) {
  ObservationStore store;
  store.UpdateResource("gps", "captured", 10.0);
  store.UpdateDatum("battery", {50.0}, 12.0);
  EXPECT_TRUE(store.HasFresh(13.0, 3.0));
  auto literals = store.Literals(13.5, 3.0);
  EXPECT_FALSE(Has(literals, "resource(gps,captured)"));
  EXPECT_TRUE(Has(literals, "was(gps,captured)"));
  EXPECT_TRUE(Has(literals, "data(battery,50.0)"));
  // Exactly max_age old is still fresh.
  EXPECT_TRUE(Has(store.Literals(13.0, 3.0), "resource(gps,captured)"));
  EXPECT_FALSE(store.HasFresh(15.5, 3.0));
  EXPECT_FALSE(Has(store.Literals(15.5, 3.0), "data(battery,50.0)"));
}

TEST(ObservationStoreTest, HasReceivedOnceResourcesAndDataArrivedEvenStale) {
  ObservationStore store;
  EXPECT_FALSE(store.HasReceived());
  store.UpdateResource("gps", "captured", 10.0);
  // Resources alone (or data alone) are half of what the skill layer
  // publishes every period: not yet enough to decide on.
  EXPECT_FALSE(store.HasReceived());
  store.UpdateDatum("battery", {50.0}, 10.0);
  EXPECT_TRUE(store.HasReceived());
  EXPECT_FALSE(store.HasFresh(20.0, 3.0));
  EXPECT_TRUE(store.HasReceived());

  ObservationStore data_only;
  data_only.UpdateDatum("battery", {50.0}, 1.0);
  EXPECT_FALSE(data_only.HasReceived());
}

TEST(ObservationStoreTest, NotFiniteOrOddSizedDataWriteNothing) {
  ObservationStore store;
  store.UpdateDatum("battery", {50.0}, 1.0);
  store.UpdateDatum("battery", {std::numeric_limits<double>::quiet_NaN()}, 2.0);
  store.UpdateDatum("pair", {1.0, 2.0}, 2.0);
  EXPECT_EQ(store.Literals(2.0, 3.0), std::vector<std::string>{});
  EXPECT_TRUE(store.HasFresh(2.0, 3.0));  // the pair is fresh, if unused
}

TEST(ObservationStoreTest, SkillTermsStatusesAndHistory) {
  ObservationStore store;
  EXPECT_FALSE(store.LatestSkill().has_value());
  EXPECT_EQ(store.NextTriggerId(), 1u);
  const SkillCall move{"move_to", {"home", "t1_start"}};
  const SkillCall dive{"dive", {}};
  EXPECT_EQ(move.ToTerm(), "move_to(home,t1_start)");
  EXPECT_EQ(dive.ToTerm(), "dive");

  store.RecordTrigger(1, move, 5.0);
  ASSERT_TRUE(store.LatestSkill().has_value());
  EXPECT_FALSE(store.LatestSkill()->state.has_value());
  EXPECT_EQ(store.LatestSkill()->triggered_at, 5.0);
  // No status yet: running until it is given up, then nothing.
  EXPECT_EQ(store.Literals(8.5, 3.0),
            std::vector<std::string>{"skill(move_to(home,t1_start),running)"});
  store.RecordResent(1, 8.5);
  EXPECT_EQ(store.LatestSkill()->resent_at, 8.5);
  EXPECT_EQ(store.Literals(11.0, 3.0),
            std::vector<std::string>{"skill(move_to(home,t1_start),running)"});
  store.GiveUp(1);
  EXPECT_EQ(store.Literals(11.5, 3.0), std::vector<std::string>{});

  store.UpdateSkillStatus(1, move, SkillState::kRunning, "");
  EXPECT_EQ(store.Literals(5.0, 3.0),
            std::vector<std::string>{"skill(move_to(home,t1_start),running)"});
  store.UpdateSkillStatus(1, move, SkillState::kSuccess, "");
  store.RecordTrigger(2, dive, 6.0);
  store.UpdateSkillStatus(2, dive, SkillState::kFailure, "not at the surface");
  EXPECT_EQ(store.LatestSkill()->reason, "not at the surface");
  EXPECT_EQ(store.Literals(6.0, 3.0),
            (std::vector<std::string>{"skill(dive,failure)",
                                      "succeeded(move_to(home,t1_start))",
                                      "failed(dive)"}));
  // A late status of an older trigger does not make it the latest.
  store.UpdateSkillStatus(1, move, SkillState::kInterrupted, "");
  EXPECT_EQ(store.LatestSkill()->call, dive);
  EXPECT_EQ(store.NextTriggerId(), 3u);
}

// A simulator restarted at t = 0 after an hour: the old readings, stamped
// "in the future", would stay fresh for an hour, and an unanswered trigger
// would stay pending as long.
TEST(ObservationStoreTest, ClockGoingBackDropsTheOldTimeline) {
  ObservationStore store;
  store.UpdateResource("gps", "captured", 3600.0);
  store.UpdateDatum("battery", {80.0}, 3600.0);
  store.RecordTrigger(7, SkillCall{"dive", {}}, 3600.0);
  ASSERT_TRUE(store.HasFresh(5.0, 3.0));
  ASSERT_TRUE(Has(store.Literals(5.0, 3.0), "skill(dive,running)"));
  store.ClockWentBack();
  EXPECT_TRUE(store.LatestSkill()->given_up);
  EXPECT_FALSE(store.HasReceived());
  EXPECT_FALSE(store.HasFresh(5.0, 3.0));
  EXPECT_EQ(store.Literals(5.0, 3.0),
            (std::vector<std::string>{"was(gps,captured)"}));
  EXPECT_EQ(store.NextTriggerId(), 8u);
  store.UpdateResource("gps", "not_captured", 5.0);
  EXPECT_TRUE(Has(store.Literals(5.0, 3.0), "resource(gps,not_captured)"));
}

// The restarted simulator runs nothing: a skill RUNNING in the old
// timeline is no longer taken as running (the node kept "continue" on it
// for ever), while what succeeded stays.
TEST(ObservationStoreTest, ClockGoingBackForgetsTheRunningSkill) {
  ObservationStore store;
  const SkillCall move{"move_to", {"home", "t1_start"}};
  store.RecordTrigger(1, SkillCall{"camera_on", {}}, 3590.0);
  store.UpdateSkillStatus(1, SkillCall{"camera_on", {}}, SkillState::kSuccess,
                          "");
  store.RecordTrigger(2, move, 3600.0);
  store.UpdateSkillStatus(2, move, SkillState::kRunning, "");
  ASSERT_TRUE(Has(store.Literals(3600.0, 3.0),
                  "skill(move_to(home,t1_start),running)"));
  store.ClockWentBack();
  ASSERT_TRUE(store.LatestSkill().has_value());
  EXPECT_FALSE(store.LatestSkill()->state.has_value());
  EXPECT_TRUE(store.LatestSkill()->given_up);
  EXPECT_EQ(store.Literals(1.0, 3.0),
            (std::vector<std::string>{"succeeded(camera_on)"}));
  EXPECT_EQ(store.NextTriggerId(), 3u);
}

// Only the latest 8 triggers are kept: a late status of an older one is
// told apart from one of an id never sent, and both are ignored.
TEST(ObservationStoreTest, KeepsTheLatestTriggersOnly) {
  ObservationStore store;
  for (std::uint64_t id = 1; id <= 20; ++id) {
    store.RecordTrigger(id, SkillCall{"hold", {}}, static_cast<double>(id));
  }
  EXPECT_EQ(store.UpdateSkillStatus(12, SkillCall{"hold", {}},
                                    SkillState::kSuccess, ""),
            StatusUse::kForgotten);
  EXPECT_EQ(store.UpdateSkillStatus(13, SkillCall{"hold", {}},
                                    SkillState::kFailure, ""),
            StatusUse::kStored);
  EXPECT_EQ(store.UpdateSkillStatus(21, SkillCall{"hold", {}},
                                    SkillState::kRunning, ""),
            StatusUse::kNotSent);
  EXPECT_EQ(store.LatestSkill()->id, 20u);
  EXPECT_EQ(store.NextTriggerId(), 22u);
  EXPECT_EQ(store.Literals(20.0, 3.0),
            (std::vector<std::string>{"skill(hold,running)", "failed(hold)"}));
}

// A trigger decided by a cycle that started at 2 s but waited for the
// planner until 20 s: its status timeout counts from 20 s, when it went out.
TEST(ObservationStoreTest, ATriggerCountsFromWhenItWasSent) {
  ObservationStore store;
  store.RecordTrigger(1, SkillCall{"shut_down", {}}, 2.0);
  store.RecordSentAt(1, 20.0);
  EXPECT_EQ(store.LatestSkill()->triggered_at, 20.0);
  EXPECT_FALSE(store.LatestSkill()->resent_at.has_value());
  store.RecordResent(1, 24.0);
  store.RecordSentAt(1, 25.0);
  EXPECT_EQ(store.LatestSkill()->triggered_at, 20.0);
  EXPECT_EQ(*store.LatestSkill()->resent_at, 25.0);
  // Never earlier than recorded, and nothing for an unknown id.
  store.RecordSentAt(1, 3.0);
  EXPECT_EQ(*store.LatestSkill()->resent_at, 25.0);
  store.RecordSentAt(9, 30.0);
  EXPECT_FALSE(store.UpdateSkillStatus(9, SkillCall{"hold", {}},
                                       SkillState::kRunning,
                                       "") == StatusUse::kStored);
}

TEST(ObservationStoreTest, StatusesOfOtherTriggersAreIgnoredButRaiseTheNextId) {
  ObservationStore store;
  EXPECT_EQ(store.UpdateSkillStatus(41, SkillCall{"hold", {}},
                                    SkillState::kRunning, ""),
            StatusUse::kNotSent);
  EXPECT_EQ(store.NextTriggerId(), 42u);
  EXPECT_FALSE(store.LatestSkill().has_value());
  EXPECT_EQ(store.Literals(0.0, 3.0), std::vector<std::string>{});
  store.RecordTrigger(42, SkillCall{"dive", {}}, 1.0);
  EXPECT_EQ(store.UpdateSkillStatus(42, SkillCall{"surface", {}},
                                    SkillState::kSuccess, ""),
            StatusUse::kOtherSkill);
  EXPECT_EQ(store.UpdateSkillStatus(42, SkillCall{"dive", {}},
                                    SkillState::kSuccess, ""),
            StatusUse::kStored);
  EXPECT_EQ(
      store.Literals(1.0, 3.0),
      (std::vector<std::string>{"skill(dive,success)", "succeeded(dive)"}));
}

TEST(ObservationStoreTest, UnknownResourcesAndStatesStayOutOfWObs) {
  ObservationStore store;
  KnownResources known;
  known.states["camera"] = {"off", "on", "failure"};
  known.states["place"] = {"in_transit", KnownResources::kAnyWaypoint};
  known.waypoints = {"home", "t1_start"};
  store.SetKnownResources(known);
  EXPECT_EQ(store.UpdateResource("camera", "on", 1.0), ResourceUse::kStored);
  EXPECT_EQ(store.UpdateResource("place", "home", 1.0), ResourceUse::kStored);
  EXPECT_EQ(store.UpdateResource("sonar", "on", 1.0),
            ResourceUse::kUnknownName);
  EXPECT_EQ(store.UpdateResource("Gps X", "captured", 1.0),
            ResourceUse::kUnknownName);
  EXPECT_EQ(
      store.Literals(1.0, 3.0),
      (std::vector<std::string>{"resource(camera,on)", "resource(place,home)",
                                "was(camera,on)", "was(place,home)"}));
  // A state the contract does not list: the resource counts as unknown.
  EXPECT_EQ(store.UpdateResource("camera", "smoke", 2.0),
            ResourceUse::kUnknownState);
  EXPECT_EQ(store.UpdateResource("place", "atlantis", 2.0),
            ResourceUse::kUnknownState);
  EXPECT_EQ(store.Literals(2.0, 3.0),
            (std::vector<std::string>{"was(camera,on)", "was(place,home)"}));
  EXPECT_EQ(store.UpdateResource("place", "t1_start", 3.0),
            ResourceUse::kStored);
  EXPECT_EQ(
      store.Literals(3.0, 3.0),
      (std::vector<std::string>{"resource(place,t1_start)", "was(camera,on)",
                                "was(place,home)", "was(place,t1_start)"}));
}

TEST(ObservationStoreTest, ResetForgetsAllButTheIds) {
  ObservationStore store;
  store.UpdateResource("camera", "on", 1.0);
  store.UpdateDatum("battery", {80.0}, 1.0);
  store.RecordTrigger(5, SkillCall{"dive", {}}, 1.0);
  store.UpdateSkillStatus(5, SkillCall{"dive", {}}, SkillState::kSuccess, "");
  store.Reset();
  EXPECT_FALSE(store.HasReceived());
  EXPECT_FALSE(store.LatestSkill().has_value());
  EXPECT_EQ(store.Literals(1.0, 3.0), std::vector<std::string>{});
  EXPECT_EQ(store.NextTriggerId(), 6u);
}

}  // namespace
}  // namespace nmr_deliberation::decision
