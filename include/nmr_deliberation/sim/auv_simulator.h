// The simulated AUV: vehicle kinematics, resources, data, skills and the
// scenario's faults, advanced by Step(dt) in simulated time only. Given the
// same mission, vehicle, scenario, triggers and steps, every run is the
// same: nothing here reads a clock.
//
// Rules applied after every step:
//   vertical_mode  diving / surfacing while the depth changes, otherwise
//                  surface at depth <= surface_depth, else underwater
//   gps            captured only at the surface (no gps_failure fault)
//   usbl           captured when deeper than usbl_min_depth and within
//                  usbl_range of the boat waypoint (no usbl_loss fault)
//   precision      gps_precision after a GPS fix, usbl_precision with the
//                  USBL, otherwise it grows by precision_growth m/s; a
//                  localization_drift fault adds its rate and voids USBL fixes
//   localization   precise while precision < localization_threshold
//   place          the waypoint within place_tolerance (horizontally), or
//                  in_transit; the destination of a running move_to,
//                  do_transect, go_home or go_boat only once it succeeds
//   motors         running while a skill propels the vehicle, else idle;
//                  failure once the battery is empty or on a motor fault
//   battery        -drain_per_metre per metre travelled, or
//                  -drain_per_second per second when not moving, and
//                  -camera_drain_per_second while the camera is on
// Without propulsion (shut down, motors failed) the vehicle floats up at
// float_rate.
#ifndef NMR_DELIBERATION_SIM_AUV_SIMULATOR_H_
#define NMR_DELIBERATION_SIM_AUV_SIMULATOR_H_

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "nmr_deliberation/common/expected.h"
#include "nmr_deliberation/sim/mission.h"
#include "nmr_deliberation/sim/resources.h"
#include "nmr_deliberation/sim/scenario.h"
#include "nmr_deliberation/sim/skill.h"
#include "nmr_deliberation/sim/skill_executor.h"
#include "nmr_deliberation/sim/vehicle_config.h"

namespace nmr_deliberation::sim {

// One published datum: "position" (x, y, z depth; m), "battery" (%),
// "localization_precision" (m).
struct DataReading {
  std::string name;
  std::vector<double> values;
};

// A scenario fault taking effect, for logs: "usbl_loss for 40 s".
struct FaultEvent {
  double time = 0.0;  // s
  std::string description;
};

class AuvSimulator {
 public:
  // Checks that the three fit together (initial place is a waypoint,
  // waypoints farther apart than twice place_tolerance) and places the
  // vehicle. Faults due at time 0 apply before the first sensor reading.
  static Expected<AuvSimulator> Create(Mission mission, VehicleConfig config,
                                       const Scenario& scenario);

  // Handles a trigger at the current time (see SkillExecutor::Trigger).
  void Trigger(const SkillCall& call);

  // Advances the simulation by dt seconds (dt > 0).
  void Step(double dt);

  double time() const { return time_; }
  const Mission& mission() const { return mission_; }
  const VehicleConfig& config() const { return config_; }
  const Resources& resources() const { return state_.resources; }
  const Eigen::Vector3d& position() const { return state_.vehicle.position(); }
  double battery() const { return state_.battery; }
  double localization_precision() const {
    return state_.localization_precision;
  }
  bool shut_down() const { return state_.shut_down; }
  const SkillExecutor& executor() const { return executor_; }

  // True while a silence fault is active: the skill node then publishes
  // nothing on the skill_layer topics.
  bool silent() const;
  // True while a status_loss fault is active: the skill node then
  // publishes no skill status.
  bool statuses_lost() const;

  // The status changes since the last call, oldest first.
  std::vector<SkillStatusEvent> TakeStatusEvents();
  // The latest status change ever emitted, if any.
  const std::optional<SkillStatusEvent>& latest_status() const {
    return latest_status_;
  }

  // The faults that took effect since the last call, oldest first.
  std::vector<FaultEvent> TakeFaultEvents();

  // (name, state) of the eleven resources.
  std::vector<std::pair<std::string, std::string>> ResourceStates() const;
  // position, battery, localization_precision.
  std::vector<DataReading> Data() const;

 private:
  struct ScheduledFault {
    Fault fault;
    std::optional<double> start;  // known for timed faults, or once triggered
    bool applied = false;
  };

  AuvSimulator(Mission mission, VehicleConfig config, const Scenario& scenario,
               AuvState state);

  bool Active(FaultKind kind, double now) const;
  double DriftRate(double now) const;
  void ApplyDueFaults(double now);
  void OnSkillStarted(const SkillCall& call, double now);
  void UpdateResources(double dt, double now);
  void SetVerticalMode(VerticalMode mode);
  void SetPlace(const std::string& place);
  void Record(std::vector<SkillStatusEvent> events);

  Mission mission_;
  VehicleConfig config_;
  AuvState state_;
  SkillExecutor executor_;
  std::vector<ScheduledFault> faults_;
  bool water_present_ = false;  // water came in (detected or not)
  double time_ = 0.0;
  std::vector<SkillStatusEvent> pending_events_;
  std::vector<FaultEvent> pending_faults_;
  std::optional<SkillStatusEvent> latest_status_;
};

}  // namespace nmr_deliberation::sim

#endif  // NMR_DELIBERATION_SIM_AUV_SIMULATOR_H_
