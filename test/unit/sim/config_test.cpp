// Vehicle and scenario files (the mission file: test/unit/contract/
// mission_test.cpp): errors name the file, the line and the field; every
// shipped file loads.
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "nmr_deliberation/sim/auv_simulator.h"
#include "nmr_deliberation/sim/mission.h"
#include "nmr_deliberation/sim/scenario.h"
#include "nmr_deliberation/sim/vehicle_config.h"

namespace nmr_deliberation::sim {
namespace {

namespace fs = std::filesystem;

const fs::path kConfig = fs::path(NMR_SOURCE_DIR) / "config";

constexpr const char* kMission = R"(name: small
waypoints:
  home: [0, 0, 0]
  boat: [10, 0, 0]
  a: [20, 0, 0]
  b: [20, 30, 0]
transects:
  - [a, b]
)";

std::string ErrorOf(const Expected<Scenario>& result) {
  return result.ok() ? "" : result.error().message;
}

TEST(MissionFileTest, ParsesWaypointsAndTransects) {
  auto mission = ParseMission(kMission, "small.yaml");
  ASSERT_TRUE(mission.ok()) << mission.error().message;
  EXPECT_EQ(mission->name, "small");
  ASSERT_EQ(mission->waypoints.size(), 4u);
  EXPECT_EQ(mission->waypoints[3].name, "b");
  EXPECT_DOUBLE_EQ(mission->waypoints[3].position.y(), 30.0);
  EXPECT_TRUE(mission->IsTransect("a", "b"));
  EXPECT_FALSE(mission->IsTransect("b", "a"));
  auto unknown_key =
      ParseMission(std::string(kMission) + "speed: 3\n", "m.yaml");
  ASSERT_FALSE(unknown_key.ok());
  EXPECT_NE(unknown_key.error().message.find("m.yaml:9: speed: unknown key"),
            std::string::npos);
}

TEST(VehicleFileTest, EveryParameterIsRequiredAndChecked) {
  auto shipped = LoadVehicleConfig((kConfig / "auv_sim.yaml").string());
  ASSERT_TRUE(shipped.ok()) << shipped.error().message;
  EXPECT_DOUBLE_EQ(shipped->cruise_speed, 1.5);
  EXPECT_DOUBLE_EQ(shipped->localization_threshold, 10.0);

  auto missing = ParseVehicleConfig("cruise_speed: 1.5\n", "v.yaml");
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().message,
            "v.yaml:1: transect_speed: missing vehicle parameter");

  auto unknown = ParseVehicleConfig("cruise_sped: 1.5\n", "v.yaml");
  ASSERT_FALSE(unknown.ok());
  EXPECT_EQ(unknown.error().message,
            "v.yaml:1: cruise_sped: unknown vehicle parameter");
}

TEST(VehicleFileTest, RejectsNonPositiveAndNonNumericValues) {
  std::ifstream in((kConfig / "auv_sim.yaml").string());
  std::string text((std::istreambuf_iterator<char>(in)),
                   std::istreambuf_iterator<char>());
  const std::string key = "dive_rate: 0.5";
  const auto at = text.find(key);
  ASSERT_NE(at, std::string::npos);
  std::string zero = text;
  zero.replace(at, key.size(), "dive_rate: 0");
  auto bad = ParseVehicleConfig(zero, "v.yaml");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("dive_rate: must be positive"),
            std::string::npos);
  std::string word = text;
  word.replace(at, key.size(), "dive_rate: fast");
  auto not_number = ParseVehicleConfig(word, "v.yaml");
  ASSERT_FALSE(not_number.ok());
  EXPECT_NE(not_number.error().message.find(
                "dive_rate: expected a number, got 'fast'"),
            std::string::npos);
}

TEST(ScenarioFileTest, ParsesTimedAndTriggeredFaults) {
  auto scenario = ParseScenario(R"yaml(description: two faults
initial: {battery: 60, place: boat, vertical_mode: underwater}
faults:
  - {at: 12.5, fault: sensor_failure, sensor: leak_sensor}
  - when_skill_starts: "do_transect(a, b)"
    after: 3
    fault: localization_drift
    rate: 0.5
    duration: 20
)yaml",
                                "s.yaml");
  ASSERT_TRUE(scenario.ok()) << scenario.error().message;
  EXPECT_EQ(scenario->initial.battery, 60.0);
  EXPECT_EQ(scenario->initial.place, "boat");
  EXPECT_EQ(scenario->initial.vertical_mode, VerticalMode::kUnderwater);
  ASSERT_EQ(scenario->faults.size(), 2u);
  EXPECT_EQ(scenario->faults[0].kind, FaultKind::kSensorFailure);
  EXPECT_EQ(scenario->faults[0].at, 12.5);
  EXPECT_EQ(scenario->faults[0].sensor, ResourceId::kLeakSensor);
  EXPECT_EQ(scenario->faults[1].kind, FaultKind::kLocalizationDrift);
  EXPECT_EQ(scenario->faults[1].when_skill_starts, "do_transect(a,b)");
  EXPECT_EQ(scenario->faults[1].after, 3.0);
  EXPECT_EQ(scenario->faults[1].rate, 0.5);
  EXPECT_EQ(scenario->faults[1].duration, 20.0);
  EXPECT_EQ(scenario->faults[1].line, 5);
}

TEST(ScenarioFileTest, ErrorsNameFileLineAndField) {
  EXPECT_EQ(ErrorOf(ParseScenario(
                "faults:\n  - {at: 1, fault: sensor_failure, sensor: sonar}\n",
                "s.yaml")),
            "s.yaml:2: faults[0].sensor: unknown sensor 'sonar' (expected "
            "temperature_sensor, pressure_sensor or leak_sensor)");
  EXPECT_EQ(
      ErrorOf(ParseScenario("faults:\n  - {at: 1, fault: meteor}\n", "s.yaml"))
          .rfind("s.yaml:2: faults[0].fault: unknown fault 'meteor'", 0),
      0u);
  EXPECT_EQ(
      ErrorOf(ParseScenario("faults:\n  - {fault: usbl_loss}\n", "s.yaml")),
      "s.yaml:2: faults[0]: give exactly one of 'at' (sim time, s) and "
      "'when_skill_starts' (a skill term)");
  EXPECT_EQ(ErrorOf(ParseScenario("faults:\n  - {at: 5, fault: silence}\n",
                                  "s.yaml")),
            "s.yaml:2: faults[0].duration: a silence fault needs a duration "
            "(s)");
  EXPECT_EQ(ErrorOf(ParseScenario("faults:\n  - {at: 5, fault: status_loss}\n",
                                  "s.yaml")),
            "s.yaml:2: faults[0].duration: a status_loss fault needs a "
            "duration (s)");
  EXPECT_EQ(
      ErrorOf(ParseScenario(
          "faults:\n  - {at: 5, fault: battery_drop, to: 120}\n", "s.yaml")),
      "s.yaml:2: faults[0].to: a percentage in [0, 100]");
  EXPECT_EQ(
      ErrorOf(ParseScenario(
          "faults:\n  - {at: 5, fault: water_ingress, sensor: x}\n", "s.yaml")),
      "s.yaml:2: faults[0].sensor: not a field of a water_ingress fault");
  EXPECT_EQ(ErrorOf(ParseScenario("faults:\n  - {at: -1, fault: usbl_loss}\n",
                                  "s.yaml")),
            "s.yaml:2: faults[0].at: must not be negative");
  EXPECT_EQ(ErrorOf(ParseScenario("faults:\n  - {at: 1, fault: "
                                  "localization_drift}\n",
                                  "s.yaml")),
            "s.yaml:2: faults[0].rate: missing number");
  EXPECT_EQ(
      ErrorOf(ParseScenario("initial: {vertical_mode: diving}\n", "s.yaml")),
      "s.yaml:1: initial.vertical_mode: expected surface or underwater, "
      "got 'diving'");
  EXPECT_EQ(ErrorOf(ParseScenario("initial: {speed: 3}\n", "s.yaml"))
                .rfind("s.yaml:1: initial.speed: unknown key", 0),
            0u);
  EXPECT_EQ(ErrorOf(LoadScenario("/nonexistent/s.yaml")),
            "/nonexistent/s.yaml: cannot open file");
}

TEST(ScenarioFileTest, SimulatorRejectsWhatTheMissionCannotHold) {
  auto mission = ParseMission(kMission, "small.yaml");
  ASSERT_TRUE(mission.ok());
  auto place = ParseScenario("initial: {place: reef}\n", "s.yaml");
  ASSERT_TRUE(place.ok());
  auto sim = AuvSimulator::Create(*mission, VehicleConfig{}, *place);
  ASSERT_FALSE(sim.ok());
  EXPECT_EQ(sim.error().message,
            "s.yaml: initial.place: 'reef' is not a waypoint of mission small");

  auto skill = ParseScenario(
      "faults:\n  - {when_skill_starts: fly, fault: usbl_loss}\n", "s.yaml");
  ASSERT_TRUE(skill.ok());
  auto sim2 = AuvSimulator::Create(*mission, VehicleConfig{}, *skill);
  ASSERT_FALSE(sim2.ok());
  EXPECT_EQ(sim2.error().message,
            "s.yaml:2: faults[0].when_skill_starts: unknown skill 'fly'");

  auto close = ParseMission(
      "name: close\nwaypoints:\n  home: [0, 0, 0]\n  boat: [1.5, 0, 0]\n",
      "c.yaml");
  ASSERT_TRUE(close.ok());
  auto sim3 = AuvSimulator::Create(*close, VehicleConfig{}, Scenario{});
  ASSERT_FALSE(sim3.ok());
  EXPECT_NE(sim3.error().message.find("waypoints home and boat are 1.5 m"),
            std::string::npos);
}

std::vector<fs::path> YamlFilesIn(const fs::path& folder) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(folder)) {
    if (entry.path().extension() == ".yaml") {
      files.push_back(entry.path());
    }
  }
  return files;
}

TEST(ShippedConfigTest, EveryMissionScenarioAndVehicleFileLoads) {
  auto vehicle = LoadVehicleConfig((kConfig / "auv_sim.yaml").string());
  ASSERT_TRUE(vehicle.ok()) << vehicle.error().message;
  const auto missions = YamlFilesIn(kConfig / "missions");
  ASSERT_FALSE(missions.empty());
  for (const fs::path& path : missions) {
    auto mission = LoadMission(path.string());
    ASSERT_TRUE(mission.ok()) << mission.error().message;
    auto sim = AuvSimulator::Create(*mission, *vehicle, Scenario{});
    EXPECT_TRUE(sim.ok()) << path << ": " << sim.error().message;
  }
  auto two_transects =
      LoadMission((kConfig / "missions" / "two_transects.yaml").string());
  ASSERT_TRUE(two_transects.ok());
  const auto scenarios = YamlFilesIn(kConfig / "scenarios");
  for (const char* required :
       {"paper_run", "nominal", "water_ingress", "temperature_sensor_failure",
        "pressure_sensor_failure", "battery_low", "never_georeferenced",
        "skill_layer_silent", "camera_failure", "status_loss"}) {
    EXPECT_TRUE(
        fs::exists(kConfig / "scenarios" / (std::string(required) + ".yaml")))
        << required;
  }
  for (const fs::path& path : scenarios) {
    auto scenario = LoadScenario(path.string());
    ASSERT_TRUE(scenario.ok()) << scenario.error().message;
    EXPECT_FALSE(scenario->description.empty()) << path;
    auto sim = AuvSimulator::Create(*two_transects, *vehicle, *scenario);
    EXPECT_TRUE(sim.ok()) << path << ": " << sim.error().message;
  }
}

}  // namespace
}  // namespace nmr_deliberation::sim
