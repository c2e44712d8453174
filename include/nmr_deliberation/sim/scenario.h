// A scenario file (config/scenarios/*.yaml): an optional initial state and a
// timeline of injected faults.
//
//   description: USBL lost during the second transect
//   initial:                       # all optional
//     battery: 100                 # percent
//     place: home                  # a waypoint of the mission
//     vertical_mode: surface       # surface or underwater
//   faults:
//     - {at: 30, fault: water_ingress}          # at sim time 30 s
//     - when_skill_starts: "do_transect(t2_start,t2_end)"
//       after: 5                                # seconds after it starts
//       fault: usbl_loss
//
// Faults (extra fields in brackets; `duration` is optional, in seconds, and
// the fault is permanent without it):
//   usbl_loss [duration]              the USBL is never captured
//   gps_failure [duration]            the GPS is never captured
//   localization_drift rate [duration]  the position error grows by `rate`
//                                     m/s underwater whatever the USBL says
//   sensor_failure sensor             temperature_sensor, pressure_sensor or
//                                     leak_sensor goes to failure
//   water_ingress                     water_ingress detected (only while the
//                                     leak sensor works)
//   battery_drop to                   the battery falls to `to` percent
//   skill_failure skill               the running or next execution of that
//                                     skill fails ("do_transect", or a full
//                                     term "do_transect(t1_start,t1_end)")
//   camera_failure                    the camera goes to failure
//   motor_failure                     the motors go to failure
//   silence duration                  the skill node publishes nothing on the
//                                     skill_layer topics for `duration` s
//   status_loss duration              the skill node publishes no skill
//                                     status (neither a change nor the
//                                     periodic report) for `duration` s;
//                                     resources and data go on
#ifndef NMR_DELIBERATION_SIM_SCENARIO_H_
#define NMR_DELIBERATION_SIM_SCENARIO_H_

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "nmr_deliberation/common/expected.h"
#include "nmr_deliberation/sim/resources.h"

namespace nmr_deliberation::sim {

enum class FaultKind {
  kUsblLoss,
  kGpsFailure,
  kLocalizationDrift,
  kSensorFailure,
  kWaterIngress,
  kBatteryDrop,
  kSkillFailure,
  kCameraFailure,
  kMotorFailure,
  kSilence,
  kStatusLoss,
};

// The name used in scenario files, e.g. "usbl_loss".
std::string_view FaultName(FaultKind kind);
std::optional<FaultKind> FaultFromName(std::string_view name);

struct Fault {
  FaultKind kind = FaultKind::kUsblLoss;
  // When: either at a sim time, or `after` seconds after the first start of
  // the skill `when_skill_starts` (a term such as "dive" or "move_to(a,b)").
  std::optional<double> at;
  std::string when_skill_starts;
  double after = 0.0;
  std::optional<double> duration;  // s; usbl_loss, gps_failure,
                                   // localization_drift, silence,
                                   // status_loss
  double rate = 0.0;               // m/s; localization_drift
  ResourceId sensor = ResourceId::kTemperatureSensor;  // sensor_failure
  double to = 0.0;                                     // percent; battery_drop
  std::string skill;                                   // skill_failure
  int line = 0;  // line in the file, for messages
};

struct InitialState {
  std::optional<double> battery;  // percent
  std::optional<std::string> place;
  std::optional<VerticalMode> vertical_mode;  // surface or underwater
};

struct Scenario {
  std::string source;  // the file, or "" for the empty scenario
  std::string description;
  InitialState initial;
  std::vector<Fault> faults;
};

// Parses a scenario document; errors name `source`, the line and the field
// (e.g. "faults[2].sensor").
Expected<Scenario> ParseScenario(const std::string& text,
                                 const std::string& source);
Expected<Scenario> LoadScenario(const std::string& path);

}  // namespace nmr_deliberation::sim

#endif  // NMR_DELIBERATION_SIM_SCENARIO_H_
