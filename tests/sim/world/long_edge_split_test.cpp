// splitLongEdges (sim/world/long_edge_split.h): static meshes cut so that no edge is longer than
// Bullet's contacts can trust, without T-junctions, with the surface, its winding and its tags.

#include "sim/world/long_edge_split.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <map>
#include <utility>

namespace redline {
namespace {

Vec3 cornerOf(const TriangleMesh& m, std::uint32_t i) { return m.vertices[i]; }

Vec3 cross(const Vec3& a, const Vec3& b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
Vec3 minus(const Vec3& a, const Vec3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
double length(const Vec3& v) { return std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z); }

// The triangle's area vector (m²): its normal, by its winding, times its area.
Vec3 areaVector(const TriangleMesh& m, std::size_t t) {
  const auto& v = m.triangles[t];
  const Vec3 n = cross(minus(cornerOf(m, v[1]), cornerOf(m, v[0])), minus(cornerOf(m, v[2]), cornerOf(m, v[0])));
  return {0.5 * n.x, 0.5 * n.y, 0.5 * n.z};
}

double longestEdgeM(const TriangleMesh& m) {
  double longest = 0;
  for (const auto& v : m.triangles) {
    for (int k = 0; k < 3; ++k) longest = std::max(longest, length(minus(cornerOf(m, v[(k + 1) % 3]), cornerOf(m, v[k]))));
  }
  return longest;
}

// How many triangles use each edge, by its two corners' indices, the lower first.
std::map<std::pair<std::uint32_t, std::uint32_t>, int> edgeUses(const TriangleMesh& m) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> uses;
  for (const auto& v : m.triangles) {
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = v[k], b = v[(k + 1) % 3];
      ++uses[{std::min(a, b), std::max(a, b)}];
    }
  }
  return uses;
}

// A closed box, 1200 m × 2 m × 1.5 m: a wall as one long block, every edge shared by two faces.
TriangleMesh longBlock() {
  TriangleMesh m;
  const double x0 = 0, x1 = 2, y0 = -100, y1 = 1100, z0 = 0, z1 = 1.5;
  m.vertices = {{x0, y0, z0}, {x1, y0, z0}, {x1, y1, z0}, {x0, y1, z0},
                {x0, y0, z1}, {x1, y0, z1}, {x1, y1, z1}, {x0, y1, z1}};
  // Counter-clockwise seen from outside.
  m.triangles = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                 {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};
  m.surfaces = {Surface::Asphalt, Surface::Asphalt, Surface::Grass, Surface::Grass, Surface::Gravel, Surface::Gravel,
                Surface::Asphalt, Surface::Asphalt, Surface::Grass, Surface::Gravel, Surface::Asphalt, Surface::Asphalt};
  return m;
}

TEST(LongEdgeSplit, NoEdgeIsLeftLongerThanTheLimit) {
  const TriangleMesh split = splitLongEdges(longBlock(), kMaxContactEdgeM);
  EXPECT_GT(longestEdgeM(longBlock()), 1000);
  EXPECT_LE(longestEdgeM(split), kMaxContactEdgeM);
  // 1200 m halved until each piece is at most 20 m: 128 pieces of 9.4 m along each long edge;
  // the medians of the thin faces fan out at their ends, so a few thousand triangles, not
  // millions.
  EXPECT_GT(split.triangleCount(), 4u * 64u);
  EXPECT_LT(split.triangleCount(), 10000u);  // 5836 when written.
}

TEST(LongEdgeSplit, TheClosedBlockStaysClosedWithNoTJunction) {
  // On a closed surface every edge has two triangles; a T-junction (a new corner on one side of
  // an edge but not the other) would leave edges with one.
  for (const auto& [edge, n] : edgeUses(splitLongEdges(longBlock(), kMaxContactEdgeM))) {
    EXPECT_EQ(n, 2) << "edge " << edge.first << "-" << edge.second;
  }
}

TEST(LongEdgeSplit, EachFaceKeepsItsAreaItsWindingAndItsSurface) {
  const TriangleMesh given = longBlock();
  const TriangleMesh split = splitLongEdges(given, kMaxContactEdgeM);
  ASSERT_EQ(split.surfaces.size(), split.triangleCount());
  // Sum the area vectors by surface and facing: the pieces of a face point as it did and add up
  // to it.
  std::map<std::pair<int, int>, double> before, after;
  const auto facing = [](const Vec3& a) {
    return std::abs(a.x) > std::abs(a.y) && std::abs(a.x) > std::abs(a.z) ? (a.x > 0 ? 1 : -1)
           : std::abs(a.y) > std::abs(a.z)                                 ? (a.y > 0 ? 2 : -2)
                                                                            : (a.z > 0 ? 3 : -3);
  };
  for (std::size_t t = 0; t < given.triangleCount(); ++t) {
    const Vec3 a = areaVector(given, t);
    before[{static_cast<int>(given.surfaces[t]), facing(a)}] += length(a);
  }
  for (std::size_t t = 0; t < split.triangleCount(); ++t) {
    const Vec3 a = areaVector(split, t);
    EXPECT_GT(length(a), 0);
    after[{static_cast<int>(split.surfaces[t]), facing(a)}] += length(a);
  }
  ASSERT_EQ(before.size(), after.size());
  for (const auto& [key, area] : before) EXPECT_NEAR(after[key], area, 1e-9 * area);
}

TEST(LongEdgeSplit, AMeshOfShortEdgesComesBackAsItWas) {
  TriangleMesh m;
  m.vertices = {{0, 0, 0}, {5, 0, 0}, {5, 5, 0}, {0, 5, 1}};
  m.triangles = {{0, 1, 2}, {0, 2, 3}};
  m.colours = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}};
  const TriangleMesh same = splitLongEdges(m, kMaxContactEdgeM);
  EXPECT_EQ(same.triangles, m.triangles);
  ASSERT_EQ(same.vertices.size(), m.vertices.size());
  EXPECT_EQ(same.colours, m.colours);
  EXPECT_TRUE(same.surfaces.empty());
}

TEST(LongEdgeSplit, ANewCornerTakesTheMeanOfItsEdgesColours) {
  TriangleMesh m;
  m.vertices = {{0, 0, 0}, {30, 0, 0}, {15, 5, 0}};
  m.triangles = {{0, 1, 2}};
  m.colours = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const TriangleMesh split = splitLongEdges(m, kMaxContactEdgeM);
  ASSERT_EQ(split.vertices.size(), 4u);  // The 30 m edge once; the 15.8 m edges stay.
  ASSERT_EQ(split.colours.size(), 4u);
  EXPECT_NEAR(split.vertices[3].x, 15, 1e-12);
  EXPECT_FLOAT_EQ(split.colours[3][0], 0.5f);
  EXPECT_FLOAT_EQ(split.colours[3][1], 0.5f);
  EXPECT_FLOAT_EQ(split.colours[3][2], 0.0f);
}

TEST(LongEdgeSplit, ATriangleWithoutAreaIsLeftAlone) {
  TriangleMesh m;
  m.vertices = {{0, 0, 0}, {100, 0, 0}};
  m.triangles = {{0, 1, 0}};
  const TriangleMesh same = splitLongEdges(m, kMaxContactEdgeM);
  EXPECT_EQ(same.triangles, m.triangles);
}

}  // namespace
}  // namespace redline
