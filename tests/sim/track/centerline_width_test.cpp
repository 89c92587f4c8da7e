// A value carried along the closed spline (the road's width) and a centre line with a half
// width per point.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "sim/track/centerline.h"
#include "sim/track/spline.h"

namespace redline {
namespace {

const std::vector<Vec3> kSquare = {{0, 0, 0}, {400, 0, 0}, {400, 400, 0}, {0, 400, 0}};

}  // namespace

TEST(SplineValues, EachControlPointsValueIsItsSegmentsFirstSample) {
  const std::vector<double> v = {10, 20, 14, 8};
  const std::vector<double> s = sampleClosedValues(v, 16);
  ASSERT_EQ(s.size(), 64u);
  for (std::size_t i = 0; i < v.size(); ++i) EXPECT_DOUBLE_EQ(s[16 * i], v[i]);
}

TEST(SplineValues, AStepDoesNotOvershoot) {
  const std::vector<double> v = {10, 10, 30, 30, 10, 10};
  for (double x : sampleClosedValues(v, 32)) {
    EXPECT_GE(x, 10.0);
    EXPECT_LE(x, 30.0);
  }
}

TEST(SplineValues, ResampledValuesBelongToTheResampledPoints) {
  // The value is the x coordinate itself: resampled, each value must equal its point's x.
  const std::vector<Vec3> dense = sampleClosedSpline(kSquare, 32);
  std::vector<double> x;
  for (const Vec3& p : dense) x.push_back(p.x);
  const std::vector<Vec3> even = resampleClosed(dense, 500);
  const std::vector<double> values = resampleClosedValues(dense, x, 500);
  ASSERT_EQ(values.size(), even.size());
  for (std::size_t i = 0; i < even.size(); ++i) EXPECT_NEAR(values[i], even[i].x, 1e-9);
}

TEST(CenterlineWidth, EachPointKeepsItsOwnHalfWidth) {
  const std::vector<Vec3> even = resampleClosed(sampleClosedSpline(kSquare, 32), 200);
  std::vector<double> half(200);
  for (std::size_t i = 0; i < half.size(); ++i) half[i] = 4 + 0.01 * static_cast<double>(i);
  const Centerline line(even, half);
  for (int i = 0; i < line.size(); ++i) EXPECT_EQ(line[i].half_width_m, half[static_cast<std::size_t>(i)]);
  const Centerline one(even, 6.0);
  for (int i = 0; i < one.size(); ++i) EXPECT_EQ(one[i].half_width_m, 6.0);
}

}  // namespace redline
