#include "nmr_deliberation/sim/resources.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>

namespace nmr_deliberation::sim {

std::string_view ResourceName(ResourceId id) {
  switch (id) {
    case ResourceId::kGps:
      return "gps";
    case ResourceId::kUsbl:
      return "usbl";
    case ResourceId::kLocalization:
      return "localization";
    case ResourceId::kCamera:
      return "camera";
    case ResourceId::kVerticalMode:
      return "vertical_mode";
    case ResourceId::kMotors:
      return "motors";
    case ResourceId::kTemperatureSensor:
      return "temperature_sensor";
    case ResourceId::kPressureSensor:
      return "pressure_sensor";
    case ResourceId::kLeakSensor:
      return "leak_sensor";
    case ResourceId::kWaterIngress:
      return "water_ingress";
    case ResourceId::kPlace:
      return "place";
  }
  std::abort();
}

std::optional<ResourceId> ResourceFromName(std::string_view name) {
  for (ResourceId id : kAllResources) {
    if (ResourceName(id) == name) {
      return id;
    }
  }
  return std::nullopt;
}

std::string_view StateName(CaptureState state) {
  return state == CaptureState::kCaptured ? "captured" : "not_captured";
}

std::string_view StateName(LocalizationState state) {
  return state == LocalizationState::kPrecise ? "precise" : "imprecise";
}

std::string_view StateName(CameraState state) {
  switch (state) {
    case CameraState::kOff:
      return "off";
    case CameraState::kOn:
      return "on";
    case CameraState::kFailure:
      return "failure";
  }
  std::abort();
}

std::string_view StateName(VerticalMode state) {
  switch (state) {
    case VerticalMode::kSurface:
      return "surface";
    case VerticalMode::kDiving:
      return "diving";
    case VerticalMode::kUnderwater:
      return "underwater";
    case VerticalMode::kSurfacing:
      return "surfacing";
  }
  std::abort();
}

std::string_view StateName(MotorsState state) {
  switch (state) {
    case MotorsState::kIdle:
      return "idle";
    case MotorsState::kRunning:
      return "running";
    case MotorsState::kFailure:
      return "failure";
  }
  std::abort();
}

std::string_view StateName(SensorState state) {
  return state == SensorState::kOk ? "ok" : "failure";
}

std::string_view StateName(WaterIngressState state) {
  return state == WaterIngressState::kDry ? "dry" : "detected";
}

std::optional<VerticalMode> VerticalModeFromName(std::string_view name) {
  for (VerticalMode mode :
       {VerticalMode::kSurface, VerticalMode::kDiving,
        VerticalMode::kUnderwater, VerticalMode::kSurfacing}) {
    if (StateName(mode) == name) {
      return mode;
    }
  }
  return std::nullopt;
}

bool IsAllowedTransition(CaptureState, CaptureState) { return true; }

bool IsAllowedTransition(LocalizationState, LocalizationState) { return true; }

bool IsAllowedTransition(CameraState from, CameraState to) {
  return from == to || from != CameraState::kFailure;
}

bool IsAllowedTransition(VerticalMode from, VerticalMode to) {
  if (from == to) {
    return true;
  }
  switch (from) {
    case VerticalMode::kSurface:
      return to == VerticalMode::kDiving;
    case VerticalMode::kDiving:
      return to == VerticalMode::kUnderwater ||
             to == VerticalMode::kSurfacing || to == VerticalMode::kSurface;
    case VerticalMode::kUnderwater:
      return to == VerticalMode::kSurfacing;
    case VerticalMode::kSurfacing:
      return to == VerticalMode::kSurface || to == VerticalMode::kUnderwater;
  }
  return false;
}

bool IsAllowedTransition(MotorsState from, MotorsState to) {
  return from == to || from != MotorsState::kFailure;
}

bool IsAllowedTransition(SensorState from, SensorState to) {
  return from == to || from == SensorState::kOk;
}

bool IsAllowedTransition(WaterIngressState from, WaterIngressState to) {
  return from == to || from == WaterIngressState::kDry;
}

PlaceMachine::PlaceMachine(std::vector<std::string> waypoints,
                           std::string initial)
    : waypoints_(std::move(waypoints)), state_(std::move(initial)) {
  if (!IsWaypoint(state_) && state_ != kInTransit) {
    std::fprintf(stderr, "PlaceMachine: unknown initial place '%s'\n",
                 state_.c_str());
    std::abort();
  }
}

bool PlaceMachine::IsWaypoint(const std::string& name) const {
  return std::find(waypoints_.begin(), waypoints_.end(), name) !=
         waypoints_.end();
}

bool PlaceMachine::IsAllowed(const std::string& from,
                             const std::string& to) const {
  const bool from_known = IsWaypoint(from) || from == kInTransit;
  const bool to_known = IsWaypoint(to) || to == kInTransit;
  if (!from_known || !to_known) {
    return false;
  }
  return from == to || from == kInTransit || to == kInTransit;
}

Expected<void> PlaceMachine::TransitionTo(const std::string& next) {
  if (!IsAllowed(state_, next)) {
    return Unexpected(
        ErrorCode::kInvalidArgument,
        "place: " + state_ + " -> " + next + " is not an allowed transition");
  }
  state_ = next;
  return {};
}

Resources::Resources(std::vector<std::string> waypoints,
                     std::string initial_place,
                     VerticalMode initial_vertical_mode)
    : vertical_mode_(ResourceId::kVerticalMode, initial_vertical_mode),
      place_(std::move(waypoints), std::move(initial_place)) {}

StateMachine<SensorState>* Resources::sensor(ResourceId id) {
  switch (id) {
    case ResourceId::kTemperatureSensor:
      return &temperature_;
    case ResourceId::kPressureSensor:
      return &pressure_;
    case ResourceId::kLeakSensor:
      return &leak_;
    default:
      return nullptr;
  }
}

std::string Resources::StateOf(ResourceId id) const {
  switch (id) {
    case ResourceId::kGps:
      return std::string(StateName(gps_.state()));
    case ResourceId::kUsbl:
      return std::string(StateName(usbl_.state()));
    case ResourceId::kLocalization:
      return std::string(StateName(localization_.state()));
    case ResourceId::kCamera:
      return std::string(StateName(camera_.state()));
    case ResourceId::kVerticalMode:
      return std::string(StateName(vertical_mode_.state()));
    case ResourceId::kMotors:
      return std::string(StateName(motors_.state()));
    case ResourceId::kTemperatureSensor:
      return std::string(StateName(temperature_.state()));
    case ResourceId::kPressureSensor:
      return std::string(StateName(pressure_.state()));
    case ResourceId::kLeakSensor:
      return std::string(StateName(leak_.state()));
    case ResourceId::kWaterIngress:
      return std::string(StateName(water_ingress_.state()));
    case ResourceId::kPlace:
      return place_.state();
  }
  std::abort();
}

std::vector<std::pair<std::string, std::string>> Resources::Snapshot() const {
  std::vector<std::pair<std::string, std::string>> snapshot;
  snapshot.reserve(kAllResources.size());
  for (ResourceId id : kAllResources) {
    snapshot.emplace_back(std::string(ResourceName(id)), StateOf(id));
  }
  return snapshot;
}

}  // namespace nmr_deliberation::sim
