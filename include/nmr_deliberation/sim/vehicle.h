// Kinematics of the simulated AUV: a point in 3-D (x east, y north, z depth)
// that moves horizontally at a given speed and vertically at a given rate,
// one axis group at a time, without overshooting its target.
#ifndef NMR_DELIBERATION_SIM_VEHICLE_H_
#define NMR_DELIBERATION_SIM_VEHICLE_H_

#include <Eigen/Core>

namespace nmr_deliberation::sim {

enum class VerticalMotion { kNone, kDown, kUp };

class Vehicle {
 public:
  explicit Vehicle(const Eigen::Vector3d& position);

  const Eigen::Vector3d& position() const { return position_; }
  double depth() const { return position_.z(); }
  // How the vehicle moved vertically since the last BeginStep().
  VerticalMotion vertical_motion() const { return vertical_motion_; }
  // Whether it moved at all (either axis) since the last BeginStep().
  bool moved() const { return moved_; }

  // Clears the motion flags; call once at the start of every step.
  void BeginStep();

  // Moves toward (target.x, target.y) at `speed` for `dt` seconds, keeping
  // the depth. Returns true once the vehicle is exactly there.
  bool MoveHorizontallyTo(const Eigen::Vector2d& target, double speed,
                          double dt);

  // Moves toward `depth` (clamped at 0) at `rate` for `dt` seconds. Returns
  // true once the vehicle is at that depth; the step that reaches it
  // leaves vertical_motion() at kNone.
  bool MoveVerticallyTo(double target_depth, double rate, double dt);

  // Horizontal distance to (target.x, target.y).
  double HorizontalDistanceTo(const Eigen::Vector2d& target) const;

 private:
  Eigen::Vector3d position_;
  VerticalMotion vertical_motion_ = VerticalMotion::kNone;
  bool moved_ = false;
};

}  // namespace nmr_deliberation::sim

#endif  // NMR_DELIBERATION_SIM_VEHICLE_H_
