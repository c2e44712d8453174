#include "nmr_deliberation/sim/vehicle.h"

#include <algorithm>
#include <cmath>

namespace nmr_deliberation::sim {

namespace {

// Distances below this count as arrived, so that rounding in repeated
// steps never costs an extra step.
constexpr double kArrivalEpsilon = 1e-9;  // m

}  // namespace

Vehicle::Vehicle(const Eigen::Vector3d& position) : position_(position) {}

void Vehicle::BeginStep() {
  vertical_motion_ = VerticalMotion::kNone;
  moved_ = false;
}

bool Vehicle::MoveHorizontallyTo(const Eigen::Vector2d& target, double speed,
                                 double dt) {
  const Eigen::Vector2d here = position_.head<2>();
  const Eigen::Vector2d offset = target - here;
  const double remaining = offset.norm();
  const double reach = speed * dt;
  if (remaining <= reach + kArrivalEpsilon) {
    moved_ = moved_ || remaining > 0.0;
    position_.head<2>() = target;
    return true;
  }
  position_.head<2>() = here + offset * (reach / remaining);
  moved_ = moved_ || reach > 0.0;
  return false;
}

bool Vehicle::MoveVerticallyTo(double target_depth, double rate, double dt) {
  target_depth = std::max(0.0, target_depth);
  const double remaining = target_depth - position_.z();
  const double reach = rate * dt;
  if (std::abs(remaining) <= reach + kArrivalEpsilon) {
    moved_ = moved_ || remaining != 0.0;
    position_.z() = target_depth;
    return true;
  }
  position_.z() += remaining > 0.0 ? reach : -reach;
  moved_ = moved_ || reach > 0.0;
  vertical_motion_ =
      remaining > 0.0 ? VerticalMotion::kDown : VerticalMotion::kUp;
  return false;
}

double Vehicle::HorizontalDistanceTo(const Eigen::Vector2d& target) const {
  return (target - position_.head<2>()).norm();
}

}  // namespace nmr_deliberation::sim
