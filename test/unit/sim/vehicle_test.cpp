#include "nmr_deliberation/sim/vehicle.h"

#include <gtest/gtest.h>

namespace nmr_deliberation::sim {
namespace {

TEST(VehicleTest, MovesHorizontallyAtSpeedKeepingDepth) {
  Vehicle vehicle(Eigen::Vector3d(0.0, 0.0, 5.0));
  vehicle.BeginStep();
  EXPECT_FALSE(
      vehicle.MoveHorizontallyTo(Eigen::Vector2d(30.0, 40.0), 1.5, 2.0));
  // 3 m along the direction (0.6, 0.8).
  EXPECT_NEAR(vehicle.position().x(), 1.8, 1e-12);
  EXPECT_NEAR(vehicle.position().y(), 2.4, 1e-12);
  EXPECT_DOUBLE_EQ(vehicle.depth(), 5.0);
  EXPECT_TRUE(vehicle.moved());
  EXPECT_EQ(vehicle.vertical_motion(), VerticalMotion::kNone);
}

TEST(VehicleTest, StopsExactlyAtTheTargetWithoutOvershoot) {
  Vehicle vehicle(Eigen::Vector3d(0.0, 0.0, 0.0));
  int steps = 0;
  while (!vehicle.MoveHorizontallyTo(Eigen::Vector2d(10.0, 0.0), 1.5, 1.0)) {
    ++steps;
    ASSERT_LT(vehicle.position().x(), 10.0);
  }
  EXPECT_EQ(steps, 6);  // 6 x 1.5 = 9 m, the 7th call arrives
  EXPECT_DOUBLE_EQ(vehicle.position().x(), 10.0);
  EXPECT_DOUBLE_EQ(vehicle.HorizontalDistanceTo(Eigen::Vector2d(10.0, 0.0)),
                   0.0);
}

TEST(VehicleTest, DivesAndSurfacesAtTheirRates) {
  Vehicle vehicle(Eigen::Vector3d(0.0, 0.0, 0.0));
  vehicle.BeginStep();
  EXPECT_FALSE(vehicle.MoveVerticallyTo(5.0, 0.5, 2.0));
  EXPECT_DOUBLE_EQ(vehicle.depth(), 1.0);
  EXPECT_EQ(vehicle.vertical_motion(), VerticalMotion::kDown);
  vehicle.BeginStep();
  EXPECT_TRUE(vehicle.MoveVerticallyTo(5.0, 0.5, 8.0));
  EXPECT_DOUBLE_EQ(vehicle.depth(), 5.0);
  // The step that reaches the depth leaves the vehicle still.
  EXPECT_EQ(vehicle.vertical_motion(), VerticalMotion::kNone);
  vehicle.BeginStep();
  EXPECT_FALSE(vehicle.MoveVerticallyTo(0.0, 0.5, 1.0));
  EXPECT_DOUBLE_EQ(vehicle.depth(), 4.5);
  EXPECT_EQ(vehicle.vertical_motion(), VerticalMotion::kUp);
}

TEST(VehicleTest, NeverRisesAboveTheSurface) {
  Vehicle vehicle(Eigen::Vector3d(0.0, 0.0, 0.2));
  EXPECT_TRUE(vehicle.MoveVerticallyTo(-3.0, 1.0, 1.0));
  EXPECT_DOUBLE_EQ(vehicle.depth(), 0.0);
}

TEST(VehicleTest, BeginStepClearsMotionFlags) {
  Vehicle vehicle(Eigen::Vector3d(0.0, 0.0, 0.0));
  vehicle.MoveVerticallyTo(5.0, 0.5, 1.0);
  ASSERT_TRUE(vehicle.moved());
  vehicle.BeginStep();
  EXPECT_FALSE(vehicle.moved());
  EXPECT_EQ(vehicle.vertical_motion(), VerticalMotion::kNone);
}

}  // namespace
}  // namespace nmr_deliberation::sim
