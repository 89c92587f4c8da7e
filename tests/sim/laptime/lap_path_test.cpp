#include "sim/laptime/lap_path.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/units.h"

namespace redline {
namespace {

// A circle of radius 100 m rising and falling 5 m twice round: z = 5·sin 2θ.
Centerline hillyCircle() {
  std::vector<Vec3> points;
  const int n = 1000;
  for (int i = 0; i < n; ++i) {
    const double t = 2 * units::kPi * i / n;
    points.push_back({100 * std::cos(t), 100 * std::sin(t), 5 * std::sin(2 * t)});
  }
  return Centerline(points, 6.0, std::vector<double>(n, -0.05));
}

TEST(LapPath, FromTheCentrelineKeepsItsShapeAndSlopes) {
  const Centerline line = hillyCircle();
  const LapPath path = lapPathFromCenterline(line);
  ASSERT_TRUE(checkLapPath(path));
  ASSERT_EQ(path.size(), 1000);
  EXPECT_NEAR(path.length(), 2 * units::kPi * 100, 0.01);
  double climb = 0, max_grade = 0;
  for (int i = 0; i < path.size(); ++i) {
    const auto k = static_cast<std::size_t>(i);
    EXPECT_NEAR(path.curvature[k], 0.01, 1e-4);  // The centerline divides by the 3-D span: up to 0.5 % low.
    EXPECT_DOUBLE_EQ(path.banking_rad[k], -0.05);
    climb += path.grade[k] * path.step_m[k];
    max_grade = std::max(max_grade, std::fabs(path.grade[k]));
  }
  EXPECT_NEAR(climb, 0, 1e-9);  // A lap ends where it starts.
  // dz/ds = 5·2·cos 2θ / 100 at most 0.1; d²z/ds² = −5·4·sin 2θ / 100² at most 0.002.
  EXPECT_NEAR(max_grade, 0.1, 1e-3);
  EXPECT_NEAR(path.vertical_curvature[125], -0.002, 1e-5);  // θ = π/4, the crest.
}

TEST(LapPath, FromTheRacingLineFollowsItIndexForIndex) {
  const Centerline line = hillyCircle();
  const RacingLine racing = computeRacingLine(line, 1.0, 200);
  const LapPath path = lapPathFromRacingLine(racing, line);
  ASSERT_TRUE(checkLapPath(path));
  EXPECT_EQ(path.curvature, racing.curvature);
  EXPECT_EQ(path.step_m, racing.step_m);
  EXPECT_EQ(path.banking_rad.size(), racing.points.size());
}

TEST(LapPath, BadShapesNameTheirField) {
  LapPath path;
  path.curvature = {0, 0, 0};
  path.step_m = {1, 1};
  const Result<bool> short_steps = checkLapPath(path);
  ASSERT_FALSE(short_steps);
  EXPECT_NE(short_steps.error().message().find("step_m"), std::string::npos);
  path.step_m = {1, -1, 1};
  const Result<bool> negative = checkLapPath(path);
  ASSERT_FALSE(negative);
  EXPECT_NE(negative.error().message().find("step_m[1]"), std::string::npos);
  path.step_m = {1, 1, 1};
  EXPECT_TRUE(checkLapPath(path));
  path.closed = false;
  path.start_speed_mps = -3;
  EXPECT_FALSE(checkLapPath(path));
}

}  // namespace
}  // namespace redline
