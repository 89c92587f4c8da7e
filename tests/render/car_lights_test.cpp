#include "render/car_lights.h"

#include <gtest/gtest.h>

namespace redline {
namespace {

TEST(CarLights, TheStopLightsComeOnWithTheBrakePedal) {
  VehicleState s;
  s.gear = 3;
  EXPECT_FLOAT_EQ(carLightLevels(s).tail, kTailRunningShare);  // Running light only.
  s.brake_input = 0.04;                                          // Inside the switch's free play.
  EXPECT_FLOAT_EQ(carLightLevels(s).tail, kTailRunningShare);
  s.brake_input = 0.3;
  EXPECT_FLOAT_EQ(carLightLevels(s).tail, 1.0f);
  s.brake_input = 1.0;
  EXPECT_FLOAT_EQ(carLightLevels(s).tail, 1.0f);
  EXPECT_GT(carLightLevels(s).tail, 4 * kTailRunningShare);  // Far brighter than the tail light.
  s.brake_input = 0;
  EXPECT_FLOAT_EQ(carLightLevels(s).tail, kTailRunningShare);
}

TEST(CarLights, TheReverseLightsOnlyInReverse) {
  VehicleState s;
  for (const int gear : {0, 1, 6}) {
    s.gear = gear;
    EXPECT_FLOAT_EQ(carLightLevels(s).reverse, 0.0f) << "gear " << gear;
  }
  s.gear = -1;
  EXPECT_FLOAT_EQ(carLightLevels(s).reverse, 1.0f);
  EXPECT_FLOAT_EQ(carLightLevels(s).head, 1.0f);
}

TEST(CarLights, TheLevelOfDetailFollowsThePresetAndTheDistance) {
  EXPECT_EQ(carDetailLevel(QualityPreset::Low, 5), 2);
  EXPECT_EQ(carDetailLevel(QualityPreset::Medium, 5), 1);
  EXPECT_EQ(carDetailLevel(QualityPreset::High, 5), 0);
  EXPECT_EQ(carDetailLevel(QualityPreset::Ultra, 5), 0);
  EXPECT_EQ(carDetailLevel(QualityPreset::High, 30), 1);
  EXPECT_EQ(carDetailLevel(QualityPreset::High, 80), 2);
  EXPECT_EQ(carDetailLevel(QualityPreset::Medium, 80), 2);
  EXPECT_EQ(carDetailLevel(QualityPreset::Low, 1000), 2);
}

}  // namespace
}  // namespace redline
