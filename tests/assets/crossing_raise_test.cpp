#include "assets/crossing_raise.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "assets/road_crossings.h"
#include "assets/track_builder.h"
#include "assets/track_spec.h"

namespace redline {
namespace {

const Track& raisedTrack() {
  static const Track track =
      buildTrack(loadTrackSpec(std::string(REDLINE_TEST_DATA_DIR) + "/tracks/crossing_2d.toml").value()).value();
  return track;
}

// tests/data/tracks/crossing_2d.csv has no z_m and crosses itself: built, its later pass stands
// at least 6 m over the earlier wherever the two overlap in plan, and no grade is over 6 %.
TEST(CrossingRaise, ATwoDimensionalCrossingBuildsOnABridgeWithGentleRamps) {
  const Centerline& line = raisedTrack().centerline;
  const int n = line.size();
  double least_clearance_m = 1e9;
  int upper = -1, lower = -1;
  for (int i = 0; i < n; ++i) {
    for (int j = i + 50; j < n; ++j) {
      if (n - (j - i) < 50) continue;
      const Vec3 &a = line[i].position, &b = line[j].position;
      if (std::hypot(a.x - b.x, a.y - b.y) > line[i].half_width_m + line[j].half_width_m) continue;
      least_clearance_m = std::min(least_clearance_m, std::fabs(a.z - b.z));
      if (upper < 0) {
        upper = a.z > b.z ? i : j;
        lower = a.z > b.z ? j : i;
      }
    }
  }
  ASSERT_GE(upper, 0) << "the fixture does not cross itself";
  EXPECT_GE(least_clearance_m, kBridgeClearanceM - 1e-6);
  EXPECT_GT(upper, lower) << "the later pass in driving order goes over";
  double steepest = 0;
  for (int i = 0; i < n; ++i) {
    const Vec3 &a = line[i].position, &b = line[i + 1].position;
    steepest = std::max(steepest, std::fabs(b.z - a.z) / std::hypot(b.x - a.x, b.y - a.y));
  }
  EXPECT_LE(steepest, 0.06);
  EXPECT_GT(steepest, 0.03) << "no ramp at all";
}

// On a plain lap with no crossing, nothing moves.
TEST(CrossingRaise, ALapThatDoesNotCrossItselfIsLeftAlone) {
  std::vector<Vec3> circle;
  for (int k = 0; k < 200; ++k) circle.push_back({300 * std::cos(k * 0.0314159), 300 * std::sin(k * 0.0314159), 0});
  const std::vector<Vec3> before = circle;
  EXPECT_TRUE(raiseCrossings(circle, std::vector<double>(200, 12)).empty());
  for (std::size_t i = 0; i < circle.size(); ++i) EXPECT_EQ(circle[i].z, before[i].z);
}

TEST(CrossingRaise, TheRaisedCrossingIsReportedWithItsClearance) {
  // A figure of eight of 5 m steps, crossing at the origin.
  std::vector<Vec3> eight;
  const int n = 500;
  for (int k = 0; k < n; ++k) {
    const double t = 0.5 + 2 * 3.14159265358979323846 * k / n;
    eight.push_back({400 * std::sin(t), 160 * std::sin(2 * t), 0});
  }
  const std::vector<RaisedCrossing> raised = raiseCrossings(eight, std::vector<double>(n, 12));
  ASSERT_EQ(raised.size(), 1u);
  EXPECT_GT(raised[0].later, raised[0].earlier);
  EXPECT_NEAR(raised[0].clearance_m, kBridgeClearanceM, 1e-9);
  EXPECT_NEAR(eight[static_cast<std::size_t>(raised[0].later)].z, kBridgeClearanceM, 1e-9);
  EXPECT_EQ(eight[static_cast<std::size_t>(raised[0].earlier)].z, 0);
}

}  // namespace
}  // namespace redline

namespace redline {
namespace {

// Every pair the plain double loop over all segments finds, as crossingPairs must.
std::vector<std::pair<int, int>> allPairsCrossing(const std::vector<Vec3>& p) {
  const int n = static_cast<int>(p.size());
  const auto side = [](const Vec3& a, const Vec3& b, const Vec3& c) {
    return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
  };
  std::vector<std::pair<int, int>> out;
  for (int i = 0; i < n; ++i) {
    for (int j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;
      const Vec3 &p0 = p[static_cast<std::size_t>(i)], &p1 = p[static_cast<std::size_t>((i + 1) % n)];
      const Vec3 &q0 = p[static_cast<std::size_t>(j)], &q1 = p[static_cast<std::size_t>((j + 1) % n)];
      const double d1 = side(q0, q1, p0), d2 = side(q0, q1, p1), d3 = side(p0, p1, q0), d4 = side(p0, p1, q1);
      if (((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0)) && d1 != 0 && d2 != 0 && d3 != 0 && d4 != 0) {
        out.emplace_back(i, j);
      }
    }
  }
  return out;
}

TEST(CrossingPairs, TheSweepFindsWhatEveryPairTestedFinds) {
  // Random walks (many crossings, segments of every slope, a few far-flung points) and a
  // figure eight: the same pairs in the same order as the double loop.
  std::uint32_t state = 12345;
  const auto uniform = [&state] {
    state = state * 1664525u + 1013904223u;
    return static_cast<double>(state >> 8) / static_cast<double>(1u << 24);
  };
  for (int walk = 0; walk < 20; ++walk) {
    std::vector<Vec3> p;
    Vec3 at{0, 0, 0};
    const int n = 50 + 15 * walk;
    for (int i = 0; i < n; ++i) {
      const double far = uniform() < 0.02 ? 200.0 : 10.0;
      at = {at.x + far * (uniform() - 0.5), at.y + far * (uniform() - 0.5), 0};
      p.push_back(at);
    }
    const auto expected = allPairsCrossing(p);
    EXPECT_EQ(crossingPairs(p), expected) << "walk " << walk;
    if (walk == 19) {
      EXPECT_GT(expected.size(), 20u) << "the walks cross themselves often";
    }
  }
  std::vector<Vec3> eight;
  for (int i = 0; i < 400; ++i) {
    const double t = 2 * 3.14159265358979 * i / 400;
    eight.push_back({200 * std::sin(t), 100 * std::sin(2 * t), 0});
  }
  EXPECT_EQ(crossingPairs(eight), allPairsCrossing(eight));
  EXPECT_EQ(crossingPairs(eight).size(), 1u);
}

}  // namespace
}  // namespace redline
