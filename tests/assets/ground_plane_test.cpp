#include "assets/ground_plane.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <utility>
#include <vector>

#include "assets/track_builder.h"
#include "assets/track_spec.h"

namespace redline {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr VertexColour kGreen{0.2f, 0.5f, 0.2f};

Centerline circle(double radius, double cx, double cy) {
  std::vector<Vec3> points;
  for (int i = 0; i < kCenterlinePoints; ++i) {
    const double a = 2 * kPi * i / kCenterlinePoints;
    points.push_back({cx + radius * std::cos(a), cy + radius * std::sin(a), 0});
  }
  return Centerline(points, 6.0);
}

struct Bounds {
  double x0, y0, x1, y1;
};

// The grid's outer edge, as groundPlane lays it out.
Bounds gridBounds(const Centerline& line, const GroundPlaneSettings& s) {
  const Extent e = line.extent();
  const double x0 = std::floor((e.low.x - s.margin_m) / s.cell_m) * s.cell_m;
  const double y0 = std::floor((e.low.y - s.margin_m) / s.cell_m) * s.cell_m;
  return {x0, y0, x0 + std::ceil((e.high.x + s.margin_m - x0) / s.cell_m) * s.cell_m,
          y0 + std::ceil((e.high.y + s.margin_m - y0) / s.cell_m) * s.cell_m};
}

double lateral(const Centerline& line, double x, double y) {
  const Vec3 p{x, y, 0};
  return std::fabs(line.lateralOffset(line.nearest(p), p));
}

struct Report {
  int triangles_outside_their_cell = 0;
  int not_facing_up = 0;
  int hole_points_covered = 0;
  int ground_points_not_covered_once = 0;
  int open_edges_off_the_hole = 0;  // An edge with one triangle, not on the hole's edge or the grid's.
  int edges_in_more_than_two = 0;
  double area_m2 = 0;
};

// Everything the ground promises, checked on `mesh`: each triangle up and inside one cell; the
// hole uncovered and the rest covered exactly once (sampled every `step_m`); and every edge
// shared by two triangles, but those on the hole's edge or round the grid.
Report check(const TriangleMesh& mesh, const Centerline& line, const GroundPlaneSettings& s, double step_m) {
  Report r;
  const Bounds b = gridBounds(line, s);
  std::map<std::pair<long, long>, std::vector<std::size_t>> by_cell;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const Vec3 &p = mesh.vertices[mesh.triangles[t][0]], &q = mesh.vertices[mesh.triangles[t][1]],
               &u = mesh.vertices[mesh.triangles[t][2]];
    const double twice = (q.x - p.x) * (u.y - p.y) - (q.y - p.y) * (u.x - p.x);
    if (!(twice > 0) || p.z != s.z_m || q.z != s.z_m || u.z != s.z_m) ++r.not_facing_up;
    r.area_m2 += 0.5 * twice;
    const double cx = std::floor((p.x + q.x + u.x) / 3 / s.cell_m), cy = std::floor((p.y + q.y + u.y) / 3 / s.cell_m);
    const auto i = static_cast<long>(cx), j = static_cast<long>(cy);
    for (const Vec3* v : {&p, &q, &u}) {
      if (v->x < cx * s.cell_m - 1e-9 || v->x > (cx + 1) * s.cell_m + 1e-9 || v->y < cy * s.cell_m - 1e-9 ||
          v->y > (cy + 1) * s.cell_m + 1e-9) {
        ++r.triangles_outside_their_cell;
        break;
      }
    }
    by_cell[{i, j}].push_back(t);
  }
  const auto covers = [&](std::size_t t, double x, double y) {
    const Vec3 &p = mesh.vertices[mesh.triangles[t][0]], &q = mesh.vertices[mesh.triangles[t][1]],
               &u = mesh.vertices[mesh.triangles[t][2]];
    const auto side = [&](const Vec3& a, const Vec3& c) { return (c.x - a.x) * (y - a.y) - (c.y - a.y) * (x - a.x); };
    return side(p, q) > 0 && side(q, u) > 0 && side(u, p) > 0;
  };
  const double h = s.hole_half_width_m;
  for (double y = b.y0 + 0.37; y < b.y1; y += step_m) {
    for (double x = b.x0 + 0.61; x < b.x1; x += step_m) {
      const double d = h > 0 ? lateral(line, x, y) : 1e9;
      const auto cell = by_cell.find({static_cast<long>(std::floor(x / s.cell_m)), static_cast<long>(std::floor(y / s.cell_m))});
      int n = 0;
      if (cell != by_cell.end()) {
        for (std::size_t t : cell->second) n += covers(t, x, y) ? 1 : 0;
      }
      // Within a few centimetres of the hole's edge the chords and the curve part ways.
      if (d < h - 0.25 && n != 0) ++r.hole_points_covered;
      if (d > h + 0.25 && n != 1) ++r.ground_points_not_covered_once;
    }
  }
  using Corner = std::pair<double, double>;
  std::map<std::pair<Corner, Corner>, int> edges;  // By their ends' exact coordinates.
  for (const auto& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) {
      Corner a{mesh.vertices[t[k]].x, mesh.vertices[t[k]].y};
      Corner c{mesh.vertices[t[(k + 1) % 3]].x, mesh.vertices[t[(k + 1) % 3]].y};
      if (c < a) std::swap(a, c);
      ++edges[{a, c}];
    }
  }
  for (const auto& [e, n] : edges) {
    const auto [ax, ay] = e.first;
    const auto [cx, cy] = e.second;
    if (n > 2) ++r.edges_in_more_than_two;
    if (n != 1) continue;
    const bool round_grid = (ax == cx && (ax == b.x0 || ax == b.x1)) || (ay == cy && (ay == b.y0 || ay == b.y1));
    const bool on_hole = h > 0 && std::fabs(lateral(line, 0.5 * (ax + cx), 0.5 * (ay + cy)) - h) < 0.25;
    if (!round_grid && !on_hole) ++r.open_edges_off_the_hole;
  }
  return r;
}

GroundPlaneSettings cut(double hole_m) {
  GroundPlaneSettings s;
  s.z_m = -0.05;
  s.hole_half_width_m = hole_m;
  return s;
}

void expectWatertight(const Report& r) {
  EXPECT_EQ(r.not_facing_up, 0);
  EXPECT_EQ(r.triangles_outside_their_cell, 0);
  EXPECT_EQ(r.hole_points_covered, 0);
  EXPECT_EQ(r.ground_points_not_covered_once, 0);
  EXPECT_EQ(r.open_edges_off_the_hole, 0) << "a T-junction or a gap";
  EXPECT_EQ(r.edges_in_more_than_two, 0);
}

TEST(GroundPlane, ARingRoadIsCutOutAndEverythingElseCoveredOnceWithoutAJunction) {
  // Off the grid's lines, so that the edges cross the cells' sides anywhere.
  const Centerline line = circle(150, 37, -13);
  const GroundPlaneSettings s = cut(5);
  const TriangleMesh mesh = groundPlane(line, s, kGreen);
  const Report r = check(mesh, line, s, 2.3);
  expectWatertight(r);
  const Bounds b = gridBounds(line, s);
  const double hole = 4 * kPi * 150 * 5;  // The ring's area: 2πR × 2h.
  EXPECT_NEAR(r.area_m2, (b.x1 - b.x0) * (b.y1 - b.y0) - hole, 0.005 * hole);
  EXPECT_EQ(mesh.colours.size(), mesh.vertices.size());
}

TEST(GroundPlane, TheDefaultCircuitIsCutEverywhereItRuns) {
  const Track track =
      buildTrack(loadTrackSpec(std::string(REDLINE_DATA_DIR) + "/tracks/greeble_city.toml").value()).value();
  const GroundPlaneSettings s = cut(0.5 * 12.0 - 1.0);  // The asphalt: the road less its kerbs.
  const TriangleMesh mesh = groundPlane(track.centerline, s, kGreen);
  // Every cell the road crosses is cut (a cell kept whole would cover points in the hole).
  expectWatertight(check(mesh, track.centerline, s, 3.7));
}

TEST(GroundPlane, WithoutAHoleItIsTwoTrianglesASquare) {
  const Centerline line = circle(150, 37, -13);
  const GroundPlaneSettings s = cut(0);
  const TriangleMesh mesh = groundPlane(line, s, kGreen);
  const Bounds b = gridBounds(line, s);
  const auto cells = static_cast<std::size_t>(std::lround((b.x1 - b.x0) / s.cell_m * (b.y1 - b.y0) / s.cell_m));
  EXPECT_EQ(mesh.triangles.size(), 2 * cells);
  expectWatertight(check(mesh, line, s, 3.1));
}

// A loop inside one cell has no run in and out of it; that cell is kept whole, and the ground
// is still all there.
TEST(GroundPlane, ARoadSmallerThanACellLeavesItWhole) {
  const Centerline line = circle(12, 40, 40);
  const GroundPlaneSettings s = cut(3);
  const TriangleMesh mesh = groundPlane(line, s, kGreen);
  const Bounds b = gridBounds(line, s);
  const auto cells = static_cast<std::size_t>(std::lround((b.x1 - b.x0) / s.cell_m * (b.y1 - b.y0) / s.cell_m));
  EXPECT_EQ(mesh.triangles.size(), 2 * cells);
}

}  // namespace
}  // namespace redline
