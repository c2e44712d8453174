#include "nmr_deliberation/decision/mission.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

namespace nmr_deliberation::decision {
namespace {

const std::string kSmall = R"(name: small
waypoints:
  home: [0, 0, 0]
  a: [3.0, 4.0, 0.0]
  b: [3.0, 4.0, 12.0]
transects:
  - [a, b]
)";

Error ErrorOf(const std::string& yaml) {
  auto mission = ParseMission(yaml, "m.yaml");
  EXPECT_FALSE(mission.ok());
  return mission.ok() ? Error{ErrorCode::kInternal, ""} : mission.error();
}

TEST(MissionTest, ObjectsAndFacts) {
  auto mission = ParseMission(kSmall, "m.yaml");
  ASSERT_TRUE(mission.ok()) << mission.error().message;
  EXPECT_EQ(mission->name, "small");
  EXPECT_EQ(mission->Objects(), (std::vector<std::string>{"home", "a", "b"}));
  EXPECT_EQ(mission->Facts(),
            (std::vector<std::string>{
                "waypoint(home)", "waypoint(a)", "waypoint(b)", "transect(a,b)",
                "waypoint_at(home,0.0,0.0,0.0)", "waypoint_at(a,3.0,4.0,0.0)",
                "waypoint_at(b,3.0,4.0,12.0)"}));
}

TEST(MissionTest, CoordinatesRoundToOneDecimal) {
  auto mission = ParseMission(
      "name: r\nwaypoints:\n  p: [0, 0, 0]\n  q: [1.44, -2.06, 0.5]\n",
      "r.yaml");
  ASSERT_TRUE(mission.ok()) << mission.error().message;
  EXPECT_TRUE(mission->transects.empty());
  const auto facts = mission->Facts();
  EXPECT_NE(
      std::find(facts.begin(), facts.end(), "waypoint_at(q,1.4,-2.1,0.5)"),
      facts.end());
}

TEST(MissionTest, EveryShippedMissionLoads) {
  const std::filesystem::path dir =
      std::filesystem::path(NMR_SOURCE_DIR) / "config" / "missions";
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".yaml") continue;
    auto mission = LoadMission(entry.path().string());
    EXPECT_TRUE(mission.ok()) << mission.error().message;
    ++count;
  }
  EXPECT_GE(count, 1);
  auto paper = LoadMission((dir / "two_transects.yaml").string());
  ASSERT_TRUE(paper.ok());
  EXPECT_EQ(paper->transects.size(), 2u);
  EXPECT_EQ(paper->transects[1],
            (std::pair<std::string, std::string>{"t2_start", "t2_end"}));
}

TEST(MissionTest, ErrorsNameFileLineAndField) {
  Error e = ErrorOf("name: x\nwaypoints:\n  home: [0, 0]\n");
  EXPECT_EQ(e.message,
            "m.yaml:3: waypoints.home: expected [x, y, z] in metres");
  e = ErrorOf("name: x\nwaypoints:\n  home: [0, zero, 0]\n");
  EXPECT_NE(e.message.find("waypoints.home[1]: expected a number"),
            std::string::npos)
      << e.message;
  e = ErrorOf("name: x\nwaypoints:\n  Home: [0, 0, 0]\n");
  EXPECT_NE(e.message.find("waypoints.Home: a waypoint name must match"),
            std::string::npos)
      << e.message;
  e = ErrorOf("name: x\nwaypoints:\n  a: [0, 0, 0]\ntransects:\n  - [a, c]\n");
  EXPECT_EQ(e.message, "m.yaml:5: transects[0]: 'c' is not a waypoint");
  e = ErrorOf("name: x\nwaypoints:\n  a: [0, 0, 0]\ntransects:\n  - [a, a]\n");
  EXPECT_NE(e.message.find("transects[0]: start and end are the same"),
            std::string::npos);
  e = ErrorOf("name: x\nwaypoints: {}\n");
  EXPECT_NE(e.message.find("waypoints: expected a non-empty map"),
            std::string::npos);
  e = ErrorOf("waypoints:\n  a: [0, 0, 0]\n");
  EXPECT_NE(e.message.find("name: missing"), std::string::npos);
  e = ErrorOf("name: x\nwaypoints:\n  a: [0, 0, 0]\nspeed: 3\n");
  EXPECT_EQ(e.message,
            "m.yaml:4: speed: unknown field (expected name, waypoints, "
            "transects)");
  e = ErrorOf("name: x\nwaypoints: [unclosed\n");
  EXPECT_EQ(e.code, ErrorCode::kSyntax);
  EXPECT_EQ(e.message.rfind("m.yaml:", 0), 0u) << e.message;

  auto missing = LoadMission("/nonexistent/mission.yaml");
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().code, ErrorCode::kIo);
  EXPECT_NE(missing.error().message.find("/nonexistent/mission.yaml"),
            std::string::npos);
}

TEST(MissionTest, FromItsFactsTheSameMissionComesBack) {
  auto mission = ParseMission(kSmall, "m.yaml");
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
