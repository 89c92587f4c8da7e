// A TUMFTM file as the road: the middle of the road where the widths differ, the mean half
// width, a circle kept a circle by the smoothing, and noise taken out of the curvature.

#include "assets/tumftm_road.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "assets/track_builder.h"

namespace redline {
namespace {

// `count` rows anticlockwise round a circle of `radius_m`, `right_m` and `left_m` of road either
// side; each point moved radially by up to `noise_m` (uniform, fixed seed).
TumftmCsv circle(int count, double radius_m, double right_m, double left_m, double noise_m = 0) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> jitter(-noise_m, noise_m);
  TumftmCsv csv;
  for (int i = 0; i < count; ++i) {
    const double a = 2 * M_PI * i / count;
    const double r = radius_m + (noise_m > 0 ? jitter(random) : 0.0);
    csv.rows.push_back({r * std::cos(a), r * std::sin(a), right_m, left_m, 0, 0});
  }
  return csv;
}

Track built(const TumftmCsv& csv, const TumftmSmoothing& smoothing = {}) {
  const RoadControls controls = tumftmRoad(csv, smoothing);
  TrackSpec spec;
  spec.file = "circle";
  spec.points = controls.points;
  spec.widths_m = controls.widths_m;
  const Result<Track> track = buildTrack(spec);
  EXPECT_TRUE(track.ok()) << track.error().message();
  return track.ok() ? track.value() : Track{};
}

double radiusAt(const CenterlinePoint& p) { return std::hypot(p.position.x, p.position.y); }

}  // namespace

TEST(TumftmRoad, TheMiddleOfTheRoadIsHalfTheWidthsDifferenceToTheLeft) {
  // Anticlockwise, left is inward: 3 m right and 7 m left of radius 100 puts the middle at 98.
  std::vector<Vec3> middle;
  std::vector<double> widths;
  tumftmMiddle(circle(200, 100, 3, 7).rows, middle, widths);
  for (std::size_t i = 0; i < middle.size(); ++i) {
    EXPECT_NEAR(std::hypot(middle[i].x, middle[i].y), 98.0, 1e-9);
    EXPECT_EQ(widths[i], 10.0);
  }
}

TEST(TumftmRoad, TheBuiltRoadIsCentredThereWithTheMeanHalfWidth) {
  const Track track = built(circle(200, 100, 3, 7));
  ASSERT_EQ(track.centerline.size(), kCenterlinePoints);
  for (int i = 0; i < track.centerline.size(); ++i) {
    EXPECT_NEAR(radiusAt(track.centerline[i]), 98.0, 0.02) << i;
    EXPECT_NEAR(track.centerline[i].half_width_m, 5.0, 1e-9) << i;
  }
}

TEST(TumftmRoad, SmoothingKeepsACircleItsSize) {
  // Taubin's filter does not shrink what it smooths, as repeated averaging would: 20 plain passes
  // of v += ½Δv at 5 m spacing pull a circle of radius 40 m in by 20 · ½ · 40 (1 − cos(5/40)) ≈
  // 3 m. What is left is the spline's own error between control points 5 m apart (~1 cm).
  const Track track = built(circle(126, 40, 5, 5));
  for (int i = 0; i < track.centerline.size(); i += 10) EXPECT_NEAR(radiusAt(track.centerline[i]), 40.0, 0.03);
}

TEST(TumftmRoad, SmoothingTakesNoiseOutOfTheCurvature) {
  // GPS-like noise of ±5 cm at 5 m spacing round a 300 m radius (curvature 1/300).
  const TumftmCsv noisy = circle(377, 300, 5, 5, 0.05);
  TumftmSmoothing none;
  none.passes = 0;
  const auto worst = [](const Track& t) {
    double w = 0;
    for (int i = 0; i < t.centerline.size(); ++i) w = std::max(w, std::fabs(t.centerline[i].curvature - 1.0 / 300));
    return w;
  };
  const double raw = worst(built(noisy, none));
  const double smoothed = worst(built(noisy));
  EXPECT_LT(smoothed, 0.25 * raw) << "raw " << raw << " smoothed " << smoothed;
}

TEST(TumftmRoad, ARepeatedFirstPointIsDropped) {
  TumftmCsv csv = circle(50, 100, 5, 5);
  csv.rows.push_back(csv.rows.front());
  const RoadControls c = tumftmRoad(csv);
  const Track track = built(csv);
  EXPECT_NEAR(track.centerline.length(), 2 * M_PI * 100, 2.0);
}

}  // namespace redline
