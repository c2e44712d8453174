#include "nmr_deliberation/sim/resources.h"

#include <gtest/gtest.h>

namespace nmr_deliberation::sim {
namespace {

Resources MakeResources() {
  return Resources({"home", "boat", "t1_start"}, "home",
                   VerticalMode::kSurface);
}

TEST(ResourcesTest, ElevenResourcesWithTheReadmeNamesAndInitialStates) {
  const Resources resources = MakeResources();
  const auto snapshot = resources.Snapshot();
  const std::vector<std::pair<std::string, std::string>> expected = {
      {"gps", "not_captured"},
      {"usbl", "not_captured"},
      {"localization", "imprecise"},
      {"camera", "off"},
      {"vertical_mode", "surface"},
      {"motors", "idle"},
      {"temperature_sensor", "ok"},
      {"pressure_sensor", "ok"},
      {"leak_sensor", "ok"},
      {"water_ingress", "dry"},
      {"place", "home"},
  };
  EXPECT_EQ(snapshot, expected);
  for (ResourceId id : kAllResources) {
    EXPECT_EQ(ResourceFromName(ResourceName(id)), id);
  }
  EXPECT_FALSE(ResourceFromName("sonar").has_value());
}

TEST(ResourcesTest, CameraFailureIsFinal) {
  Resources resources = MakeResources();
  auto& camera = resources.camera();
  EXPECT_TRUE(camera.TransitionTo(CameraState::kOn).ok());
  EXPECT_TRUE(camera.TransitionTo(CameraState::kOff).ok());
  EXPECT_TRUE(camera.TransitionTo(CameraState::kFailure).ok());
  const auto refused = camera.TransitionTo(CameraState::kOn);
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.error().message,
            "camera: failure -> on is not an allowed transition");
  EXPECT_EQ(camera.state(), CameraState::kFailure);
}

TEST(ResourcesTest, VerticalModeFollowsTheDiveCycle) {
  using V = VerticalMode;
  EXPECT_TRUE(IsAllowedTransition(V::kSurface, V::kDiving));
  EXPECT_TRUE(IsAllowedTransition(V::kDiving, V::kUnderwater));
  EXPECT_TRUE(IsAllowedTransition(V::kUnderwater, V::kSurfacing));
  EXPECT_TRUE(IsAllowedTransition(V::kSurfacing, V::kSurface));
  EXPECT_TRUE(IsAllowedTransition(V::kDiving, V::kSurfacing));
  EXPECT_TRUE(IsAllowedTransition(V::kSurfacing, V::kUnderwater));
  EXPECT_FALSE(IsAllowedTransition(V::kSurface, V::kUnderwater));
  EXPECT_FALSE(IsAllowedTransition(V::kUnderwater, V::kSurface));
  EXPECT_FALSE(IsAllowedTransition(V::kUnderwater, V::kDiving));
  EXPECT_FALSE(IsAllowedTransition(V::kSurface, V::kSurfacing));
}

TEST(ResourcesTest, MotorsSensorsAndWaterIngressFailuresAreFinal) {
  EXPECT_TRUE(IsAllowedTransition(MotorsState::kIdle, MotorsState::kRunning));
  EXPECT_TRUE(IsAllowedTransition(MotorsState::kRunning, MotorsState::kIdle));
  EXPECT_TRUE(
      IsAllowedTransition(MotorsState::kRunning, MotorsState::kFailure));
  EXPECT_FALSE(IsAllowedTransition(MotorsState::kFailure, MotorsState::kIdle));
  EXPECT_FALSE(IsAllowedTransition(SensorState::kFailure, SensorState::kOk));
  EXPECT_FALSE(IsAllowedTransition(WaterIngressState::kDetected,
                                   WaterIngressState::kDry));
  EXPECT_TRUE(
      IsAllowedTransition(CaptureState::kCaptured, CaptureState::kNotCaptured));
  EXPECT_TRUE(IsAllowedTransition(LocalizationState::kImprecise,
                                  LocalizationState::kPrecise));
}

TEST(ResourcesTest, SensorByResourceId) {
  Resources resources = MakeResources();
  ASSERT_NE(resources.sensor(ResourceId::kLeakSensor), nullptr);
  EXPECT_TRUE(resources.sensor(ResourceId::kLeakSensor)
                  ->TransitionTo(SensorState::kFailure)
                  .ok());
  EXPECT_EQ(resources.StateOf(ResourceId::kLeakSensor), "failure");
  EXPECT_EQ(resources.sensor(ResourceId::kCamera), nullptr);
}

TEST(ResourcesTest, PlaceGoesThroughInTransit) {
  Resources resources = MakeResources();
  PlaceMachine& place = resources.place();
  const auto jump = place.TransitionTo("boat");
  ASSERT_FALSE(jump.ok());
  EXPECT_EQ(jump.error().message,
            "place: home -> boat is not an allowed transition");
  EXPECT_TRUE(place.TransitionTo("in_transit").ok());
  EXPECT_FALSE(place.TransitionTo("nowhere").ok());
  EXPECT_TRUE(place.TransitionTo("boat").ok());
  EXPECT_EQ(resources.StateOf(ResourceId::kPlace), "boat");
}

}  // namespace
}  // namespace nmr_deliberation::sim
