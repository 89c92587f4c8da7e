// A road whose width varies round the lap: the widths reach the walls, one width builds as it
// always did, and a spec says one width or one per point, not both.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "assets/mesh_export.h"
#include "assets/track_builder.h"
#include "assets/track_spec.h"
#include "scratch_dir.h"

namespace redline {
namespace {

std::string square(const std::string& width_line) {
  return "[track]\nname = \"Square\"\n" + width_line +
         "\nwall_height_m = 5\nsectors = 3\npoints = [[0, 0], [500, 0], [500, 500], [0, 500]]\n";
}

Track build(const std::string& text) {
  const Result<TrackSpec> spec = parseTrackSpec(text, "w.toml");
  EXPECT_TRUE(spec.ok()) << spec.error().message();
  if (!spec) return {};
  const Result<Track> track = buildTrack(spec.value());
  EXPECT_TRUE(track.ok()) << track.error().message();
  return track.ok() ? track.value() : Track{};
}

bool hasVertexNear(const TriangleMesh& mesh, const Vec3& p, double tolerance_m) {
  return std::any_of(mesh.vertices.begin(), mesh.vertices.end(), [&](const Vec3& v) {
    return std::fabs(v.x - p.x) < tolerance_m && std::fabs(v.y - p.y) < tolerance_m && std::fabs(v.z - p.z) < tolerance_m;
  });
}

}  // namespace

TEST(VariableWidth, TheWidthsReachTheCentrelineBetweenTheirPoints) {
  const Track t = build(square("widths_m = [10, 20, 10, 20]"));
  double lo = 1e9, hi = 0;
  for (int i = 0; i < t.centerline.size(); ++i) {
    lo = std::min(lo, t.centerline[i].half_width_m);
    hi = std::max(hi, t.centerline[i].half_width_m);
  }
  EXPECT_NEAR(lo, 5.0, 1e-9);   // At the first and third points.
  EXPECT_NEAR(hi, 10.0, 1e-9);  // At the second and fourth.
  EXPECT_NEAR(t.centerline[0].half_width_m, 5.0, 1e-9);  // The first point is the start line.
}

TEST(VariableWidth, TheWallsStandAtEachPointsOwnEdge) {
  const Track t = build(square("widths_m = [10, 20, 10, 20]"));
  for (int i = 0; i < t.centerline.size(); i += 37) {
    const CenterlinePoint& p = t.centerline[i];
    const double h = p.half_width_m;
    const Vec3 left_top{p.position.x + p.left.x * h, p.position.y + p.left.y * h, p.position.z + 5};
    const Vec3 right_foot{p.position.x - p.left.x * h, p.position.y - p.left.y * h, p.position.z};
    EXPECT_TRUE(hasVertexNear(t.collision, left_top, 1e-9)) << "left wall at point " << i << ", half width " << h;
    EXPECT_TRUE(hasVertexNear(t.collision, right_foot, 1e-9)) << "right wall at point " << i;
    // And the visual walls at the same edge.
    const Vec3 visual_left{left_top.x, left_top.y, p.position.z + kVisualWallHeightM};
    EXPECT_TRUE(hasVertexNear(t.visual, visual_left, 1e-9)) << "visual wall at point " << i;
  }
}

TEST(VariableWidth, OneWidthPerPointBuildsWhatOneWidthDoes) {
  const Track one = build(square("road_width_m = 12"));
  const Track per_point = build(square("widths_m = [12, 12, 12, 12]"));
  ASSERT_EQ(one.collision.vertices.size(), per_point.collision.vertices.size());
  for (std::size_t i = 0; i < one.collision.vertices.size(); ++i) {
    EXPECT_EQ(one.collision.vertices[i].x, per_point.collision.vertices[i].x);
    EXPECT_EQ(one.collision.vertices[i].y, per_point.collision.vertices[i].y);
    EXPECT_EQ(one.collision.vertices[i].z, per_point.collision.vertices[i].z);
  }
}

TEST(VariableWidth, ASpecGivesOneWidthOrOnePerPoint) {
  const Result<TrackSpec> both = parseTrackSpec(square("road_width_m = 12\nwidths_m = [10, 20, 10, 20]"), "w.toml");
  ASSERT_FALSE(both.ok());
  EXPECT_NE(both.error().key.find("road_width_m"), std::string::npos) << both.error().message();
  const Result<TrackSpec> short_list = parseTrackSpec(square("widths_m = [10, 20, 10]"), "w.toml");
  ASSERT_FALSE(short_list.ok());
  EXPECT_NE(short_list.error().key.find("widths_m"), std::string::npos) << short_list.error().message();
  EXPECT_FALSE(parseTrackSpec(square("widths_m = [10, 20, 10, -1]"), "w.toml").ok());
}

TEST(VariableWidth, TheOverlapCheckUsesTheLocalWidths) {
  // Two straights 50 m apart, half circles at the ends: a 12 m road fits; 90 m wide at one point of one straight (45 m to
  // each side) reaches within 5 m of the other's centre, where that road is 6 m half wide.
  const std::string oval = "\nwall_height_m = 5\nsectors = 3\npoints = [[0, 0], [300, 0], [600, 0], [617.7, 7.3], "
                           "[625, 25], [617.7, 42.7], [600, 50], [300, 50], [0, 50], [-17.7, 42.7], [-25, 25], [-17.7, 7.3]]\n";
  const Result<TrackSpec> narrow = parseTrackSpec("[track]\nname = \"o\"\nwidths_m = [12, 12, 12, 12, 12, 12, 12, 12, 12, 12, 12, 12]" + oval, "o.toml");
  ASSERT_TRUE(narrow.ok()) << narrow.error().message();
  const Result<Track> fits = buildTrack(narrow.value());
  EXPECT_TRUE(fits.ok()) << fits.error().message();
  const Result<TrackSpec> wide = parseTrackSpec("[track]\nname = \"o\"\nwidths_m = [12, 90, 12, 12, 12, 12, 12, 12, 12, 12, 12, 12]" + oval, "o.toml");
  ASSERT_TRUE(wide.ok()) << wide.error().message();
  const Result<Track> refused = buildTrack(wide.value());
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.error().expected.find("cross or touch"), std::string::npos) << refused.error().message();
}

TEST(VariableWidth, TheWidthsSurviveTrackBuildAndTheMeshTrackItWrites) {
  const Track t = build(square("widths_m = [10, 20, 10, 20]"));
  const std::filesystem::path dir = test::scratchDir("variable_width_test", true) / "exported";
  ASSERT_TRUE(exportTrack(t, 2 * t.centerline[0].half_width_m, dir).ok());
  const Result<TrackSpec> spec = loadTrackSpec(dir / "track.toml");
  ASSERT_TRUE(spec.ok()) << spec.error().message();
  const Result<Track> again = buildTrack(spec.value());
  ASSERT_TRUE(again.ok()) << again.error().message();
  for (int i = 0; i < t.centerline.size(); i += 50) {
    EXPECT_NEAR(again.value().centerline[i].half_width_m, t.centerline[i].half_width_m, 1e-3) << i;
  }
}

}  // namespace redline
