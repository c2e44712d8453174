// Each skill's success, its precondition failures with their reasons, the
// interruption of a running skill, and the resource rules that skills rely
// on (GPS, USBL, precision, place, motors, battery).
#include <cmath>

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

TEST(SkillsTest, InitialStateAtHomeOnTheSurface) {
  AuvSimulator sim = MakeSim();
  EXPECT_EQ(State(sim, ResourceId::kPlace), "home");
  EXPECT_EQ(State(sim, ResourceId::kVerticalMode), "surface");
  EXPECT_EQ(State(sim, ResourceId::kGps), "captured");
  EXPECT_EQ(State(sim, ResourceId::kUsbl), "not_captured");
  EXPECT_EQ(State(sim, ResourceId::kLocalization), "precise");
  EXPECT_DOUBLE_EQ(sim.localization_precision(), 1.0);
  EXPECT_DOUBLE_EQ(sim.battery(), 100.0);
  EXPECT_EQ(sim.ResourceStates().size(), 11u);
  const auto data = sim.Data();
  ASSERT_EQ(data.size(), 3u);
  EXPECT_EQ(data[0].name, "position");
  EXPECT_EQ(data[0].values, (std::vector<double>{0.0, 0.0, 0.0}));
  EXPECT_EQ(data[1].name, "battery");
  EXPECT_EQ(data[2].name, "localization_precision");
}

TEST(SkillsTest, MoveToTravelsAtCruiseSpeedInTransit) {
  AuvSimulator sim = MakeSim();
  Driver driver(&sim);
  const auto id = driver.Trigger("move_to", {"home", "t1_start"});
  ASSERT_EQ(driver.events().back().status, SkillStatus::kRunning);
  driver.Advance(10.0);
  EXPECT_NEAR((sim.position().head<2>()).norm(), 15.0, 1e-9);
  EXPECT_EQ(State(sim, ResourceId::kPlace), "in_transit");
  EXPECT_EQ(State(sim, ResourceId::kMotors), "running");
  // Within a metre of t1_start, but not there yet: still in transit.
  driver.Advance(32.0 - 0.1);
  EXPECT_LT((sim.position().head<2>() - Eigen::Vector2d(60.0, 20.0)).norm(),
            1.0);
  EXPECT_EQ(State(sim, ResourceId::kPlace), "in_transit");
  const auto done = driver.RunUntilDone(id);
  EXPECT_EQ(done.status, kSuccess);
  EXPECT_EQ(done.call.name, "move_to");
  EXPECT_EQ(done.call.args, (std::vector<std::string>{"home", "t1_start"}));
  // sqrt(60^2 + 20^2) = 63.25 m at 1.5 m/s: 42.2 s, so the 422nd step.
  EXPECT_NEAR(done.time, 42.2, 1e-6);
  EXPECT_EQ(State(sim, ResourceId::kPlace), "t1_start");
  EXPECT_DOUBLE_EQ(sim.position().x(), 60.0);
  EXPECT_DOUBLE_EQ(sim.position().y(), 20.0);
  // Battery: 0.05 %/m over the whole distance.
  EXPECT_NEAR(sim.battery(), 100.0 - 0.05 * std::sqrt(4000.0), 1e-9);
  driver.Advance(1.0);
  EXPECT_EQ(State(sim, ResourceId::kMotors), "idle");
  EXPECT_NEAR(sim.battery(), 100.0 - 0.05 * std::sqrt(4000.0) - 0.02, 1e-9);
}

TEST(SkillsTest, DiveThenSurfaceChangeVerticalModeGpsAndUsbl) {
  AuvSimulator sim = MakeSim();
  Driver driver(&sim);
  const auto dive = driver.Trigger("dive");
  driver.Advance(1.0);
  EXPECT_EQ(State(sim, ResourceId::kVerticalMode), "diving");
  EXPECT_NEAR(sim.position().z(), 0.5, 1e-9);
  EXPECT_EQ(State(sim, ResourceId::kGps), "not_captured");
  const auto done = driver.RunUntilDone(dive);
  EXPECT_EQ(done.status, kSuccess);
  EXPECT_NEAR(done.time, 10.0, 1e-6);  // 5 m at 0.5 m/s
  EXPECT_EQ(State(sim, ResourceId::kVerticalMode), "underwater");
  EXPECT_DOUBLE_EQ(sim.position().z(), 5.0);
  EXPECT_EQ(State(sim, ResourceId::kGps), "not_captured");
  EXPECT_EQ(State(sim, ResourceId::kUsbl), "captured");
  EXPECT_DOUBLE_EQ(sim.localization_precision(), 3.0);

  const auto up = driver.Trigger("surface");
  driver.Advance(1.0);
  EXPECT_EQ(State(sim, ResourceId::kVerticalMode), "surfacing");
  EXPECT_EQ(driver.RunUntilDone(up).status, kSuccess);
  EXPECT_EQ(State(sim, ResourceId::kVerticalMode), "surface");
  EXPECT_EQ(State(sim, ResourceId::kGps), "captured");
  EXPECT_EQ(State(sim, ResourceId::kUsbl), "not_captured");
  EXPECT_DOUBLE_EQ(sim.localization_precision(), 1.0);
}

// vertical_mode turns surface in the step the surface skill succeeds: not
// in its last steps within surface_depth (0.1 m) of the top, which a cycle
// would read as a vehicle at the surface whose surface skill still runs.
TEST(SkillsTest, SurfaceModeOnlyOnceTheSurfaceSkillSucceeded) {
  AuvSimulator sim = MakeSim();
  Driver driver(&sim);
  ASSERT_EQ(driver.Run("dive").status, kSuccess);
  const auto up = driver.Trigger("surface");
  int steps_near_the_top = 0;
  while (driver.Latest(up).status == SkillStatus::kRunning &&
         sim.time() < 600.0) {
    EXPECT_NE(State(sim, ResourceId::kVerticalMode), "surface")
        << "at depth " << sim.position().z() << ", t = " << sim.time();
    if (sim.position().z() <= 0.1) ++steps_near_the_top;
    driver.Advance(testing::kDt);
  }
  EXPECT_EQ(driver.Latest(up).status, kSuccess);
  EXPECT_EQ(State(sim, ResourceId::kVerticalMode), "surface");
  EXPECT_GT(steps_near_the_top, 0);  // the case the test is about happened
}

TEST(SkillsTest, UsblOnlyWithinRangeOfTheBoat) {
  // far is 290 m from the boat: the USBL is lost on the way there.
  AuvSimulator sim = MakeSim("faults: []\n", R"(name: far
waypoints:
  home: [0, 0, 0]
  boat: [10, 0, 0]
  far: [300, 0, 0]
)");
  Driver driver(&sim);
  ASSERT_EQ(driver.Run("dive").status, kSuccess);
  EXPECT_EQ(State(sim, ResourceId::kUsbl), "captured");
  ASSERT_EQ(driver.Run("move_to", {"home", "far"}).status, kSuccess);
  EXPECT_EQ(State(sim, ResourceId::kUsbl), "not_captured");
  // Along the way it was captured until 200 m from the boat (x ~ 209.9).
  EXPECT_GT(sim.localization_precision(), 3.0);
  const double beyond =
      (sim.position() - sim.mission().FindWaypoint("boat")->position).norm();
  EXPECT_GT(beyond, 200.0);
}

TEST(SkillsTest, PrecisionDegradesWithoutFixAndRecoversWithGps) {
  AuvSimulator sim = MakeSim("faults:\n  - {at: 0, fault: usbl_loss}\n");
  Driver driver(&sim);
  ASSERT_EQ(driver.Run("dive").status, kSuccess);
  // 10 s without any fix at 0.3 m/s from the GPS's 1 m.
  EXPECT_NEAR(sim.localization_precision(), 4.0, 1e-6);
  EXPECT_EQ(State(sim, ResourceId::kLocalization), "precise");
  const auto hold = driver.Trigger("hold");
  driver.Advance(19.0);
  EXPECT_NEAR(sim.localization_precision(), 9.7, 1e-6);
  EXPECT_EQ(State(sim, ResourceId::kLocalization), "precise");
  driver.Advance(1.1);
  EXPECT_EQ(State(sim, ResourceId::kLocalization), "imprecise");
  EXPECT_EQ(driver.Run("surface").status, kSuccess);
  EXPECT_EQ(driver.Latest(hold).status, SkillStatus::kInterrupted);
  EXPECT_DOUBLE_EQ(sim.localization_precision(), 1.0);
  EXPECT_EQ(State(sim, ResourceId::kLocalization), "precise");
}

TEST(SkillsTest, CameraOnAndOffTakeTheSwitchTime) {
  AuvSimulator sim = MakeSim();
  Driver driver(&sim);
  const auto on = driver.Run("camera_on");
  EXPECT_EQ(on.status, kSuccess);
  EXPECT_NEAR(on.time, 1.0, 1e-6);
  EXPECT_EQ(State(sim, ResourceId::kCamera), "on");
  driver.Advance(10.0);
  EXPECT_NEAR(sim.battery(), 100.0 - 11 * 0.02 - 10 * 0.01, 1e-9);
  EXPECT_EQ(driver.Run("camera_off").status, kSuccess);
  EXPECT_EQ(State(sim, ResourceId::kCamera), "off");
}

TEST(SkillsTest, DoTransectFilmsAtTransectSpeedToItsEnd) {
  AuvSimulator sim = MakeSim();
  Driver driver(&sim);
  ReachFirstTransect(driver);
  const double start = sim.time();
  const auto done = driver.Run("do_transect", {"t1_start", "t1_end"});
  EXPECT_EQ(done.status, kSuccess);
  EXPECT_NEAR(done.time - start, 60.0, 1e-6);  // 60 m at 1.0 m/s
  EXPECT_EQ(State(sim, ResourceId::kPlace), "t1_end");
  EXPECT_DOUBLE_EQ(sim.position().z(), 5.0);
}

TEST(SkillsTest, GoHomeSurfacesThenTravelsHome) {
  AuvSimulator sim = MakeSim();
  Driver driver(&sim);
  ReachFirstTransect(driver);
  const auto id = driver.Trigger("go_home");
  driver.Advance(2.0);
  EXPECT_EQ(State(sim, ResourceId::kVerticalMode), "surfacing");
  EXPECT_EQ(State(sim, ResourceId::kPlace), "t1_start");
  EXPECT_EQ(driver.RunUntilDone(id).status, kSuccess);
  EXPECT_EQ(State(sim, ResourceId::kPlace), "home");
  EXPECT_EQ(State(sim, ResourceId::kVerticalMode), "surface");
  EXPECT_DOUBLE_EQ(sim.position().z(), 0.0);
}

TEST(SkillsTest, GoBoatReachesTheBoat) {
  AuvSimulator sim = MakeSim();
  Driver driver(&sim);
  EXPECT_EQ(driver.Run("go_boat").status, kSuccess);
  EXPECT_EQ(State(sim, ResourceId::kPlace), "boat");
}

TEST(SkillsTest, ShutDownStopsEverythingAndLaterSkillsFail) {
  AuvSimulator sim = MakeSim();
  Driver driver(&sim);
  ReachFirstTransect(driver);
  const auto shut = driver.Run("shut_down");
  EXPECT_EQ(shut.status, kSuccess);
  EXPECT_TRUE(sim.shut_down());
  EXPECT_EQ(State(sim, ResourceId::kMotors), "idle");
  EXPECT_EQ(State(sim, ResourceId::kCamera), "off");
  driver.Advance(5.0);
  EXPECT_EQ(State(sim, ResourceId::kVerticalMode), "surfacing");
  EXPECT_NEAR(sim.position().z(), 4.0, 1e-9);  // floats at 0.2 m/s
  driver.Advance(25.0);
  EXPECT_EQ(State(sim, ResourceId::kVerticalMode), "surface");
  EXPECT_EQ(State(sim, ResourceId::kMotors), "idle");
  const auto later = driver.Run("go_home");
  EXPECT_EQ(later.status, kFailure);
  EXPECT_EQ(later.reason, "go_home: the vehicle is shut down");
  EXPECT_EQ(driver.Run("hold").reason, "hold: the vehicle is shut down");
  EXPECT_EQ(driver.Run("shut_down").status, kSuccess);
}

TEST(SkillsTest, HoldKeepsStationUntilInterrupted) {
  AuvSimulator sim = MakeSim();
  Driver driver(&sim);
  const auto move = driver.Trigger("move_to", {"home", "t1_start"});
  driver.Advance(10.0);
  const auto hold = driver.Trigger("hold");
  const Eigen::Vector3d where = sim.position();
  driver.Advance(30.0);
  EXPECT_EQ(driver.Latest(move).status, SkillStatus::kInterrupted);
  EXPECT_EQ(driver.Latest(move).reason, "interrupted by trigger 2 (hold)");
  EXPECT_EQ(driver.Latest(hold).status, SkillStatus::kRunning);
  EXPECT_EQ(sim.position(), where);
  EXPECT_EQ(State(sim, ResourceId::kMotors), "running");
  EXPECT_EQ(State(sim, ResourceId::kPlace), "in_transit");
}

TEST(SkillsTest, InterruptedMoveStopsAndLeavesTheVehicleInTransit) {
  AuvSimulator sim = MakeSim();
  Driver driver(&sim);
  const auto move = driver.Trigger("move_to", {"home", "t1_start"});
  driver.Advance(5.0);
  // A refused trigger still interrupts the running skill first.
  const auto refused = driver.Run("move_to", {"home", "t1_start"});
  EXPECT_EQ(driver.Latest(move).status, SkillStatus::kInterrupted);
  EXPECT_EQ(refused.status, kFailure);
  EXPECT_EQ(refused.reason,
            "move_to(home,t1_start): place is in_transit, not home");
  const Eigen::Vector3d where = sim.position();
  driver.Advance(5.0);
  EXPECT_EQ(sim.position(), where);
  EXPECT_EQ(State(sim, ResourceId::kMotors), "idle");
  EXPECT_EQ(driver.Run("go_home").status, kSuccess);
  EXPECT_EQ(State(sim, ResourceId::kPlace), "home");
}

TEST(SkillsTest, ARepeatedTriggerIdIsIgnored) {
  AuvSimulator sim = MakeSim();
  sim.Trigger(SkillCall{7, "move_to", {"home", "t1_start"}});
  sim.Step(1.0);
  ASSERT_EQ(sim.TakeStatusEvents().size(), 1u);
  sim.Trigger(SkillCall{7, "move_to", {"home", "t1_start"}});
  sim.Step(1.0);
  EXPECT_TRUE(sim.TakeStatusEvents().empty());
  EXPECT_TRUE(sim.executor().running());
  EXPECT_EQ(sim.executor().current().id, 7u);
}

struct RefusalCase {
  std::string name;
  std::vector<std::string> args;
  std::string reason;
};

TEST(SkillsTest, PreconditionFailuresGiveTheirReason) {
  AuvSimulator sim = MakeSim();
  Driver driver(&sim);
  const std::vector<RefusalCase> at_home_surface = {
      {"move_to",
       {"t1_end", "t2_start"},
       "move_to(t1_end,t2_start): place is home, not t1_end"},
      {"move_to",
       {"home", "reef"},
       "move_to(home,reef): 'reef' is not a waypoint of mission "
       "two_transects"},
      {"move_to",
       {"home"},
       "move_to(home): move_to takes 2 arguments (From, To), got 1"},
      {"dive", {"now"}, "dive(now): dive takes no argument, got 1"},
      {"fly", {}, "fly: unknown skill 'fly'"},
      {"surface", {}, "surface: vertical_mode is surface, not underwater"},
      {"camera_off", {}, "camera_off: camera is off, not on"},
      {"do_transect",
       {"t1_end", "t1_start"},
       "do_transect(t1_end,t1_start): (t1_end,t1_start) is not a transect of "
       "mission two_transects"},
      {"do_transect",
       {"t1_start", "t1_end"},
       "do_transect(t1_start,t1_end): place is home, not t1_start"},
  };
  for (const RefusalCase& refusal : at_home_surface) {
    const auto status = driver.Run(refusal.name, refusal.args);
    EXPECT_EQ(status.status, kFailure) << refusal.reason;
    EXPECT_EQ(status.reason, refusal.reason);
  }
  ASSERT_EQ(driver.Run("move_to", {"home", "t1_start"}).status, kSuccess);
  EXPECT_EQ(driver.Run("do_transect", {"t1_start", "t1_end"}).reason,
            "do_transect(t1_start,t1_end): vertical_mode is surface, not "
            "underwater");
  ASSERT_EQ(driver.Run("dive").status, kSuccess);
  EXPECT_EQ(driver.Run("dive").reason,
            "dive: vertical_mode is underwater, not surface");
  EXPECT_EQ(driver.Run("do_transect", {"t1_start", "t1_end"}).reason,
            "do_transect(t1_start,t1_end): camera is off, not on");
  ASSERT_EQ(driver.Run("camera_on").status, kSuccess);
  EXPECT_EQ(driver.Run("camera_on").reason, "camera_on: camera is on, not off");
  ASSERT_EQ(driver.Run("do_transect", {"t1_start", "t1_end"}).status, kSuccess);
  EXPECT_EQ(driver.Run("move_to", {"home", "t1_start"}).reason,
            "move_to(home,t1_start): place is t1_end, not home");
  // A refusal emits FAILURE alone, never RUNNING first.
  for (const SkillStatusEvent& event : driver.events()) {
    if (event.status == SkillStatus::kFailure) {
      for (const SkillStatusEvent& other : driver.events()) {
        EXPECT_FALSE(other.call.id == event.call.id &&
                     other.status == SkillStatus::kRunning)
            << event.reason;
      }
    }
  }
}

TEST(SkillsTest, MoveToIsRefusedWithFailedMotors) {
  AuvSimulator sim = MakeSim("faults:\n  - {at: 1, fault: motor_failure}\n");
  Driver driver(&sim);
  driver.Advance(1.0);
  EXPECT_EQ(State(sim, ResourceId::kMotors), "failure");
  EXPECT_EQ(driver.Run("move_to", {"home", "boat"}).reason,
            "move_to(home,boat): motors are in failure");
  EXPECT_EQ(driver.Run("go_boat").reason, "go_boat: motors are in failure");
  // dive has no motor precondition but cannot run without them.
  EXPECT_EQ(driver.Run("dive").reason, "dive: motors failed");
}

}  // namespace
}  // namespace nmr_deliberation::sim
