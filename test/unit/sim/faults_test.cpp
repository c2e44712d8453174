// Every fault kind of the scenario files, timed or triggered by a skill.
#include <gtest/gtest.h>

#include "sim_test_util.h"

namespace nmr_deliberation::sim {
namespace {

using testing::Driver;
using testing::kFailure;
using testing::kSuccess;
using testing::MakeSim;
using testing::ReachFirstTransect;
using testing::State;

TEST(FaultsTest, UsblLossForADuration) {
  AuvSimulator sim = MakeSim(
      "initial: {vertical_mode: underwater}\n"
      "faults:\n  - {at: 10, fault: usbl_loss, duration: 5}\n");
  Driver driver(&sim);
  EXPECT_EQ(State(sim, ResourceId::kUsbl), "captured");
  driver.Advance(10.0);
  EXPECT_EQ(State(sim, ResourceId::kUsbl), "not_captured");
  driver.Advance(4.9);
  EXPECT_EQ(State(sim, ResourceId::kUsbl), "not_captured");
  // A fault due at t acts in the step that ends at t: 50 steps of 0.1 s.
  EXPECT_NEAR(sim.localization_precision(), 3.0 + 0.3 * 5.0, 1e-6);
  driver.Advance(0.1);
  EXPECT_EQ(State(sim, ResourceId::kUsbl), "captured");
  EXPECT_DOUBLE_EQ(sim.localization_precision(), 3.0);
  const auto faults = sim.TakeFaultEvents();
  ASSERT_EQ(faults.size(), 1u);
  EXPECT_DOUBLE_EQ(faults[0].time, 10.0);
  EXPECT_EQ(faults[0].description, "usbl_loss for 5 s");
  EXPECT_TRUE(sim.TakeFaultEvents().empty());
}

TEST(FaultsTest, GpsFailureKeepsTheGpsUncaptured) {
  AuvSimulator sim =
      MakeSim("faults:\n  - {at: 0, fault: gps_failure, duration: 20}\n");
  Driver driver(&sim);
  EXPECT_EQ(State(sim, ResourceId::kGps), "not_captured");
  EXPECT_EQ(State(sim, ResourceId::kLocalization), "imprecise");
  EXPECT_DOUBLE_EQ(sim.localization_precision(), 50.0);
  driver.Advance(19.9);
  EXPECT_EQ(State(sim, ResourceId::kGps), "not_captured");
  driver.Advance(0.1);
  EXPECT_EQ(State(sim, ResourceId::kGps), "captured");
  EXPECT_EQ(State(sim, ResourceId::kLocalization), "precise");
}

TEST(FaultsTest, LocalizationDriftGrowsDespiteTheUsbl) {
  AuvSimulator sim = MakeSim(
      "initial: {vertical_mode: underwater}\n"
      "faults:\n  - {at: 5, fault: localization_drift, rate: 1.0}\n");
  Driver driver(&sim);
  driver.Advance(5.0);
  EXPECT_EQ(State(sim, ResourceId::kUsbl), "captured");
  driver.Advance(6.0);
  EXPECT_NEAR(sim.localization_precision(), 3.0 + 6.1, 1e-6);
  EXPECT_EQ(State(sim, ResourceId::kLocalization), "precise");
  driver.Advance(1.0);
  EXPECT_EQ(State(sim, ResourceId::kLocalization), "imprecise");
  // A GPS fix at the surface still bounds the error.
  EXPECT_EQ(driver.Run("surface").status, kSuccess);
  EXPECT_DOUBLE_EQ(sim.localization_precision(), 1.0);
}

TEST(FaultsTest, EachSafetySensorFailsByName) {
  for (ResourceId sensor :
       {ResourceId::kTemperatureSensor, ResourceId::kPressureSensor,
        ResourceId::kLeakSensor}) {
    const std::string name(ResourceName(sensor));
    AuvSimulator sim = MakeSim(
        "faults:\n  - {at: 3, fault: sensor_failure, "
        "sensor: " +
        name + "}\n");
    Driver driver(&sim);
    driver.Advance(2.9);
    EXPECT_EQ(State(sim, sensor), "ok") << name;
    driver.Advance(0.1);
    EXPECT_EQ(State(sim, sensor), "failure") << name;
    const auto faults = sim.TakeFaultEvents();
    ASSERT_EQ(faults.size(), 1u);
    EXPECT_EQ(faults[0].description, "sensor_failure " + name);
    for (ResourceId other :
         {ResourceId::kTemperatureSensor, ResourceId::kPressureSensor,
          ResourceId::kLeakSensor}) {
      if (other != sensor) {
        EXPECT_EQ(State(sim, other), "ok") << name;
      }
    }
  }
}

TEST(FaultsTest, WaterIngressIsDetectedOnlyByAWorkingLeakSensor) {
  AuvSimulator detected =
      MakeSim("faults:\n  - {at: 2, fault: water_ingress}\n");
  Driver driver(&detected);
  driver.Advance(1.9);
  EXPECT_EQ(State(detected, ResourceId::kWaterIngress), "dry");
  driver.Advance(0.1);
  EXPECT_EQ(State(detected, ResourceId::kWaterIngress), "detected");

  AuvSimulator blind = MakeSim(
      "faults:\n  - {at: 1, fault: sensor_failure, sensor: leak_sensor}\n"
      "  - {at: 2, fault: water_ingress}\n");
  Driver blind_driver(&blind);
  blind_driver.Advance(5.0);
  EXPECT_EQ(State(blind, ResourceId::kWaterIngress), "dry");
  EXPECT_EQ(State(blind, ResourceId::kLeakSensor), "failure");
}

TEST(FaultsTest, BatteryDropAndAnEmptyBatteryStopsTheMotors) {
  AuvSimulator sim =
      MakeSim("faults:\n  - {at: 4, fault: battery_drop, to: 0.5}\n");
  Driver driver(&sim);
  const auto move = driver.Trigger("move_to", {"home", "t2_end"});
  driver.Advance(4.0);
  // 6 m of travel, then the drop.
  EXPECT_NEAR(sim.battery(), 0.5 - 0.05 * 0.15, 1e-9);
  EXPECT_EQ(State(sim, ResourceId::kMotors), "running");
  // 0.5 % lasts 10 m.
  const auto done = driver.RunUntilDone(move);
  EXPECT_EQ(done.status, kFailure);
  EXPECT_EQ(done.reason, "move_to(home,t2_end): motors failed");
  EXPECT_DOUBLE_EQ(sim.battery(), 0.0);
  EXPECT_EQ(State(sim, ResourceId::kMotors), "failure");
  EXPECT_NEAR(done.time, 4.0 + 10.0 / 1.5, 0.11);
}

TEST(FaultsTest, SkillFailureFailsTheNextExecutionOnly) {
  AuvSimulator sim = MakeSim(
      "faults:\n  - {at: 1, fault: skill_failure, "
      "skill: dive}\n");
  Driver driver(&sim);
  driver.Advance(1.0);
  const auto first = driver.Run("dive");
  EXPECT_EQ(first.status, kFailure);
  EXPECT_EQ(first.reason, "dive: failed (injected skill_failure fault)");
  EXPECT_EQ(driver.Run("dive").status, kSuccess);
}

TEST(FaultsTest, SkillFailureByTermFailsARunningSkill) {
  AuvSimulator sim = MakeSim(
      "faults:\n  - when_skill_starts: \"move_to(home,t1_start)\"\n"
      "    after: 7\n    fault: skill_failure\n"
      "    skill: \"move_to(home, t1_start)\"\n");
  Driver driver(&sim);
  const auto move = driver.Run("move_to", {"home", "t1_start"});
  EXPECT_EQ(move.status, kFailure);
  EXPECT_NEAR(move.time, 7.0, 0.11);
  EXPECT_EQ(State(sim, ResourceId::kPlace), "in_transit");
}

TEST(FaultsTest, CameraFailureDuringATransectFailsIt) {
  AuvSimulator sim = MakeSim(
      "faults:\n  - when_skill_starts: do_transect(t1_start,t1_end)\n"
      "    after: 10\n    fault: camera_failure\n");
  Driver driver(&sim);
  ReachFirstTransect(driver);
  const double start = sim.time();
  const auto transect = driver.Run("do_transect", {"t1_start", "t1_end"});
  EXPECT_EQ(transect.status, kFailure);
  EXPECT_EQ(transect.reason,
            "do_transect(t1_start,t1_end): camera is failure, the transect "
            "cannot be filmed");
  EXPECT_NEAR(transect.time - start, 10.0, 0.11);
  EXPECT_EQ(State(sim, ResourceId::kCamera), "failure");
  EXPECT_EQ(driver.Run("camera_on").reason,
            "camera_on: camera is failure, not off");
}

TEST(FaultsTest, MotorFailureFailsTheMoveAndTheVehicleFloatsUp) {
  AuvSimulator sim = MakeSim(
      "initial: {vertical_mode: underwater}\n"
      "faults:\n  - {at: 3, fault: motor_failure}\n");
  Driver driver(&sim);
  const auto move = driver.Run("move_to", {"home", "boat"});
  EXPECT_EQ(move.status, kFailure);
  EXPECT_EQ(move.reason, "move_to(home,boat): motors failed");
  driver.Advance(5.0);
  EXPECT_EQ(State(sim, ResourceId::kVerticalMode), "surfacing");
  // It has floated since the step in which the move failed.
  EXPECT_NEAR(sim.position().z(), 5.0 - 0.2 * 5.1, 1e-9);
  driver.Advance(20.0);
  EXPECT_EQ(State(sim, ResourceId::kVerticalMode), "surface");
  EXPECT_EQ(State(sim, ResourceId::kMotors), "failure");
}

TEST(FaultsTest, SilenceLastsItsDuration) {
  AuvSimulator sim =
      MakeSim("faults:\n  - {at: 10, fault: silence, duration: 30}\n");
  Driver driver(&sim);
  driver.Advance(9.9);
  EXPECT_FALSE(sim.silent());
  driver.Advance(0.1);
  EXPECT_TRUE(sim.silent());
  driver.Advance(29.9);
  EXPECT_TRUE(sim.silent());
  driver.Advance(0.1);
  EXPECT_FALSE(sim.silent());
}

TEST(FaultsTest, StatusLossLastsItsDurationAndLeavesTheRestPublished) {
  AuvSimulator sim = MakeSim(
      "faults:\n  - {when_skill_starts: dive, after: 0, fault: status_loss,"
      " duration: 4}\n");
  Driver driver(&sim);
  driver.Advance(1.0);
  EXPECT_FALSE(sim.statuses_lost());
  driver.Trigger("dive");
  driver.Advance(0.1);
  EXPECT_TRUE(sim.statuses_lost());
  EXPECT_FALSE(sim.silent());
  driver.Advance(3.8);
  EXPECT_TRUE(sim.statuses_lost());
  driver.Advance(0.1);
  EXPECT_FALSE(sim.statuses_lost());
}

TEST(FaultsTest, TriggeredFaultLandsAfterTheSkillStartsWhateverTheTime) {
  for (double wait : {0.0, 37.0}) {
    AuvSimulator sim = MakeSim(
        "faults:\n  - when_skill_starts: move_to(home,t1_start)\n"
        "    after: 4\n    fault: usbl_loss\n"
        "  - when_skill_starts: dive\n    fault: water_ingress\n");
    Driver driver(&sim);
    driver.Advance(wait);
    ASSERT_EQ(driver.Run("move_to", {"home", "t1_start"}).status, kSuccess);
    // The USBL loss is on from wait + 4 s; dive starts it being noticed.
    EXPECT_EQ(State(sim, ResourceId::kWaterIngress), "dry");
    const auto dive = driver.Trigger("dive");
    driver.Advance(0.1);
    EXPECT_EQ(State(sim, ResourceId::kWaterIngress), "detected");
    EXPECT_EQ(driver.RunUntilDone(dive).status, kSuccess);
    EXPECT_EQ(State(sim, ResourceId::kUsbl), "not_captured");
  }
}

TEST(FaultsTest, UnmatchedTriggerNeverFires) {
  AuvSimulator sim = MakeSim(
      "faults:\n  - when_skill_starts: do_transect(t2_start,t2_end)\n"
      "    fault: water_ingress\n");
  Driver driver(&sim);
  // A refused do_transect does not start, so it does not trigger the fault.
  EXPECT_EQ(driver.Run("do_transect", {"t2_start", "t2_end"}).status, kFailure);
  driver.Advance(5.0);
  EXPECT_EQ(State(sim, ResourceId::kWaterIngress), "dry");
}

}  // namespace
}  // namespace nmr_deliberation::sim
