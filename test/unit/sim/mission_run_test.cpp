// Whole two-transect runs driven by a scripted sequence of triggers: the
// nominal mission, and the paper's run in which the USBL is lost during the
// second transect.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "nmr_deliberation/sim/scenario.h"
#include "sim_test_util.h"

namespace nmr_deliberation::sim {
namespace {

using testing::Driver;
using testing::MakeSim;
using testing::State;

struct Step {
  std::string name;
  std::vector<std::string> args;
};

const std::vector<Step> kNominalScript = {
    {"move_to", {"home", "t1_start"}},
    {"dive", {}},
    {"camera_on", {}},
    {"do_transect", {"t1_start", "t1_end"}},
    {"move_to", {"t1_end", "t2_start"}},
    {"do_transect", {"t2_start", "t2_end"}},
    {"camera_off", {}},
    {"go_home", {}},
};

Scenario LoadShipped(const std::string& name) {
  auto scenario = LoadScenario(std::string(NMR_SOURCE_DIR) +
                               "/config/scenarios/" + name + ".yaml");
  EXPECT_TRUE(scenario.ok()) << scenario.error().message;
  return scenario.ok() ? *scenario : Scenario{};
}

AuvSimulator MakeShipped(const std::string& scenario) {
  const std::string config = std::string(NMR_SOURCE_DIR) + "/config";
  auto mission = LoadMission(config + "/missions/two_transects.yaml");
  auto vehicle = LoadVehicleConfig(config + "/auv_sim.yaml");
  EXPECT_TRUE(mission.ok() && vehicle.ok());
  auto sim = AuvSimulator::Create(*mission, *vehicle, LoadShipped(scenario));
  EXPECT_TRUE(sim.ok()) << sim.error().message;
  return std::move(sim).value();
}

TEST(MissionRunTest, NominalTwoTransects) {
  AuvSimulator sim = MakeShipped("nominal");
  Driver driver(&sim);
  for (const Step& step : kNominalScript) {
    const auto done = driver.Run(step.name, step.args);
    ASSERT_EQ(done.status, SkillStatus::kSuccess)
        << SkillTerm(done.call) << ": " << done.reason;
    EXPECT_EQ(State(sim, ResourceId::kLocalization), "precise");
  }
  EXPECT_EQ(State(sim, ResourceId::kPlace), "home");
  EXPECT_EQ(State(sim, ResourceId::kVerticalMode), "surface");
  EXPECT_EQ(State(sim, ResourceId::kCamera), "off");
  // Durations: 42.2 + 10 + 1 + 60 + 48.1 + 60 + 1 + (10 + 85.5) s.
  EXPECT_NEAR(sim.time(), 317.8, 0.5);
  EXPECT_GT(sim.battery(), 70.0);
  EXPECT_LT(sim.battery(), 85.0);
  // Every skill went RUNNING then SUCCESS, in order.
  ASSERT_EQ(driver.events().size(), 2 * kNominalScript.size());
  for (std::size_t i = 0; i < kNominalScript.size(); ++i) {
    EXPECT_EQ(driver.events()[2 * i].status, SkillStatus::kRunning);
    EXPECT_EQ(driver.events()[2 * i + 1].status, SkillStatus::kSuccess);
    EXPECT_EQ(driver.events()[2 * i].call.name, kNominalScript[i].name);
  }
}

TEST(MissionRunTest, PaperRunLosesPrecisionDuringTheSecondTransect) {
  AuvSimulator sim = MakeShipped("paper_run");
  Driver driver(&sim);
  for (std::size_t i = 0; i < 5; ++i) {
    ASSERT_EQ(driver.Run(kNominalScript[i].name, kNominalScript[i].args).status,
              SkillStatus::kSuccess);
  }
  const double start = sim.time();
  const auto transect = driver.Trigger("do_transect", {"t2_start", "t2_end"});
  // As a 1 s decision period would: watch the localisation every second.
  double imprecise_at = -1.0;
  while (imprecise_at < 0.0 && sim.time() < start + 70.0) {
    driver.Advance(1.0);
    if (State(sim, ResourceId::kLocalization) == "imprecise") {
      imprecise_at = sim.time() - start;
    }
  }
  // USBL lost at +5 s; from 3 m at 0.3 m/s the error reaches 10 m at +28.3 s.
  EXPECT_NEAR(imprecise_at, 29.0, 1e-6);
  EXPECT_EQ(driver.Latest(transect).status, SkillStatus::kRunning);
  EXPECT_EQ(State(sim, ResourceId::kPlace), "in_transit");
  // The decision layer cancels the transect and sends the vehicle home.
  const auto home = driver.Run("go_home");
  EXPECT_EQ(driver.Latest(transect).status, SkillStatus::kInterrupted);
  EXPECT_EQ(home.status, SkillStatus::kSuccess);
  EXPECT_EQ(State(sim, ResourceId::kPlace), "home");
  EXPECT_EQ(State(sim, ResourceId::kLocalization), "precise");
}

TEST(MissionRunTest, RunsAreDeterministic) {
  auto run = [] {
    AuvSimulator sim = MakeShipped("paper_run");
    Driver driver(&sim);
    for (const Step& step : kNominalScript) {
      driver.Run(step.name, step.args);
    }
    std::vector<std::string> trace;
    for (const SkillStatusEvent& event : driver.events()) {
      trace.push_back(SkillTerm(event.call) + " " +
                      std::string(SkillStatusName(event.status)) + " " +
                      std::to_string(event.time) + " " + event.reason);
    }
    trace.push_back(std::to_string(sim.battery()));
    trace.push_back(std::to_string(sim.localization_precision()));
    return trace;
  };
  EXPECT_EQ(run(), run());
}

TEST(MissionRunTest, BatteryLowDropsAtTheEndOfTheFirstTransect) {
  AuvSimulator sim = MakeShipped("battery_low");
  Driver driver(&sim);
  for (std::size_t i = 0; i < 4; ++i) {
    ASSERT_EQ(driver.Run(kNominalScript[i].name, kNominalScript[i].args).status,
              SkillStatus::kSuccess);
  }
  EXPECT_LT(sim.battery(), 8.0);
  EXPECT_GT(sim.battery(), 7.9);
}

TEST(MissionRunTest, NeverGeoreferencedCapturesNeitherGpsNorUsbl) {
  AuvSimulator sim = MakeShipped("never_georeferenced");
  Driver driver(&sim);
  bool gps = false;
  bool usbl = false;
  for (double t = 0.0; t < 60.0; t += 1.0) {
    driver.Advance(1.0);
    gps = gps || State(sim, ResourceId::kGps) == "captured";
    usbl = usbl || State(sim, ResourceId::kUsbl) == "captured";
  }
  EXPECT_FALSE(gps);
  EXPECT_FALSE(usbl);
  EXPECT_EQ(State(sim, ResourceId::kLocalization), "imprecise");
  EXPECT_EQ(State(sim, ResourceId::kPlace), "home");
}

}  // namespace
}  // namespace nmr_deliberation::sim
