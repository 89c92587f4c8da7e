#include "sim/ai/racing_line.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "assets/track_builder.h"
#include "assets/track_spec.h"
#include "test_track.h"

namespace redline {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kStep_m = 2.0;

// A closed loop drawn as straights and left arcs, sampled every kStep_m.
struct Pen {
  std::vector<Vec3> points;
  double x = 0, y = 0, heading = 0;
  void straight(double length_m) {
    const int k = static_cast<int>(std::lround(length_m / kStep_m));
    for (int i = 0; i < k; ++i) {
      points.push_back({x, y, 0});
      x += kStep_m * std::cos(heading);
      y += kStep_m * std::sin(heading);
    }
  }
  void arc(double radius_m, double angle_rad) {
    const int k = static_cast<int>(std::lround(radius_m * std::abs(angle_rad) / kStep_m));
    const double dh = angle_rad / k;
    for (int i = 0; i < k; ++i) {
      points.push_back({x, y, 0});
      // A chord of the arc: heading at its middle.
      const double chord = 2 * radius_m * std::sin(std::abs(dh) / 2);
      x += chord * std::cos(heading + dh / 2);
      y += chord * std::sin(heading + dh / 2);
      heading += dh;
    }
  }
};

// A square of four 200 m straights and four 90° left corners of radius 20 m: index of each
// corner's middle returned through `apex`.
Centerline roundedSquare(double half_width_m, std::vector<int>* apex = nullptr) {
  Pen pen;
  for (int c = 0; c < 4; ++c) {
    pen.straight(200);
    const int start = static_cast<int>(pen.points.size());
    pen.arc(20, kPi / 2);
    if (apex) apex->push_back((start + static_cast<int>(pen.points.size())) / 2);
  }
  return Centerline(pen.points, half_width_m);
}

double maxAbsCurvature(const RacingLine& r, int from, int to) {
  double m = 0;
  for (int i = from; i < to; ++i) m = std::max(m, std::abs(r.curvature[static_cast<std::size_t>(i)]));
  return m;
}

TEST(RacingLine, NeverLeavesTheRoadLessItsMargin) {
  const Centerline c = roundedSquare(6);
  const RacingLine r = computeRacingLine(c, 2);
  for (int i = 0; i < c.size(); ++i) EXPECT_LE(std::abs(r.offset_m[static_cast<std::size_t>(i)]), 4 + 1e-9) << i;
}

// Out–in–out: each corner's apex at the inner edge (left: positive offset), the line on the
// outside well before and after it, and its radius well above the centre's 20 m.
TEST(RacingLine, NinetyDegreeCornerIsOutInOut) {
  std::vector<int> apex;
  const Centerline c = roundedSquare(6, &apex);
  const RacingLine r = computeRacingLine(c, 2);
  for (int a : apex) {
    EXPECT_NEAR(r.offset_m[static_cast<std::size_t>(a)], 4, 0.05) << "apex at " << a;
    // 30 m before the corner begins (~10 m arc + 30 m straight back from the middle) it is outside.
    EXPECT_LT(r.offset_m[static_cast<std::size_t>(c.wrap(a - 28))], -3.0) << "entry of " << a;
    EXPECT_LT(r.offset_m[static_cast<std::size_t>(c.wrap(a + 28))], -3.0) << "exit of " << a;
    // Less curved than the centre's 20 m. (Not a circle of constant radius: Σκ² is a thin
    // beam's bending energy, and a beam pressed on a point bends most there, so κ peaks at the
    // apex and falls off either side of it.)
    EXPECT_LT(std::abs(r.curvature[static_cast<std::size_t>(a)]), 1.0 / 20) << "corner " << a;
  }
}

// The middle of a 200 m straight between two corners stays straight.
TEST(RacingLine, StraightStaysStraight) {
  std::vector<int> apex;
  const Centerline c = roundedSquare(6, &apex);
  const RacingLine r = computeRacingLine(c, 2);
  const int mid = (apex[0] + apex[1]) / 2;
  EXPECT_LT(maxAbsCurvature(r, mid - 10, mid + 10), 1e-4);
}

// A chicane whose jog fits inside the usable road: the line goes straight through it.
TEST(RacingLine, ChicaneIsStraightenedWhenTheRoadAllows) {
  Pen pen;
  pen.straight(100);
  const int chicane_from = static_cast<int>(pen.points.size());
  // A bump 2.4 m to the right and back over 48 m (bends of radius 60 m, ±0.2 rad), towards the
  // outside of this left-handed loop, where the line runs along the straight.
  const double turn = -0.2;
  pen.arc(60, turn);
  pen.arc(60, -2 * turn);
  pen.arc(60, turn);
  const int chicane_to = static_cast<int>(pen.points.size());
  pen.straight(100);
  const double bottom_m = pen.x;  // The top straight matches it, so that the loop closes.
  pen.arc(40, kPi / 2);
  pen.straight(60);
  pen.arc(40, kPi / 2);
  pen.straight(bottom_m);
  pen.arc(40, kPi / 2);
  pen.straight(60);
  pen.arc(40, kPi / 2);
  const Centerline c(pen.points, 7.0);
  const RacingLine r = computeRacingLine(c, 2);
  const RacingLine centre = computeRacingLine(c, 7.0);  // No room: the centre itself.
  ASSERT_GT(maxAbsCurvature(centre, chicane_from, chicane_to), 1.0 / 80);
  EXPECT_LT(maxAbsCurvature(r, chicane_from, chicane_to), 1.0 / 400);
}

// What the old relaxation settled on is a feasible line too, so the minimum's energy is no
// higher; on the shipped and test tracks it is clearly lower.
TEST(RacingLine, LessCurvatureEnergyThanTheShortestPath) {
  const Centerline square = roundedSquare(6);
  EXPECT_LT(curvatureEnergy(computeRacingLine(square, 2)), 0.9 * curvatureEnergy(shortestPathLine(square, 2)));
  std::vector<const Centerline*> lines{&test::shortLoop().centerline};
  std::vector<Track> shipped;
  for (const char* name : {"greeble_city", "hill_circuit", "proving_ground"}) {
    auto spec = loadTrackSpec(std::string(REDLINE_DATA_DIR) + "/tracks/" + name + ".toml");
    ASSERT_TRUE(spec.ok()) << name;
    auto track = buildTrack(spec.value());
    ASSERT_TRUE(track.ok()) << name;
    shipped.push_back(std::move(track.value()));
  }
  for (const Track& t : shipped) lines.push_back(&t.centerline);
  for (const Centerline* c : lines) {
    const double mc = curvatureEnergy(computeRacingLine(*c, 2.4));
    const double sp = curvatureEnergy(shortestPathLine(*c, 2.4));
    EXPECT_LT(mc, sp);
  }
}

TEST(RacingLine, Deterministic) {
  const Centerline& c = test::shortLoop().centerline;
  EXPECT_EQ(computeRacingLine(c, 2.4).offset_m, computeRacingLine(c, 2.4).offset_m);
}

}  // namespace
}  // namespace redline
