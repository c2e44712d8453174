#include "nmr_deliberation/sim/skill_executor.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>

namespace nmr_deliberation::sim {

namespace {

// "place is t1_end, not home".
std::string Mismatch(const std::string& resource, const std::string& actual,
                     const std::string& expected) {
  return resource + " is " + actual + ", not " + expected;
}

std::size_t Arity(const std::string& name) {
  for (const auto& skill : SkillExecutor::Skills()) {
    if (skill.name == name) return skill.arity;
  }
  return 0;
}

std::string ArityText(const std::string& name) {
  if (name == "move_to") {
    return "2 arguments (From, To)";
  }
  if (name == "do_transect") {
    return "2 arguments (A, B)";
  }
  return "no argument";
}

bool MotorsFailed(const AuvState& state) {
  return state.resources.motors().state() == MotorsState::kFailure;
}

Eigen::Vector2d Horizontal(const Waypoint& waypoint) {
  return waypoint.position.head<2>();
}

void Require(const Expected<void>& transition) {
  if (!transition) {
    std::fprintf(stderr, "SkillExecutor: %s\n",
                 transition.error().message.c_str());
    std::abort();
  }
}

}  // namespace

const std::vector<SkillExecutor::Signature>& SkillExecutor::Skills() {
  static const std::vector<Signature> skills = {
      {"move_to", 2},    {"dive", 0},        {"surface", 0}, {"camera_on", 0},
      {"camera_off", 0}, {"do_transect", 2}, {"go_home", 0}, {"go_boat", 0},
      {"shut_down", 0},  {"hold", 0}};
  return skills;
}

std::optional<SkillExecutor::Kind> SkillExecutor::KindOf(
    const std::string& name) {
  if (name == "move_to") return Kind::kMoveTo;
  if (name == "dive") return Kind::kDive;
  if (name == "surface") return Kind::kSurface;
  if (name == "camera_on") return Kind::kCameraOn;
  if (name == "camera_off") return Kind::kCameraOff;
  if (name == "do_transect") return Kind::kDoTransect;
  if (name == "go_home") return Kind::kGoHome;
  if (name == "go_boat") return Kind::kGoBoat;
  if (name == "shut_down") return Kind::kShutDown;
  if (name == "hold") return Kind::kHold;
  return std::nullopt;
}

const SkillCall& SkillExecutor::current() const {
  if (!running_) {
    std::fprintf(stderr, "SkillExecutor::current() without a running skill\n");
    std::abort();
  }
  return running_->call;
}

std::string SkillExecutor::destination() const {
  return running_ ? running_->destination : std::string();
}

std::string SkillExecutor::PreconditionFailure(const SkillCall& call,
                                               const SkillContext& context) {
  const auto kind = KindOf(call.name);
  if (!kind) {
    return "unknown skill '" + call.name + "'";
  }
  if (call.args.size() != Arity(call.name)) {
    return call.name + " takes " + ArityText(call.name) + ", got " +
           std::to_string(call.args.size());
  }
  for (const std::string& arg : call.args) {
    if (context.mission.FindWaypoint(arg) == nullptr) {
      return "'" + arg + "' is not a waypoint of mission " +
             context.mission.name;
    }
  }
  const Resources& resources = context.state.resources;
  const std::string place = resources.place().state();
  const VerticalMode vertical = resources.vertical_mode().state();
  const CameraState camera = resources.camera().state();
  switch (*kind) {
    case Kind::kMoveTo:
      if (place != call.args[0]) {
        return Mismatch("place", place, call.args[0]);
      }
      if (MotorsFailed(context.state)) {
        return "motors are in failure";
      }
      return "";
    case Kind::kDive:
      if (vertical != VerticalMode::kSurface) {
        return Mismatch("vertical_mode", std::string(StateName(vertical)),
                        "surface");
      }
      return "";
    case Kind::kSurface:
      if (vertical != VerticalMode::kUnderwater) {
        return Mismatch("vertical_mode", std::string(StateName(vertical)),
                        "underwater");
      }
      return "";
    case Kind::kCameraOn:
      if (camera != CameraState::kOff) {
        return Mismatch("camera", std::string(StateName(camera)), "off");
      }
      return "";
    case Kind::kCameraOff:
      if (camera != CameraState::kOn) {
        return Mismatch("camera", std::string(StateName(camera)), "on");
      }
      return "";
    case Kind::kDoTransect:
      if (!context.mission.IsTransect(call.args[0], call.args[1])) {
        return "(" + call.args[0] + "," + call.args[1] +
               ") is not a transect of mission " + context.mission.name;
      }
      if (place != call.args[0]) {
        return Mismatch("place", place, call.args[0]);
      }
      if (vertical != VerticalMode::kUnderwater) {
        return Mismatch("vertical_mode", std::string(StateName(vertical)),
                        "underwater");
      }
      if (camera != CameraState::kOn) {
        return Mismatch("camera", std::string(StateName(camera)), "on");
      }
      return "";
    case Kind::kGoHome:
    case Kind::kGoBoat:
      if (MotorsFailed(context.state)) {
        return "motors are in failure";
      }
      return "";
    case Kind::kShutDown:
    case Kind::kHold:
      return "";
  }
  return "";
}

void SkillExecutor::Emit(SkillContext& context, const SkillCall& call,
                         SkillStatus status, std::string reason) {
  context.events.push_back(
      SkillStatusEvent{call, status, std::move(reason), context.now});
}

void SkillExecutor::Finish(SkillContext& context, SkillStatus status,
                           std::string reason) {
  Emit(context, running_->call, status, std::move(reason));
  running_.reset();
}

bool SkillExecutor::Trigger(const SkillCall& call, SkillContext& context) {
  if (last_trigger_id_ && *last_trigger_id_ == call.id) {
    return false;
  }
  last_trigger_id_ = call.id;
  const std::string term = SkillTerm(call);
  if (running_) {
    Finish(context, SkillStatus::kInterrupted,
           "interrupted by trigger " + std::to_string(call.id) + " (" + term +
               ")");
  }
  const auto kind = KindOf(call.name);
  if (context.state.shut_down && kind != Kind::kShutDown) {
    Emit(context, call, SkillStatus::kFailure,
         term + ": the vehicle is shut down");
    return false;
  }
  const std::string failure = PreconditionFailure(call, context);
  if (!failure.empty()) {
    Emit(context, call, SkillStatus::kFailure, term + ": " + failure);
    return false;
  }
  Emit(context, call, SkillStatus::kRunning);
  if (*kind == Kind::kShutDown) {
    // Stopping is immediate; the vehicle then floats up on its own.
    AuvState& state = context.state;
    if (state.resources.motors().state() != MotorsState::kFailure) {
      Require(state.resources.motors().TransitionTo(MotorsState::kIdle));
    }
    if (state.resources.camera().state() != CameraState::kFailure) {
      Require(state.resources.camera().TransitionTo(CameraState::kOff));
    }
    state.shut_down = true;
    Emit(context, call, SkillStatus::kSuccess);
    return true;
  }
  Running running{call, *kind, "", Eigen::Vector2d::Zero(), 0.0};
  if (*kind == Kind::kMoveTo || *kind == Kind::kDoTransect) {
    running.destination = call.args[1];
  } else if (*kind == Kind::kGoHome) {
    running.destination = "home";
  } else if (*kind == Kind::kGoBoat) {
    running.destination = "boat";
  }
  if (!running.destination.empty()) {
    running.target =
        Horizontal(*context.mission.FindWaypoint(running.destination));
  }
  running_ = running;
  return true;
}

void SkillExecutor::ArmFailure(const std::string& skill) {
  armed_failures_.push_back(skill);
}

bool SkillExecutor::ConsumeArmedFailure(const SkillCall& call) {
  const std::string term = SkillTerm(call);
  const auto match =
      std::find_if(armed_failures_.begin(), armed_failures_.end(),
                   [&](const std::string& skill) {
                     return skill == call.name || skill == term;
                   });
  if (match == armed_failures_.end()) {
    return false;
  }
  armed_failures_.erase(match);
  return true;
}

void SkillExecutor::Step(double dt, SkillContext& context) {
  propelled_ = false;
  if (!running_) {
    return;
  }
  const std::string term = SkillTerm(running_->call);
  if (ConsumeArmedFailure(running_->call)) {
    Finish(context, SkillStatus::kFailure,
           term + ": failed (injected skill_failure fault)");
    return;
  }
  AuvState& state = context.state;
  const VehicleConfig& config = context.config;
  Vehicle& vehicle = state.vehicle;
  const bool motors_failed = MotorsFailed(state);
  const Kind kind = running_->kind;
  const bool needs_motors = kind == Kind::kMoveTo || kind == Kind::kDive ||
                            kind == Kind::kDoTransect ||
                            kind == Kind::kGoHome || kind == Kind::kGoBoat ||
                            kind == Kind::kHold;
  if (needs_motors && motors_failed) {
    Finish(context, SkillStatus::kFailure, term + ": motors failed");
    return;
  }
  running_->elapsed += dt;
  switch (kind) {
    case Kind::kMoveTo:
      propelled_ = true;
      if (vehicle.MoveHorizontallyTo(running_->target, config.cruise_speed,
                                     dt)) {
        Finish(context, SkillStatus::kSuccess);
      }
      return;
    case Kind::kDive:
      propelled_ = true;
      if (vehicle.MoveVerticallyTo(config.survey_depth, config.dive_rate, dt)) {
        Finish(context, SkillStatus::kSuccess);
      }
      return;
    case Kind::kSurface: {
      // Without working motors the vehicle still rises, by buoyancy alone.
      propelled_ = !motors_failed;
      const double rate =
          motors_failed ? config.float_rate : config.surface_rate;
      if (vehicle.MoveVerticallyTo(0.0, rate, dt)) {
        Finish(context, SkillStatus::kSuccess);
      }
      return;
    }
    case Kind::kCameraOn:
    case Kind::kCameraOff: {
      auto& camera = state.resources.camera();
      if (camera.state() == CameraState::kFailure) {
        Finish(context, SkillStatus::kFailure, term + ": camera failed");
        return;
      }
      if (running_->elapsed + 1e-9 >= config.camera_switch_time) {
        Require(camera.TransitionTo(
            kind == Kind::kCameraOn ? CameraState::kOn : CameraState::kOff));
        Finish(context, SkillStatus::kSuccess);
      }
      return;
    }
    case Kind::kDoTransect: {
      const CameraState camera = state.resources.camera().state();
      if (camera != CameraState::kOn) {
        Finish(context, SkillStatus::kFailure,
               term + ": camera is " + std::string(StateName(camera)) +
                   ", the transect cannot be filmed");
        return;
      }
      propelled_ = true;
      if (vehicle.MoveHorizontallyTo(running_->target, config.transect_speed,
                                     dt)) {
        Finish(context, SkillStatus::kSuccess);
      }
      return;
    }
    case Kind::kGoHome:
    case Kind::kGoBoat:
      propelled_ = true;
      if (vehicle.depth() > 0.0) {
        vehicle.MoveVerticallyTo(0.0, config.surface_rate, dt);
        return;
      }
      if (vehicle.MoveHorizontallyTo(running_->target, config.cruise_speed,
                                     dt)) {
        Finish(context, SkillStatus::kSuccess);
      }
      return;
    case Kind::kHold:
      propelled_ = true;  // station keeping
      return;
    case Kind::kShutDown:
      // Completed in Trigger(); never running.
      return;
  }
}

}  // namespace nmr_deliberation::sim
