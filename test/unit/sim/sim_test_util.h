// Helpers for the simulator tests: building a simulator from inline YAML and
// running one skill to its end.
#ifndef NMR_DELIBERATION_TEST_UNIT_SIM_SIM_TEST_UTIL_H_
#define NMR_DELIBERATION_TEST_UNIT_SIM_SIM_TEST_UTIL_H_

#include <cstdint>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "nmr_deliberation/sim/auv_simulator.h"

namespace nmr_deliberation::sim::testing {

// The waypoints of config/missions/two_transects.yaml.
inline constexpr const char* kTwoTransects = R"(name: two_transects
waypoints:
  home: [0.0, 0.0, 0.0]
  boat: [20.0, -15.0, 0.0]
  t1_start: [60.0, 20.0, 0.0]
  t1_end: [60.0, 80.0, 0.0]
  t2_start: [100.0, 20.0, 0.0]
  t2_end: [100.0, 80.0, 0.0]
transects:
  - [t1_start, t1_end]
  - [t2_start, t2_end]
)";

inline constexpr double kDt = 0.1;  // s, the step of these tests

inline AuvSimulator MakeSim(const std::string& scenario_yaml = "faults: []\n",
                            const std::string& mission_yaml = kTwoTransects,
                            const VehicleConfig& config = VehicleConfig{}) {
  auto mission = ParseMission(mission_yaml, "mission.yaml");
  if (!mission) {
    ADD_FAILURE() << mission.error().message;
    std::abort();
  }
  auto scenario = ParseScenario(scenario_yaml, "scenario.yaml");
  if (!scenario) {
    ADD_FAILURE() << scenario.error().message;
    std::abort();
  }
  auto sim = AuvSimulator::Create(*mission, config, *scenario);
  if (!sim) {
    ADD_FAILURE() << sim.error().message;
    std::abort();
  }
  return std::move(sim).value();
}

// Triggers skills with increasing ids and steps them to their end.
class Driver {
 public:
  explicit Driver(AuvSimulator* sim) : sim_(sim) {}

  // Triggers `name(args)` and returns its id; `events()` gets its statuses.
  std::uint64_t Trigger(const std::string& name,
                        std::vector<std::string> args = {}) {
    const std::uint64_t id = next_id_++;
    sim_->Trigger(SkillCall{id, name, std::move(args)});
    Collect();
    return id;
  }

  // Steps until the skill `id` has a final status, or `max_time` seconds
  // have passed; returns its latest status.
  SkillStatusEvent RunUntilDone(std::uint64_t id, double max_time = 600.0) {
    const double end = sim_->time() + max_time;
    while (!Final(id) && sim_->time() < end) {
      sim_->Step(kDt);
      Collect();
    }
    return Latest(id);
  }

  // Trigger and RunUntilDone in one.
  SkillStatusEvent Run(const std::string& name,
                       std::vector<std::string> args = {},
                       double max_time = 600.0) {
    return RunUntilDone(Trigger(name, std::move(args)), max_time);
  }

  // Steps for `seconds` of sim time.
  void Advance(double seconds) {
    const double end = sim_->time() + seconds - 1e-9;
    while (sim_->time() < end) {
      sim_->Step(kDt);
      Collect();
    }
  }

  const std::vector<SkillStatusEvent>& events() const { return events_; }

  SkillStatusEvent Latest(std::uint64_t id) const {
    SkillStatusEvent latest;
    latest.status = SkillStatus::kRunning;
    latest.reason = "no status";
    for (const SkillStatusEvent& event : events_) {
      if (event.call.id == id) {
        latest = event;
      }
    }
    return latest;
  }

 private:
  bool Final(std::uint64_t id) const {
    for (const SkillStatusEvent& event : events_) {
      if (event.call.id == id && event.status != SkillStatus::kRunning) {
        return true;
      }
    }
    return false;
  }

  void Collect() {
    for (SkillStatusEvent& event : sim_->TakeStatusEvents()) {
      events_.push_back(std::move(event));
    }
  }

  AuvSimulator* sim_;
  std::uint64_t next_id_ = 1;
  std::vector<SkillStatusEvent> events_;
};

inline std::string State(const AuvSimulator& sim, ResourceId id) {
  return sim.resources().StateOf(id);
}

inline constexpr SkillStatus kSuccess = SkillStatus::kSuccess;
inline constexpr SkillStatus kFailure = SkillStatus::kFailure;

// Brings the vehicle to t1_start, underwater, camera on.
inline void ReachFirstTransect(Driver& driver) {
  ASSERT_EQ(driver.Run("move_to", {"home", "t1_start"}).status, kSuccess);
  ASSERT_EQ(driver.Run("dive").status, kSuccess);
  ASSERT_EQ(driver.Run("camera_on").status, kSuccess);
}

}  // namespace nmr_deliberation::sim::testing

#endif  // NMR_DELIBERATION_TEST_UNIT_SIM_SIM_TEST_UTIL_H_
