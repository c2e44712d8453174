#include "nmr_deliberation/sim/auv_simulator.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace nmr_deliberation::sim {

namespace {

// Tolerance when comparing sim times, so that a fault due at t fires in the
// step that ends at t despite rounding in repeated additions of dt.
constexpr double kTimeEpsilon = 1e-9;

void Require(const Expected<void>& transition) {
  if (!transition) {
    std::fprintf(stderr, "AuvSimulator: %s\n",
                 transition.error().message.c_str());
    std::abort();
  }
}

std::string ShortNumber(double value) {
  std::ostringstream text;
  text.precision(3);
  text << value;
  return text.str();
}

std::string Describe(const Fault& fault) {
  std::string text(FaultName(fault.kind));
  switch (fault.kind) {
    case FaultKind::kSensorFailure:
      text += " " + std::string(ResourceName(fault.sensor));
      break;
    case FaultKind::kBatteryDrop:
      text += " to " + ShortNumber(fault.to) + " %";
      break;
    case FaultKind::kSkillFailure:
      text += " " + fault.skill;
      break;
    case FaultKind::kLocalizationDrift:
      text += " at " + ShortNumber(fault.rate) + " m/s";
      break;
    default:
      break;
  }
  if (fault.duration) {
    text += " for " + ShortNumber(*fault.duration) + " s";
  }
  return text;
}

// The skill name of a term: "move_to" for "move_to(a,b)".
std::string SkillNameOf(const std::string& term) {
  return term.substr(0, term.find('('));
}

bool IsSkillName(const std::string& name) {
  for (const char* skill :
       {"move_to", "dive", "surface", "camera_on", "camera_off", "do_transect",
        "go_home", "go_boat", "shut_down", "hold"}) {
    if (name == skill) {
      return true;
    }
  }
  return false;
}

// A scenario entry matches a started skill by full term, or by name when it
// gives no arguments.
bool Matches(const std::string& pattern, const SkillCall& call) {
  if (pattern.find('(') == std::string::npos) {
    return pattern == call.name;
  }
  return pattern == SkillTerm(call);
}

}  // namespace

Expected<AuvSimulator> AuvSimulator::Create(Mission mission,
                                            VehicleConfig config,
                                            const Scenario& scenario) {
  const std::string scenario_name =
      scenario.source.empty() ? "scenario" : scenario.source;
  const std::string place = scenario.initial.place.value_or("home");
  const Waypoint* start = mission.FindWaypoint(place);
  if (start == nullptr) {
    return Unexpected(ErrorCode::kSemantic,
                      scenario_name + ": initial.place: '" + place +
                          "' is not a waypoint of mission " + mission.name);
  }
  for (std::size_t i = 0; i < mission.waypoints.size(); ++i) {
    for (std::size_t j = i + 1; j < mission.waypoints.size(); ++j) {
      const Waypoint& a = mission.waypoints[i];
      const Waypoint& b = mission.waypoints[j];
      const double gap = (a.position.head<2>() - b.position.head<2>()).norm();
      if (gap <= 2.0 * config.place_tolerance) {
        return Unexpected(
            ErrorCode::kSemantic,
            "mission " + mission.name + ": waypoints " + a.name + " and " +
                b.name + " are " + ShortNumber(gap) +
                " m apart, not more than twice place_tolerance (" +
                ShortNumber(config.place_tolerance) + " m)");
      }
    }
  }
  for (std::size_t i = 0; i < scenario.faults.size(); ++i) {
    const Fault& fault = scenario.faults[i];
    const std::string where = scenario_name + ":" + std::to_string(fault.line) +
                              ": faults[" + std::to_string(i) + "]";
    if (!fault.when_skill_starts.empty() &&
        !IsSkillName(SkillNameOf(fault.when_skill_starts))) {
      return Unexpected(ErrorCode::kSemantic,
                        where + ".when_skill_starts: unknown skill '" +
                            fault.when_skill_starts + "'");
    }
    if (fault.kind == FaultKind::kSkillFailure &&
        !IsSkillName(SkillNameOf(fault.skill))) {
      return Unexpected(ErrorCode::kSemantic,
                        where + ".skill: unknown skill '" + fault.skill + "'");
    }
  }

  const VerticalMode mode =
      scenario.initial.vertical_mode.value_or(VerticalMode::kSurface);
  Eigen::Vector3d position = start->position;
  position.z() = mode == VerticalMode::kUnderwater ? config.survey_depth : 0.0;
  std::vector<std::string> names;
  for (const Waypoint& waypoint : mission.waypoints) {
    names.push_back(waypoint.name);
  }
  AuvState state{Vehicle(position), Resources(names, place, mode),
                 scenario.initial.battery.value_or(config.battery_initial),
                 config.initial_precision, false};
  return AuvSimulator(std::move(mission), config, scenario, std::move(state));
}

AuvSimulator::AuvSimulator(Mission mission, VehicleConfig config,
                           const Scenario& scenario, AuvState state)
    : mission_(std::move(mission)), config_(config), state_(std::move(state)) {
  for (const Fault& fault : scenario.faults) {
    faults_.push_back(ScheduledFault{fault, fault.at, false});
  }
  ApplyDueFaults(0.0);
  UpdateResources(0.0, 0.0);
}

bool AuvSimulator::Active(FaultKind kind, double now) const {
  for (const ScheduledFault& scheduled : faults_) {
    if (scheduled.fault.kind != kind || !scheduled.start ||
        *scheduled.start > now + kTimeEpsilon) {
      continue;
    }
    if (!scheduled.fault.duration ||
        now + kTimeEpsilon < *scheduled.start + *scheduled.fault.duration) {
      return true;
    }
  }
  return false;
}

double AuvSimulator::DriftRate(double now) const {
  double rate = 0.0;
  for (const ScheduledFault& scheduled : faults_) {
    const Fault& fault = scheduled.fault;
    if (fault.kind != FaultKind::kLocalizationDrift || !scheduled.start ||
        *scheduled.start > now + kTimeEpsilon) {
      continue;
    }
    if (!fault.duration ||
        now + kTimeEpsilon < *scheduled.start + *fault.duration) {
      rate += fault.rate;
    }
  }
  return rate;
}

bool AuvSimulator::silent() const { return Active(FaultKind::kSilence, time_); }

bool AuvSimulator::statuses_lost() const {
  return Active(FaultKind::kStatusLoss, time_);
}

void AuvSimulator::ApplyDueFaults(double now) {
  Resources& resources = state_.resources;
  for (ScheduledFault& scheduled : faults_) {
    if (scheduled.applied || !scheduled.start ||
        *scheduled.start > now + kTimeEpsilon) {
      continue;
    }
    scheduled.applied = true;
    const Fault& fault = scheduled.fault;
    pending_faults_.push_back(FaultEvent{now, Describe(fault)});
    switch (fault.kind) {
      case FaultKind::kSensorFailure:
        Require(resources.sensor(fault.sensor)
                    ->TransitionTo(SensorState::kFailure));
        break;
      case FaultKind::kWaterIngress:
        water_present_ = true;
        break;
      case FaultKind::kBatteryDrop:
        state_.battery = std::min(state_.battery, fault.to);
        break;
      case FaultKind::kSkillFailure:
        executor_.ArmFailure(fault.skill);
        break;
      case FaultKind::kCameraFailure:
        Require(resources.camera().TransitionTo(CameraState::kFailure));
        break;
      case FaultKind::kMotorFailure:
        Require(resources.motors().TransitionTo(MotorsState::kFailure));
        break;
      case FaultKind::kUsblLoss:
      case FaultKind::kGpsFailure:
      case FaultKind::kLocalizationDrift:
      case FaultKind::kSilence:
      case FaultKind::kStatusLoss:
        break;  // effective while active, see Active()
    }
  }
}

void AuvSimulator::OnSkillStarted(const SkillCall& call, double now) {
  for (ScheduledFault& scheduled : faults_) {
    const Fault& fault = scheduled.fault;
    if (!scheduled.start && !fault.when_skill_starts.empty() &&
        Matches(fault.when_skill_starts, call)) {
      scheduled.start = now + fault.after;
    }
  }
}

void AuvSimulator::Trigger(const SkillCall& call) {
  std::vector<SkillStatusEvent> events;
  SkillContext context{mission_, config_, state_, time_, events};
  if (executor_.Trigger(call, context)) {
    OnSkillStarted(call, time_);
    // A fault due right at the start (after: 0) acts before the first step.
    ApplyDueFaults(time_);
  }
  Record(std::move(events));
}

void AuvSimulator::Step(double dt) {
  if (!(dt > 0.0) || !std::isfinite(dt)) {
    std::fprintf(stderr, "AuvSimulator::Step: dt must be positive, got %g\n",
                 dt);
    std::abort();
  }
  // Whole nanoseconds, as ROS stamps count them: repeated additions of dt
  // then give the times one expects (1250.5, not 1250.499999999).
  const double now = std::round((time_ + dt) * 1e9) / 1e9;
  ApplyDueFaults(now);
  Vehicle& vehicle = state_.vehicle;
  vehicle.BeginStep();
  const Eigen::Vector3d before = vehicle.position();
  // The camera drains the battery for the steps it starts switched on.
  const bool camera_on = state_.resources.camera().state() == CameraState::kOn;

  std::vector<SkillStatusEvent> events;
  SkillContext context{mission_, config_, state_, now, events};
  executor_.Step(dt, context);
  const bool motors_failed =
      state_.resources.motors().state() == MotorsState::kFailure;
  if (!vehicle.moved() && (state_.shut_down || motors_failed)) {
    vehicle.MoveVerticallyTo(0.0, config_.float_rate, dt);
  }

  const double distance = (vehicle.position() - before).norm();
  double drain = vehicle.moved() ? distance * config_.drain_per_metre
                                 : dt * config_.drain_per_second;
  if (camera_on) {
    drain += dt * config_.camera_drain_per_second;
  }
  state_.battery = std::max(0.0, state_.battery - drain);
  if (state_.battery <= 0.0 && !motors_failed) {
    Require(state_.resources.motors().TransitionTo(MotorsState::kFailure));
  }

  time_ = now;
  UpdateResources(dt, now);
  Record(std::move(events));
}

void AuvSimulator::SetVerticalMode(VerticalMode mode) {
  auto& machine = state_.resources.vertical_mode();
  const VerticalMode current = machine.state();
  if (IsAllowedTransition(current, mode)) {
    Require(machine.TransitionTo(mode));
    return;
  }
  // A whole descent or ascent within one step passes through the moving
  // state.
  if (current == VerticalMode::kSurface && mode == VerticalMode::kUnderwater) {
    Require(machine.TransitionTo(VerticalMode::kDiving));
  } else if (current == VerticalMode::kUnderwater &&
             mode == VerticalMode::kSurface) {
    Require(machine.TransitionTo(VerticalMode::kSurfacing));
  }
  Require(machine.TransitionTo(mode));
}

void AuvSimulator::SetPlace(const std::string& place) {
  PlaceMachine& machine = state_.resources.place();
  if (!machine.IsAllowed(machine.state(), place)) {
    // From one waypoint to another within one step: through in_transit.
    Require(machine.TransitionTo(std::string(PlaceMachine::kInTransit)));
  }
  Require(machine.TransitionTo(place));
}

void AuvSimulator::UpdateResources(double dt, double now) {
  Resources& resources = state_.resources;
  const Vehicle& vehicle = state_.vehicle;
  const double depth = vehicle.depth();
  const bool at_surface = depth <= config_.surface_depth;

  // At the surface means at or above surface_depth and no longer moving
  // (config/auv_sim.yaml): a vehicle still rising in its last centimetres
  // is surfacing, so that vertical_mode turns surface in the step the
  // surface skill succeeds, never while it still runs.
  VerticalMode mode =
      at_surface ? VerticalMode::kSurface : VerticalMode::kUnderwater;
  if (vehicle.vertical_motion() == VerticalMotion::kDown) {
    mode = VerticalMode::kDiving;
  } else if (vehicle.vertical_motion() == VerticalMotion::kUp) {
    mode = VerticalMode::kSurfacing;
  }
  SetVerticalMode(mode);

  const bool gps =
      resources.vertical_mode().state() == VerticalMode::kSurface &&
      !Active(FaultKind::kGpsFailure, now);
  const Eigen::Vector3d boat = mission_.FindWaypoint("boat")->position;
  const bool usbl = depth > config_.usbl_min_depth &&
                    (vehicle.position() - boat).norm() <= config_.usbl_range &&
                    !Active(FaultKind::kUsblLoss, now);
  Require(resources.gps().TransitionTo(gps ? CaptureState::kCaptured
                                           : CaptureState::kNotCaptured));
  Require(resources.usbl().TransitionTo(usbl ? CaptureState::kCaptured
                                             : CaptureState::kNotCaptured));

  const double drift = DriftRate(now);
  double& precision = state_.localization_precision;
  if (gps) {
    precision = config_.gps_precision;
  } else if (usbl && drift == 0.0) {
    precision = config_.usbl_precision;
  } else {
    precision += dt * ((usbl ? 0.0 : config_.precision_growth) + drift);
  }
  Require(resources.localization().TransitionTo(
      precision < config_.localization_threshold
          ? LocalizationState::kPrecise
          : LocalizationState::kImprecise));

  // A skill travelling to a waypoint reaches it on arrival, when it
  // succeeds: the last metre does not announce it early.
  const std::string destination = executor_.destination();
  std::string place(PlaceMachine::kInTransit);
  for (const Waypoint& waypoint : mission_.waypoints) {
    if (waypoint.name != destination &&
        vehicle.HorizontalDistanceTo(waypoint.position.head<2>()) <=
            config_.place_tolerance) {
      place = waypoint.name;
      break;
    }
  }
  SetPlace(place);

  if (resources.motors().state() != MotorsState::kFailure) {
    Require(resources.motors().TransitionTo(
        executor_.propelled() ? MotorsState::kRunning : MotorsState::kIdle));
  }
  if (water_present_ && resources.leak_sensor().state() == SensorState::kOk) {
    Require(
        resources.water_ingress().TransitionTo(WaterIngressState::kDetected));
  }
}

void AuvSimulator::Record(std::vector<SkillStatusEvent> events) {
  for (SkillStatusEvent& event : events) {
    latest_status_ = event;
    pending_events_.push_back(std::move(event));
  }
}

std::vector<SkillStatusEvent> AuvSimulator::TakeStatusEvents() {
  std::vector<SkillStatusEvent> events;
  events.swap(pending_events_);
  return events;
}

std::vector<FaultEvent> AuvSimulator::TakeFaultEvents() {
  std::vector<FaultEvent> faults;
  faults.swap(pending_faults_);
  return faults;
}

std::vector<std::pair<std::string, std::string>> AuvSimulator::ResourceStates()
    const {
  return state_.resources.Snapshot();
}

std::vector<DataReading> AuvSimulator::Data() const {
  const Eigen::Vector3d& p = state_.vehicle.position();
  return {
      {"position", {p.x(), p.y(), p.z()}},
      {"battery", {state_.battery}},
      {"localization_precision", {state_.localization_precision}},
  };
}

}  // namespace nmr_deliberation::sim
