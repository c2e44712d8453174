// Random trigger sequences under random faults: whatever the decision layer
// sends, the simulator keeps its invariants (every resource transition is
// an allowed one, else it aborts) and its state stays physical. The seed is
// fixed, so every run of this test is the same.
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "sim_test_util.h"

namespace nmr_deliberation::sim {
namespace {

using testing::MakeSim;

const std::vector<std::string> kWaypoints = {"home",   "boat",     "t1_start",
                                             "t1_end", "t2_start", "t2_end"};

SkillCall RandomCall(std::mt19937& random, std::uint64_t id) {
  const std::vector<std::string> names = {
      "move_to",     "dive",    "surface", "camera_on", "camera_off",
      "do_transect", "go_home", "go_boat", "shut_down", "hold"};
  std::uniform_int_distribution<std::size_t> pick_name(0, names.size() - 1);
  std::uniform_int_distribution<std::size_t> pick_place(0,
                                                        kWaypoints.size() - 1);
  SkillCall call{id, names[pick_name(random)], {}};
  // Shut down rarely, so that most runs keep moving.
  if (call.name == "shut_down" && random() % 8 != 0) {
    call.name = "hold";
  }
  if (call.name == "move_to" || call.name == "do_transect") {
    call.args = {kWaypoints[pick_place(random)],
                 kWaypoints[pick_place(random)]};
  }
  return call;
}

std::string RandomScenario(std::mt19937& random) {
  const std::vector<std::string> faults = {
      "{at: %, fault: usbl_loss, duration: 40}",
      "{at: %, fault: gps_failure}",
      "{at: %, fault: localization_drift, rate: 0.5}",
      "{at: %, fault: sensor_failure, sensor: leak_sensor}",
      "{at: %, fault: water_ingress}",
      "{at: %, fault: battery_drop, to: 3}",
      "{at: %, fault: skill_failure, skill: move_to}",
      "{at: %, fault: camera_failure}",
      "{at: %, fault: motor_failure}",
      "{at: %, fault: silence, duration: 20}",
  };
  std::uniform_int_distribution<int> time(0, 300);
  std::string text = "faults:\n";
  for (const std::string& fault : faults) {
    if (random() % 3 == 0) {
      std::string entry = fault;
      entry.replace(entry.find('%'), 1, std::to_string(time(random)));
      text += "  - " + entry + "\n";
    }
  }
  return text;
}

TEST(RandomRunTest, InvariantsHoldWhateverTheTriggers) {
  std::mt19937 random(20210401);
  int finished = 0;
  for (int run = 0; run < 200; ++run) {
    AuvSimulator sim = MakeSim(RandomScenario(random));
    std::uint64_t id = 1;
    std::uniform_real_distribution<double> wait(0.0, 40.0);
    while (sim.time() < 400.0) {
      sim.Trigger(RandomCall(random, id++));
      const double until = sim.time() + wait(random);
      while (sim.time() < until) {
        sim.Step(testing::kDt);
        const Eigen::Vector3d& p = sim.position();
        ASSERT_GE(p.z(), 0.0);
        ASSERT_LE(p.z(), sim.config().survey_depth + 1e-9);
        ASSERT_GE(sim.battery(), 0.0);
        ASSERT_LE(sim.battery(), 100.0);
        ASSERT_GT(sim.localization_precision(), 0.0);
        const std::string place = sim.resources().place().state();
        ASSERT_TRUE(place == "in_transit" ||
                    sim.mission().FindWaypoint(place) != nullptr)
            << place;
      }
      for (const SkillStatusEvent& event : sim.TakeStatusEvents()) {
        if (event.status == SkillStatus::kSuccess) {
          ++finished;
        }
        if (event.status == SkillStatus::kFailure ||
            event.status == SkillStatus::kInterrupted) {
          ASSERT_FALSE(event.reason.empty());
        }
      }
    }
  }
  // The random triggers are not all refused.
  EXPECT_GT(finished, 200);
}

}  // namespace
}  // namespace nmr_deliberation::sim
