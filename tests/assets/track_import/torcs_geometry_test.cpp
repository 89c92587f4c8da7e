// The plan, the centreline and the lap's closing, on the test tracks in tests/data/torcs.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "assets/track_import/torcs_centreline.h"
#include "assets/track_import/torcs_lap_closure.h"
#include "assets/track_import/torcs_profile.h"
#include "assets/track_import/torcs_segments.h"
#include "assets/track_import/torcs_track_xml.h"

namespace redline {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180;
const std::string kDir = std::string(REDLINE_TEST_DATA_DIR) + "/torcs/";

std::vector<TorcsSegmentPlan> plansOf(const std::string& file, TorcsTrackXml* out = nullptr) {
  const Result<TorcsTrackXml> t = loadTorcsTrackXml(kDir + file);
  EXPECT_TRUE(t.ok()) << (t.ok() ? "" : t.error().message());
  if (!t.ok()) return {};
  if (out) *out = t.value();
  return planTorcsSegments(t.value(), resolveTorcsProfiles(t.value()));
}

/// The sample nearest distance s along the lap.
const TorcsCentrelinePoint& at(const std::vector<TorcsCentrelinePoint>& points, double s) {
  std::size_t best = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (std::fabs(points[i].s_m - s) < std::fabs(points[best].s_m - s)) best = i;
  }
  return points[best];
}

TEST(TorcsGeometry, TheRectangleIsItsStraightsAndQuarterCircles) {
  const std::vector<TorcsSegmentPlan> plans = plansOf("rectangle.xml");
  ASSERT_EQ(plans.size(), 8u);
  EXPECT_NEAR(torcsLapLength(plans), 4 * 100 + 2 * kPi * 50, 1e-9);
  EXPECT_DOUBLE_EQ(plans[1].step_curvature_per_m[0], -1.0 / 50);  // Right: clockwise.
  const TorcsClosure c = measureTorcsClosure(plans);
  EXPECT_LT(c.gap_m, 1e-9);
  EXPECT_LT(std::fabs(c.heading_error_rad), 1e-12);
  EXPECT_EQ(c.turns, -1);
  EXPECT_LT(std::fabs(c.z_gap_m), 1e-12);
}

TEST(TorcsGeometry, TheRectanglesCentrelineClimbsAndBanksWhereItsFileSays) {
  const std::vector<TorcsSegmentPlan> plans = plansOf("rectangle.xml");
  const double length = torcsLapLength(plans);
  const int count = static_cast<int>(std::ceil(length / 2.0));
  const Result<std::vector<TorcsCentrelinePoint>> closed = closeTorcsLap(plans, count, {}, "f", 1, "k");
  ASSERT_TRUE(closed.ok()) << closed.error().message();
  const std::vector<TorcsCentrelinePoint>& p = closed.value();
  ASSERT_EQ(static_cast<int>(p.size()), count);
  EXPECT_LE(p[1].s_m - p[0].s_m, 2.0);
  // Every point the same distance from the next, round the lap to the first.
  for (std::size_t i = 0; i < p.size(); ++i) {
    const TorcsCentrelinePoint& a = p[i];
    const TorcsCentrelinePoint& b = p[(i + 1) % p.size()];
    EXPECT_NEAR(std::hypot(b.x_m - a.x_m, b.y_m - a.y_m), length / count, 2e-3) << i;
  }
  // The start: the origin, heading +x; after the first straight and turn, heading −y.
  EXPECT_DOUBLE_EQ(p[0].x_m, 0);
  // Half way down the second straight: (150, −50 − the distance down it), heading −y.
  const TorcsCentrelinePoint& after_t1 = at(p, 100 + 25 * kPi + 50);
  EXPECT_NEAR(after_t1.x_m, 150, 1e-6);
  EXPECT_NEAR(after_t1.y_m, -50 - (after_t1.s_m - 100 - 25 * kPi), 1e-6);
  EXPECT_NEAR(after_t1.heading_rad, -kPi / 2, 1e-9);
  // 5 % up the first straight (one profile step: a straight ramp), and on through the turn.
  const TorcsCentrelinePoint& mid_s1 = at(p, 50);
  EXPECT_NEAR(mid_s1.z_m, 0.05 * mid_s1.s_m, 1e-9);
  const TorcsCentrelinePoint& mid_t1 = at(p, 100 + 12.5 * kPi);
  EXPECT_NEAR(mid_t1.z_m, 0.05 * mid_t1.s_m, 1e-9);
  EXPECT_NEAR(after_t1.z_m, 5 + 0.05 * 25 * kPi, 1e-9);  // Level: grade 0 %.
  // Banked 6° through the second straight, 3° half way round the second turn.
  EXPECT_NEAR(after_t1.banking_rad, 6 * kDeg, 1e-12);
  EXPECT_NEAR(at(p, 200 + 25 * kPi + 12.5 * kPi).banking_rad, std::atan(std::tan(6 * kDeg) / 2), 2e-3);
  // Down to 0 by the end of the third straight, and level from there to the line.
  EXPECT_NEAR(at(p, 300 + 50 * kPi).z_m, 0, 0.2);
  EXPECT_NEAR(at(p, 400 + 75 * kPi).z_m, 0, 1e-9);
  EXPECT_DOUBLE_EQ(p[0].width_m, 10);
}

TEST(TorcsGeometry, FeetAreTorcsFeet) {
  const std::vector<TorcsSegmentPlan> plans = plansOf("rectangle_ft.xml");
  EXPECT_NEAR(torcsLapLength(plans), (4 * 100 + 2 * kPi * 50) * 0.304801, 1e-9);
  const TorcsClosure c = measureTorcsClosure(plans);
  EXPECT_LT(c.gap_m, 1e-9);
  EXPECT_EQ(c.turns, -1);
  EXPECT_DOUBLE_EQ(plans[0].profile.width_m, 30 * 0.304801);
}

TEST(TorcsGeometry, ASpiralsStepsTightenLinearlyAndTurnThroughItsArc) {
  const std::vector<TorcsSegmentPlan> plans = plansOf("spiral.xml");
  const TorcsSegmentPlan& in = plans[1];
  ASSERT_EQ(in.step_curvature_per_m.size(), 10u);
  EXPECT_DOUBLE_EQ(in.step_curvature_per_m.front(), 1.0 / 100);
  EXPECT_DOUBLE_EQ(in.step_curvature_per_m.back(), 1.0 / 50);
  for (int i = 0; i < 10; ++i) EXPECT_NEAR(1 / in.step_curvature_per_m[i], 100 - 50.0 * i / 9, 1e-9);
  double turned = 0;
  for (const double k : in.step_curvature_per_m) turned += k * in.length_m / 10;
  EXPECT_NEAR(turned, kPi / 2, 1e-12);
  // The continuous spiral r(s) linear from 100 m to 50 m over 90° is π/2 · 50 / ln 2 = 113.3 m long;
  // TORCS's ten steps make it within a percent of that.
  EXPECT_NEAR(in.length_m, kPi / 2 * 50 / std::log(2.0), 0.01 * in.length_m);
  const TorcsClosure c = measureTorcsClosure(plans);
  EXPECT_LT(c.gap_m, 1e-9);
  EXPECT_EQ(c.turns, 1);
  EXPECT_LT(std::fabs(c.heading_error_rad), 1e-12);
}

TEST(TorcsGeometry, ASpiralOfOneStepIsTorcssSingleArc) {
  TorcsTrackXml t;
  TorcsSegmentXml s;
  s.type = TorcsSegmentType::Left;
  s.radius_m = TorcsNumber{100, 0};
  s.end_radius_m = TorcsNumber{50, 0};
  s.arc_rad = TorcsNumber{kPi / 2, 0};
  t.segments = {s};
  const std::vector<TorcsSegmentPlan> plans = planTorcsSegments(t, resolveTorcsProfiles(t));
  ASSERT_EQ(plans[0].step_curvature_per_m.size(), 1u);
  EXPECT_DOUBLE_EQ(plans[0].length_m, 75 * kPi / 2);
  EXPECT_NEAR(torcsLapEnd(plans, 0).heading_rad, 0.75 * kPi / 2, 1e-12);
}

TEST(TorcsGeometry, ASmallMissIsSpreadOverTheLap) {
  // The rectangle with its last straight 1 m short (in code, not a file): the lap ends 1 m short.
  TorcsTrackXml t;
  std::vector<TorcsSegmentPlan> plans = plansOf("rectangle.xml", &t);
  t.segments[6].lg_m->si = 99;
  plans = planTorcsSegments(t, resolveTorcsProfiles(t));
  const TorcsClosure c = measureTorcsClosure(plans);
  EXPECT_NEAR(c.gap_m, 1.0, 1e-9);
  const int count = 400;
  const Result<std::vector<TorcsCentrelinePoint>> closed = closeTorcsLap(plans, count, {}, "f", 1, "k");
  ASSERT_TRUE(closed.ok());
  const std::vector<TorcsCentrelinePoint>& p = closed.value();
  // Closed: the last point is one spacing before the first, like every other pair.
  const double spacing = torcsLapLength(plans) / count;
  EXPECT_NEAR(std::hypot(p.back().x_m - p[0].x_m, p.back().y_m - p[0].y_m), spacing, spacing * 0.01);
  // Spread: each point moved by s / L of the miss, the half-way point by half of it.
  const std::vector<TorcsCentrelinePoint> raw = sampleTorcsCentreline(plans, count, 0);
  EXPECT_NEAR(std::hypot(p[count / 2].x_m - raw[count / 2].x_m, p[count / 2].y_m - raw[count / 2].y_m), 0.5, 1e-6);
}

TEST(TorcsGeometry, AHeadingMissIsABendSpreadOverTheLap) {
  TorcsTrackXml t;
  plansOf("rectangle.xml", &t);
  t.segments[7].arc_rad->si = 91 * kDeg;  // One degree too far: ends 0.87 m off, heading 1° off.
  const std::vector<TorcsSegmentPlan> plans = planTorcsSegments(t, resolveTorcsProfiles(t));
  const TorcsClosure c = measureTorcsClosure(plans);
  EXPECT_NEAR(c.heading_error_rad, -1 * kDeg, 1e-12);
  const double length = torcsLapLength(plans);
  const TorcsPose end = torcsLapEnd(plans, -c.heading_error_rad / length);
  EXPECT_NEAR(end.heading_rad, -2 * kPi, 1e-12);  // The bend takes the heading miss off exactly.
  // No kink at the line: the turn between the last chord and the first is what it is on the
  // rectangle that closes by itself (without the bend it would be 1° more).
  const int count = 360;
  auto kinkAtLine = [&](const std::vector<TorcsSegmentPlan>& lap) {
    const Result<std::vector<TorcsCentrelinePoint>> closed = closeTorcsLap(lap, count, {}, "f", 1, "k");
    EXPECT_TRUE(closed.ok());
    const std::vector<TorcsCentrelinePoint>& p = closed.value();
    const double last = std::atan2(p[0].y_m - p.back().y_m, p[0].x_m - p.back().x_m);
    const double first = std::atan2(p[1].y_m - p[0].y_m, p[1].x_m - p[0].x_m);
    return std::remainder(first - last, 2 * kPi);
  };
  EXPECT_NEAR(kinkAtLine(plans), kinkAtLine(plansOf("rectangle.xml")), 0.1 * kDeg);
}

TEST(TorcsGeometry, AHeadingMissWhoseBendLeavesTooLargeAGapIsRefused) {
  TorcsTrackXml t;
  plansOf("rectangle.xml", &t);
  t.segments[7].arc_rad->si = 93 * kDeg;  // 2.6 m and 3° off; 3.7 m off once the heading is closed.
  const std::vector<TorcsSegmentPlan> plans = planTorcsSegments(t, resolveTorcsProfiles(t));
  TorcsClosureLimits limits;
  limits.max_gap_m = 3;
  const Result<std::vector<TorcsCentrelinePoint>> closed = closeTorcsLap(plans, 100, limits, "f", 1, "k");
  ASSERT_FALSE(closed.ok());
  EXPECT_NE(closed.error().got.find("2.62 m from the start"), std::string::npos) << closed.error().message();
  EXPECT_NE(closed.error().got.find("(3.73 m once its heading is closed)"), std::string::npos)
      << closed.error().message();
  limits.max_gap_m = 4;
  EXPECT_TRUE(closeTorcsLap(plans, 100, limits, "f", 1, "k").ok());
}

TEST(TorcsGeometry, ALargeMissIsRefusedNamingTheFileAndTheSegments) {
  TorcsTrackXml t;
  const std::vector<TorcsSegmentPlan> plans = plansOf("bad_unclosed.xml", &t);
  const TorcsClosure c = measureTorcsClosure(plans);
  EXPECT_NEAR(c.gap_m, 10, 1e-9);
  const Result<std::vector<TorcsCentrelinePoint>> closed =
      closeTorcsLap(plans, 100, {}, t.file, t.segments_line, t.segments_key);
  ASSERT_FALSE(closed.ok());
  EXPECT_EQ(closed.error().file, kDir + "bad_unclosed.xml");
  EXPECT_EQ(closed.error().line, 22);
  EXPECT_EQ(closed.error().key, "Main Track/Track Segments");
  EXPECT_NE(closed.error().got.find("10.00 m from the start"), std::string::npos) << closed.error().message();
}

}  // namespace
}  // namespace redline
