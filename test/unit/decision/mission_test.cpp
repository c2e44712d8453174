// A trace's mission facts give the mission back (the mission file's
// parser: test/unit/contract/mission_test.cpp).
#include "nmr_deliberation/decision/mission.h"

#include <gtest/gtest.h>

namespace nmr_deliberation::decision {
namespace {

TEST(MissionTest, FromItsFactsTheSameMissionComesBack) {
  auto mission =
      LoadMission(NMR_SOURCE_DIR "/config/missions/two_transects.yaml");
  ASSERT_TRUE(mission.ok()) << mission.error().message;
  std::vector<std::string> w_obs = {"resource(gps,captured)"};
  for (const auto& fact : mission->Facts()) w_obs.push_back(fact);
  w_obs.push_back("was(gps,captured)");
  auto back = MissionFromFacts(w_obs);
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(back->Objects(), mission->Objects());
  EXPECT_EQ(back->transects, mission->transects);
  EXPECT_EQ(back->Facts(), mission->Facts());
}

TEST(MissionTest, FactsOfNoMissionAreNamed) {
  auto unknown = MissionFromFacts({"waypoint(a)", "waypoint_at(a,0.0,0.0,0.0)",
                                   "waypoint_at(b,1.0,0.0,0.0)"});
  ASSERT_FALSE(unknown.ok());
  EXPECT_EQ(unknown.error().message,
            "mission fact waypoint_at(b,1.0,0.0,0.0): no such waypoint");
  auto unplaced = MissionFromFacts({"waypoint(a)"});
  ASSERT_FALSE(unplaced.ok());
  EXPECT_EQ(unplaced.error().message,
            "mission fact waypoint(a): no waypoint_at");
  auto reordered =
      MissionFromFacts({"waypoint_at(a,0.0,0.0,0.0)", "waypoint(a)"});
  ASSERT_FALSE(reordered.ok());
}

}  // namespace
}  // namespace nmr_deliberation::decision
