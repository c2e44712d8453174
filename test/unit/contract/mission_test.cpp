// The mission file, one parser for the simulator and the decision layer:
// objects and facts, every shipped mission, and errors that name the file,
// the line and the field.
#include "nmr_deliberation/contract/mission.h"

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace nmr_deliberation::contract {
namespace {

const std::string kSmall = R"(name: small
waypoints:
  home: [0, 0, 0]
  a: [3.0, 4.0, 0.0]
  b: [3.0, 4.0, 12.0]
  boat: [10, 0, 0]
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
  EXPECT_EQ(mission->Objects(),
            (std::vector<std::string>{"home", "a", "b", "boat"}));
  EXPECT_EQ(mission->Facts(),
            (std::vector<std::string>{
                "waypoint(home)", "waypoint(a)", "waypoint(b)",
                "waypoint(boat)", "transect(a,b)",
                "waypoint_at(home,0.0,0.0,0.0)", "waypoint_at(a,3.0,4.0,0.0)",
                "waypoint_at(b,3.0,4.0,12.0)",
                "waypoint_at(boat,10.0,0.0,0.0)"}));
}

TEST(MissionTest, FindsWaypointsAndTransects) {
  auto mission = ParseMission(kSmall, "m.yaml");
  ASSERT_TRUE(mission.ok()) << mission.error().message;
  EXPECT_EQ(mission->FindWaypoint("boat"), &mission->waypoints[3]);
  EXPECT_EQ(mission->FindWaypoint("reef"), nullptr);
  EXPECT_DOUBLE_EQ(mission->waypoints[2].position.z(), 12.0);
  EXPECT_TRUE(mission->IsTransect("a", "b"));
  EXPECT_FALSE(mission->IsTransect("b", "a"));
}

TEST(MissionTest, CoordinatesRoundToOneDecimal) {
  auto mission = ParseMission(
      "name: r\nwaypoints:\n  home: [0, 0, 0]\n  boat: [5, 0, 0]\n"
      "  q: [1.44, -2.06, 0.5]\n",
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
  EXPECT_EQ(paper->transects[1], (Transect{"t2_start", "t2_end"}));
}

TEST(MissionTest, ErrorsNameFileLineAndField) {
  Error e = ErrorOf("name: x\nwaypoints:\n  home: [0, 0]\n");
  EXPECT_EQ(e.message,
            "m.yaml:3: waypoints.home: expected [x, y, z], three numbers in "
            "metres");
  e = ErrorOf("name: m\nwaypoints:\n  home: [0, 0, 0]\n  boat: [1, 2]\n");
  EXPECT_EQ(e.message,
            "m.yaml:4: waypoints.boat: expected [x, y, z], three numbers in "
            "metres");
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
  e = ErrorOf(
      "name: m\nwaypoints:\n  home: [0, 0, 0]\n  boat: [9, 0, 0]\n"
      "transects:\n  - [home, reef]\n");
  EXPECT_EQ(e.message, "m.yaml:6: transects[0]: 'reef' is not a waypoint");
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
            "m.yaml:4: speed: unknown key (expected one of: name, waypoints, "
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

// The rules the simulator alone used to check hold for every reader.
TEST(MissionTest, HomeBoatAndADepthAreRequired) {
  Error e = ErrorOf("name: m\nwaypoints:\n  home: [0, 0, 0]\n");
  EXPECT_EQ(e.message, "m.yaml:3: waypoints: missing the 'boat' waypoint");
  e = ErrorOf("name: m\nwaypoints:\n  boat: [0, 0, 0]\n  a: [1, 0, 0]\n");
  EXPECT_EQ(e.message, "m.yaml:3: waypoints: missing the 'home' waypoint");
  e = ErrorOf(
      "name: m\nwaypoints:\n  home: [0, 0, 0]\n  boat: [5, 0, -1.5]\n");
  EXPECT_EQ(e.message,
            "m.yaml:4: waypoints.boat[2]: z is a depth and cannot be negative");
  e = ErrorOf(
      "name: m\nwaypoints:\n  home: [0, 0, 0]\n  boat: [5, 0, 0]\n"
      "  home: [1, 0, 0]\n");
  EXPECT_NE(e.message.find("waypoints.home: "), std::string::npos)
      << e.message;
}

}  // namespace
}  // namespace nmr_deliberation::contract
