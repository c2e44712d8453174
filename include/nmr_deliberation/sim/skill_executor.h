// The skills of the simulated AUV and their execution: one skill runs at a
// time; a trigger with a new id interrupts it; a trigger whose precondition
// does not hold fails at once with a reason; a running skill moves the
// vehicle every step until it succeeds or fails.
//
// Skills (doc/skill_layer_contract.md): move_to(From, To), dive, surface,
// camera_on, camera_off, do_transect(A, B), go_home, go_boat, shut_down,
// hold.
#ifndef NMR_DELIBERATION_SIM_SKILL_EXECUTOR_H_
#define NMR_DELIBERATION_SIM_SKILL_EXECUTOR_H_

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "nmr_deliberation/sim/mission.h"
#include "nmr_deliberation/sim/resources.h"
#include "nmr_deliberation/sim/skill.h"
#include "nmr_deliberation/sim/vehicle.h"
#include "nmr_deliberation/sim/vehicle_config.h"

namespace nmr_deliberation::sim {

// What skills read and act on.
struct AuvState {
  Vehicle vehicle;
  Resources resources;
  double battery = 100.0;               // percent
  double localization_precision = 0.0;  // metres
  bool shut_down = false;
};

// Everything one call of the executor needs; `events` collects the status
// changes it causes, stamped `now`.
struct SkillContext {
  const Mission& mission;
  const VehicleConfig& config;
  AuvState& state;
  double now;
  std::vector<SkillStatusEvent>& events;
};

class SkillExecutor {
 public:
  // Handles a trigger: ignored when its id is the latest trigger's (a
  // repeat); otherwise interrupts the running skill, then starts `call` or
  // refuses it with a FAILURE naming the precondition that does not hold.
  // Returns true when the skill started (a RUNNING status was emitted).
  bool Trigger(const SkillCall& call, SkillContext& context);

  // Advances the running skill by `dt` seconds.
  void Step(double dt, SkillContext& context);

  // Makes the running or the next execution of `skill` (a skill name such
  // as "dive", or a full term such as "move_to(home,t1_start)") fail.
  void ArmFailure(const std::string& skill);

  bool running() const { return running_.has_value(); }
  // The running skill's call; only while running().
  const SkillCall& current() const;
  // Whether the running skill drove the motors during the last Step().
  bool propelled() const { return propelled_; }
  // The waypoint the running skill travels to (move_to, do_transect,
  // go_home, go_boat), or "" when none.
  std::string destination() const;

  // The reason `call` cannot start in `context`, or "" when it can. Does not
  // include the shut-down check.
  static std::string PreconditionFailure(const SkillCall& call,
                                         const SkillContext& context);

  // The skills it runs, with their number of arguments (each a waypoint).
  struct Signature {
    std::string_view name;
    std::size_t arity;
  };
  static const std::vector<Signature>& Skills();

 private:
  enum class Kind {
    kMoveTo,
    kDive,
    kSurface,
    kCameraOn,
    kCameraOff,
    kDoTransect,
    kGoHome,
    kGoBoat,
    kShutDown,
    kHold,
  };
  struct Running {
    SkillCall call;
    Kind kind;
    std::string destination;  // waypoint travelled to, or ""
    Eigen::Vector2d target = Eigen::Vector2d::Zero();  // its x, y
    double elapsed = 0.0;                              // seconds
  };

  static std::optional<Kind> KindOf(const std::string& name);
  void Emit(SkillContext& context, const SkillCall& call, SkillStatus status,
            std::string reason = "");
  void Finish(SkillContext& context, SkillStatus status,
              std::string reason = "");
  bool ConsumeArmedFailure(const SkillCall& call);

  std::optional<Running> running_;
  std::optional<std::uint64_t> last_trigger_id_;
  std::vector<std::string> armed_failures_;
  bool propelled_ = false;
};

}  // namespace nmr_deliberation::sim

#endif  // NMR_DELIBERATION_SIM_SKILL_EXECUTOR_H_
