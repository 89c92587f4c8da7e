#include "input/axis_curve.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

namespace redline {
namespace {

TEST(AxisCurve, DeadzoneReadsZeroAndTheLiveRangeStartsFromZero) {
  AxisSettings s;
  s.deadzone = 0.1;
  EXPECT_EQ(shapeCentredAxis(0.05, s), 0.0);
  EXPECT_EQ(shapeCentredAxis(-0.1, s), 0.0);
  // Just past the deadzone the output is small, not a step to 0.1.
  EXPECT_NEAR(shapeCentredAxis(0.11, s), 0.01 / 0.9, 1e-9);
  EXPECT_NEAR(shapeCentredAxis(0.55, s), 0.5, 1e-9);
  EXPECT_NEAR(shapeCentredAxis(-0.55, s), -0.5, 1e-9);
  EXPECT_EQ(shapeCentredAxis(1.0, s), 1.0);
}

TEST(AxisCurve, SaturationReachesFullBeforeTheEnd) {
  AxisSettings s;
  s.deadzone = 0.0;
  s.saturation = 0.8;
  EXPECT_EQ(shapeCentredAxis(0.8, s), 1.0);
  EXPECT_EQ(shapeCentredAxis(0.95, s), 1.0);
  EXPECT_NEAR(shapeCentredAxis(0.4, s), 0.5, 1e-9);
  EXPECT_EQ(shapeCentredAxis(-3.0, s), -1.0);  // Out of range clamps.
}

TEST(AxisCurve, GammaAboveOneIsFinerNearTheCentreAndKeepsTheEnds) {
  AxisSettings s;
  s.deadzone = 0.0;
  s.gamma = 2.0;
  EXPECT_NEAR(shapeCentredAxis(0.5, s), 0.25, 1e-9);
  EXPECT_NEAR(shapeCentredAxis(-0.5, s), -0.25, 1e-9);
  EXPECT_EQ(shapeCentredAxis(1.0, s), 1.0);
}

TEST(AxisCurve, InversionFlipsCentredAxesAndPedals) {
  AxisSettings s;
  s.deadzone = 0.0;
  s.inverted = true;
  EXPECT_NEAR(shapeCentredAxis(0.3, s), -0.3, 1e-9);
  EXPECT_NEAR(shapePedal(0.0, s), 1.0, 1e-9);
  EXPECT_NEAR(shapePedal(1.0, s), 0.0, 1e-9);
}

TEST(AxisCurve, PedalDeadzoneAtRestAndNaNReadsZero) {
  AxisSettings s;
  s.deadzone = 0.05;
  EXPECT_EQ(shapePedal(0.04, s), 0.0);
  EXPECT_NEAR(shapePedal(0.525, s), 0.5, 1e-9);
  EXPECT_EQ(shapePedal(std::numeric_limits<double>::quiet_NaN(), s), 0.0);
  EXPECT_EQ(shapeCentredAxis(std::numeric_limits<double>::quiet_NaN(), s), 0.0);
}

}  // namespace
}  // namespace redline
