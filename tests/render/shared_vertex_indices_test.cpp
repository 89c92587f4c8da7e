// The scene's shared vertex indices (render/shared_vertex_indices.h): a quad's repeated corners
// named once, every index naming an equal vertex, and nothing shared past the window.

#include "render/shared_vertex_indices.h"

#include <gtest/gtest.h>

#include <cstring>
#include <set>
#include <vector>

namespace redline {
namespace {

SceneVertex corner(float x, float y, std::uint8_t red = 200) { return {x, y, 0, red, 10, 10, 255, 0, 0, 127, 0}; }

TEST(SharedVertexIndices, AQuadsTwoTrianglesShadeFourCorners) {
  // Triangles (a, b, c) and (a, c, d), flat-shaded: six vertices, four of them distinct.
  const SceneVertex a = corner(0, 0), b = corner(1, 0), c = corner(1, 1), d = corner(0, 1);
  const std::vector<SceneVertex> v{a, b, c, a, c, d};
  EXPECT_EQ(sharedVertexIndices(v), (std::vector<std::uint32_t>{0, 1, 2, 0, 2, 5}));
}

TEST(SharedVertexIndices, EveryIndexNamesAnEqualVertexAndOnlyThose) {
  // A strip of quads, each another colour from the next (their shared edge is not shared: the
  // colour differs), so each quad shades its own four corners.
  std::vector<SceneVertex> v;
  for (int q = 0; q < 50; ++q) {
    const auto red = static_cast<std::uint8_t>(q);
    const auto x = static_cast<float>(q);
    const SceneVertex a = corner(x, 0, red), b = corner(x + 1, 0, red), c = corner(x + 1, 1, red), d = corner(x, 1, red);
    v.insert(v.end(), {a, b, c, a, c, d});
  }
  const std::vector<std::uint32_t> idx = sharedVertexIndices(v);
  ASSERT_EQ(idx.size(), v.size());
  for (std::size_t i = 0; i < v.size(); ++i) {
    ASSERT_LE(idx[i], i);
    ASSERT_EQ(std::memcmp(&v[idx[i]], &v[i], sizeof(SceneVertex)), 0) << i;
  }
  EXPECT_EQ(std::set<std::uint32_t>(idx.begin(), idx.end()).size(), 4u * 50u);
}

TEST(SharedVertexIndices, NothingIsSharedPastTheWindow) {
  // The same corner again eight vertices on: with a window of 6 it stays its own.
  std::vector<SceneVertex> v;
  for (int k = 0; k < 9; ++k) v.push_back(corner(static_cast<float>(k == 8 ? 0 : k), 5));
  EXPECT_EQ(sharedVertexIndices(v, 6)[8], 8u);
  EXPECT_EQ(sharedVertexIndices(v, 8)[8], 0u);
}

TEST(SharedVertexIndices, AnywhereNamesTheFirstEqualVertexHoweverFarBack) {
  const SceneVertex a = corner(0, 0), b = corner(1, 0), c = corner(1, 1);
  std::vector<SceneVertex> v{a, b, c};
  for (int k = 0; k < 20; ++k) v.push_back(corner(static_cast<float>(k + 2), 3));
  v.insert(v.end(), {c, b, corner(1, 0, 7)});  // The last is b in another colour: its own.
  const std::vector<std::uint32_t> idx = sharedVertexIndicesAnywhere(v);
  EXPECT_EQ(idx[23], 2u);
  EXPECT_EQ(idx[24], 1u);
  EXPECT_EQ(idx[25], 25u);
  for (std::size_t i = 0; i < v.size(); ++i) ASSERT_EQ(std::memcmp(&v[idx[i]], &v[i], sizeof(SceneVertex)), 0) << i;
}

}  // namespace
}  // namespace redline
