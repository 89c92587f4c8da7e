#include "assets/track_import/torcs_profile.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace redline {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

TorcsSegmentXml straight(double lg_m) {
  TorcsSegmentXml s;
  s.type = TorcsSegmentType::Straight;
  s.lg_m = TorcsNumber{lg_m, 0};
  return s;
}

TorcsNumber n(double v) { return {v, 0}; }

TorcsTrackXml track(std::vector<TorcsSegmentXml> segments, double width_m = 10) {
  TorcsTrackXml t;
  t.width_m = width_m;
  t.segments = std::move(segments);
  return t;
}

TEST(TorcsProfile, ASegmentsOwnWidthHoldsForItAlone) {
  std::vector<TorcsSegmentXml> s = {straight(100), straight(100), straight(100)};
  s[1].width_m = n(16);
  s[1].banking_end_rad = n(5 * kDeg);
  const std::vector<TorcsSegmentProfile> p = resolveTorcsProfiles(track(s, 10));
  EXPECT_DOUBLE_EQ(p[0].width_m, 10);
  EXPECT_DOUBLE_EQ(p[1].width_m, 16);
  EXPECT_NEAR(p[1].left.z1_m, std::tan(5 * kDeg) * 8, 1e-12);  // Its edges are its own width apart.
  EXPECT_DOUBLE_EQ(p[2].width_m, 10);
}

TEST(TorcsProfile, HermiteMeetsItsEndsAndSlopes) {
  const TorcsEdgeProfile e{1.0, 3.0, 0.5, -0.25};
  EXPECT_DOUBLE_EQ(e.at(0), 1.0);
  EXPECT_DOUBLE_EQ(e.at(1), 3.0);
  const double h = 1e-6;
  EXPECT_NEAR((e.at(h) - e.at(0)) / h, 0.5, 1e-5);
  EXPECT_NEAR((e.at(1) - e.at(1 - h)) / h, -0.25, 1e-5);
}

TEST(TorcsProfile, AGradeHoldsUntilAnotherOrAnEndHeight) {
  std::vector<TorcsSegmentXml> s = {straight(100), straight(50), straight(20), straight(10)};
  s[0].grade = n(0.05);
  s[2].z_end_m = n(2.0);
  const std::vector<TorcsSegmentProfile> p = resolveTorcsProfiles(track(s));
  EXPECT_DOUBLE_EQ(p[0].left.z1_m, 5.0);
  EXPECT_DOUBLE_EQ(p[1].left.z0_m, 5.0);
  EXPECT_DOUBLE_EQ(p[1].left.z1_m, 7.5);   // Still 5 %.
  EXPECT_DOUBLE_EQ(p[2].right.z1_m, 2.0);  // The end height given.
  EXPECT_DOUBLE_EQ(p[3].left.z1_m, 2.5);   // The grade again: only an end height stops it once.
}

TEST(TorcsProfile, WithoutAGradeTheRoadKeepsItsHeight) {
  std::vector<TorcsSegmentXml> s = {straight(100), straight(50)};
  s[0].z_end_m = n(4.0);
  const std::vector<TorcsSegmentProfile> p = resolveTorcsProfiles(track(s));
  EXPECT_DOUBLE_EQ(p[1].left.z0_m, 4.0);
  EXPECT_DOUBLE_EQ(p[1].left.z1_m, 4.0);
}

TEST(TorcsProfile, BankingRaisesTheLeftEdgeAndCarriesOn) {
  std::vector<TorcsSegmentXml> s = {straight(100), straight(100), straight(100)};
  s[0].banking_end_rad = n(10 * kDeg);
  s[2].z_end_m = n(0);  // A given end height is a level cross section unless banked.
  const std::vector<TorcsSegmentProfile> p = resolveTorcsProfiles(track(s, 8));
  const double dz = std::tan(10 * kDeg) * 4;
  EXPECT_DOUBLE_EQ(p[0].left.z0_m, 0);
  EXPECT_NEAR(p[0].left.z1_m, dz, 1e-12);
  EXPECT_NEAR(p[0].right.z1_m, -dz, 1e-12);
  EXPECT_NEAR(p[1].left.z0_m, dz, 1e-12);  // Carried on: the edges start where they ended...
  EXPECT_NEAR(p[1].left.z1_m, dz, 1e-12);  // ...and, with nothing given, end there too.
  EXPECT_NEAR(p[2].left.z1_m, 0, 1e-12);
  EXPECT_NEAR(p[2].right.z1_m, 0, 1e-12);
}

TEST(TorcsProfile, EdgeHeightsGiveBankingAndCentre) {
  std::vector<TorcsSegmentXml> s = {straight(100)};
  s[0].z_start_left_m = n(1.0);
  s[0].z_start_right_m = n(0.0);
  const std::vector<TorcsSegmentProfile> p = resolveTorcsProfiles(track(s, 10));
  EXPECT_NEAR(p[0].left.z0_m, 1.0, 1e-12);
  EXPECT_NEAR(p[0].right.z0_m, 0.0, 1e-12);
  EXPECT_NEAR(p[0].left.z1_m, 0.0, 1e-12);  // Ends at the previous (start) heights: 0 and 0.
}

TEST(TorcsProfile, StepsComeFromTheStepLengthTheSegmentsOrTheMainTracks) {
  std::vector<TorcsSegmentXml> s = {straight(100), straight(100), straight(100)};
  s[1].profile_steps_length_m = n(30);
  s[2].profile_steps = n(4);
  TorcsTrackXml t = track(s);
  t.profile_steps_length_m = 8;
  const std::vector<TorcsSegmentProfile> p = resolveTorcsProfiles(t);
  EXPECT_EQ(p[0].steps, 13);  // 100 / 8 + 1, TORCS's count.
  EXPECT_EQ(p[1].steps, 4);   // 100 / 30 + 1.
  EXPECT_EQ(p[2].steps, 4);
  t.profile_steps_length_m = 0;
  EXPECT_EQ(resolveTorcsProfiles(t)[0].steps, 1);
}

TEST(TorcsProfile, SplineSlopesInheritAndLinearSetsTheNext) {
  std::vector<TorcsSegmentXml> s = {straight(100), straight(100), straight(50)};
  s[0].z_end_m = n(10);
  s[0].tangent_end = n(0.1);
  s[1].z_end_m = n(10);
  s[1].profile_linear = true;  // Level: slope 0 from here on.
  const std::vector<TorcsSegmentProfile> p = resolveTorcsProfiles(track(s));
  EXPECT_DOUBLE_EQ(p[0].left.t0_m, 0);
  EXPECT_DOUBLE_EQ(p[0].left.t1_m, 0.1 * 100);
  EXPECT_DOUBLE_EQ(p[1].left.t0_m, 0);  // Linear: its own slope (level), not the inherited 10 %.
  EXPECT_DOUBLE_EQ(p[2].left.t0_m, 0);
  EXPECT_DOUBLE_EQ(p[2].left.t1_m, 0);
}

TEST(TorcsProfile, ASplinesSlopesAreThePreviousEndSlopeWhereNotGiven) {
  std::vector<TorcsSegmentXml> s = {straight(100), straight(40)};
  s[0].tangent_end = n(0.1);
  const std::vector<TorcsSegmentProfile> p = resolveTorcsProfiles(track(s));
  EXPECT_DOUBLE_EQ(p[1].left.t0_m, 0.1 * 40);
  EXPECT_DOUBLE_EQ(p[1].right.t1_m, 0.1 * 40);
}

TEST(TorcsProfile, HeightsAreTheCurveAtTheStepsEndsStraightBetween) {
  std::vector<TorcsSegmentXml> s = {straight(100)};
  s[0].z_end_m = n(10);
  s[0].profile_steps = n(4);
  const std::vector<TorcsSegmentProfile> p = resolveTorcsProfiles(track(s));
  // Zero end slopes: z(t) = 10 (3t² − 2t³).
  auto curve = [](double t) { return 10 * (3 * t * t - 2 * t * t * t); };
  EXPECT_NEAR(p[0].leftAt(0.25), curve(0.25), 1e-12);
  EXPECT_NEAR(p[0].leftAt(0.5), 5.0, 1e-12);
  EXPECT_NEAR(p[0].leftAt(0.375), (curve(0.25) + curve(0.5)) / 2, 1e-12);
  EXPECT_NEAR(p[0].rightAt(1.0), 10.0, 1e-12);
}

}  // namespace
}  // namespace redline
