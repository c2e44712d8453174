// The eleven resources of the simulated AUV (doc/skill_layer_contract.md),
// each a finite-state machine with an explicit set of allowed transitions.
// A transition outside that set is refused with an error; the simulator
// treats such a refusal as a broken invariant.
#ifndef NMR_DELIBERATION_SIM_RESOURCES_H_
#define NMR_DELIBERATION_SIM_RESOURCES_H_

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "nmr_deliberation/common/expected.h"

namespace nmr_deliberation::sim {

enum class ResourceId {
  kGps,
  kUsbl,
  kLocalization,
  kCamera,
  kVerticalMode,
  kMotors,
  kTemperatureSensor,
  kPressureSensor,
  kLeakSensor,
  kWaterIngress,
  kPlace,
};

// Every resource, in the order of the contract's table (and of publication).
inline constexpr std::array<ResourceId, 11> kAllResources = {
    ResourceId::kGps,
    ResourceId::kUsbl,
    ResourceId::kLocalization,
    ResourceId::kCamera,
    ResourceId::kVerticalMode,
    ResourceId::kMotors,
    ResourceId::kTemperatureSensor,
    ResourceId::kPressureSensor,
    ResourceId::kLeakSensor,
    ResourceId::kWaterIngress,
    ResourceId::kPlace,
};

// The published name, e.g. "vertical_mode".
std::string_view ResourceName(ResourceId id);
std::optional<ResourceId> ResourceFromName(std::string_view name);

enum class CaptureState { kCaptured, kNotCaptured };    // gps, usbl
enum class LocalizationState { kPrecise, kImprecise };  // localization
enum class CameraState { kOff, kOn, kFailure };         // camera
enum class VerticalMode { kSurface, kDiving, kUnderwater, kSurfacing };
enum class MotorsState { kIdle, kRunning, kFailure };  // motors
enum class SensorState { kOk, kFailure };  // temperature, pressure, leak
enum class WaterIngressState { kDry, kDetected };  // water_ingress

// Published state names, lower case.
std::string_view StateName(CaptureState state);
std::string_view StateName(LocalizationState state);
std::string_view StateName(CameraState state);
std::string_view StateName(VerticalMode state);
std::string_view StateName(MotorsState state);
std::string_view StateName(SensorState state);
std::string_view StateName(WaterIngressState state);

std::optional<VerticalMode> VerticalModeFromName(std::string_view name);

// The allowed transitions. Staying in the same state is always allowed.
//   gps, usbl:      captured <-> not_captured
//   localization:   precise <-> imprecise
//   camera:         off <-> on; off, on -> failure (failure is final)
//   vertical_mode:  surface -> diving -> underwater -> surfacing -> surface;
//                   diving -> surfacing | surface (an interrupted dive),
//                   surfacing -> underwater (an interrupted ascent)
//   motors:         idle <-> running; idle, running -> failure (final)
//   sensors:        ok -> failure (final)
//   water_ingress:  dry -> detected (final)
bool IsAllowedTransition(CaptureState from, CaptureState to);
bool IsAllowedTransition(LocalizationState from, LocalizationState to);
bool IsAllowedTransition(CameraState from, CameraState to);
bool IsAllowedTransition(VerticalMode from, VerticalMode to);
bool IsAllowedTransition(MotorsState from, MotorsState to);
bool IsAllowedTransition(SensorState from, SensorState to);
bool IsAllowedTransition(WaterIngressState from, WaterIngressState to);

template <typename State>
class StateMachine {
 public:
  StateMachine(ResourceId id, State initial) : id_(id), state_(initial) {}

  ResourceId id() const { return id_; }
  State state() const { return state_; }

  // Moves to `next` when the transition is allowed; otherwise leaves the
  // state unchanged and says why.
  Expected<void> TransitionTo(State next) {
    if (!IsAllowedTransition(state_, next)) {
      return Unexpected(ErrorCode::kInvalidArgument,
                        std::string(ResourceName(id_)) + ": " +
                            std::string(StateName(state_)) + " -> " +
                            std::string(StateName(next)) +
                            " is not an allowed transition");
    }
    state_ = next;
    return {};
  }

 private:
  ResourceId id_;
  State state_;
};

// `place`: a waypoint of the mission or in_transit. The vehicle leaves a
// waypoint into in_transit and arrives from in_transit; it never jumps from
// one waypoint to another.
class PlaceMachine {
 public:
  static constexpr std::string_view kInTransit = "in_transit";

  PlaceMachine(std::vector<std::string> waypoints, std::string initial);

  const std::string& state() const { return state_; }
  bool IsAllowed(const std::string& from, const std::string& to) const;
  Expected<void> TransitionTo(const std::string& next);

 private:
  bool IsWaypoint(const std::string& name) const;

  std::vector<std::string> waypoints_;
  std::string state_;
};

// The resource set of the AUV, with its initial states: GPS and USBL not
// captured, localisation imprecise, camera off, motors idle, sensors ok, dry.
class Resources {
 public:
  Resources(std::vector<std::string> waypoints, std::string initial_place,
            VerticalMode initial_vertical_mode);

  StateMachine<CaptureState>& gps() { return gps_; }
  StateMachine<CaptureState>& usbl() { return usbl_; }
  StateMachine<LocalizationState>& localization() { return localization_; }
  StateMachine<CameraState>& camera() { return camera_; }
  StateMachine<VerticalMode>& vertical_mode() { return vertical_mode_; }
  StateMachine<MotorsState>& motors() { return motors_; }
  StateMachine<SensorState>& temperature_sensor() { return temperature_; }
  StateMachine<SensorState>& pressure_sensor() { return pressure_; }
  StateMachine<SensorState>& leak_sensor() { return leak_; }
  StateMachine<WaterIngressState>& water_ingress() { return water_ingress_; }
  PlaceMachine& place() { return place_; }

  const StateMachine<CaptureState>& gps() const { return gps_; }
  const StateMachine<CaptureState>& usbl() const { return usbl_; }
  const StateMachine<LocalizationState>& localization() const {
    return localization_;
  }
  const StateMachine<CameraState>& camera() const { return camera_; }
  const StateMachine<VerticalMode>& vertical_mode() const {
    return vertical_mode_;
  }
  const StateMachine<MotorsState>& motors() const { return motors_; }
  const StateMachine<SensorState>& temperature_sensor() const {
    return temperature_;
  }
  const StateMachine<SensorState>& pressure_sensor() const { return pressure_; }
  const StateMachine<SensorState>& leak_sensor() const { return leak_; }
  const StateMachine<WaterIngressState>& water_ingress() const {
    return water_ingress_;
  }
  const PlaceMachine& place() const { return place_; }

  // The sensor machine for temperature_sensor, pressure_sensor or
  // leak_sensor; nullptr for any other resource.
  StateMachine<SensorState>* sensor(ResourceId id);

  // The current state name of one resource.
  std::string StateOf(ResourceId id) const;
  // (name, state) of all eleven, in kAllResources order.
  std::vector<std::pair<std::string, std::string>> Snapshot() const;

 private:
  StateMachine<CaptureState> gps_{ResourceId::kGps, CaptureState::kNotCaptured};
  StateMachine<CaptureState> usbl_{ResourceId::kUsbl,
                                   CaptureState::kNotCaptured};
  StateMachine<LocalizationState> localization_{ResourceId::kLocalization,
                                                LocalizationState::kImprecise};
  StateMachine<CameraState> camera_{ResourceId::kCamera, CameraState::kOff};
  StateMachine<VerticalMode> vertical_mode_;
  StateMachine<MotorsState> motors_{ResourceId::kMotors, MotorsState::kIdle};
  StateMachine<SensorState> temperature_{ResourceId::kTemperatureSensor,
                                         SensorState::kOk};
  StateMachine<SensorState> pressure_{ResourceId::kPressureSensor,
                                      SensorState::kOk};
  StateMachine<SensorState> leak_{ResourceId::kLeakSensor, SensorState::kOk};
  StateMachine<WaterIngressState> water_ingress_{ResourceId::kWaterIngress,
                                                 WaterIngressState::kDry};
  PlaceMachine place_;
};

}  // namespace nmr_deliberation::sim

#endif  // NMR_DELIBERATION_SIM_RESOURCES_H_
