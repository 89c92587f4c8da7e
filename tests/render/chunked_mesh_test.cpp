#include "render/chunked_mesh.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <utility>

#include "assets/track_builder.h"
#include "assets/track_spec.h"

namespace redline {
namespace {

bool inside(const Aabb& box, const SceneVertex& v) {
  return v.x >= box.low.x && v.x <= box.high.x && v.y >= box.low.y && v.y <= box.high.y && v.z >= box.low.z &&
         v.z <= box.high.z;
}

class ChunkedCity : public testing::Test {
 protected:
  static void SetUpTestSuite() {
    track_ = new Track(buildTrack(loadTrackSpec(std::string(REDLINE_DATA_DIR) + "/tracks/greeble_city.toml").value(),
                                  TrackBuildOptions{true})
                           .value());
    chunks_ = new ChunkedMesh(
        buildChunkedMesh(track_->visual, track_->visual_detail, ChunkSettings{}, track_->visual_casters,
                         track_->visual_detail_far));
  }
  static void TearDownTestSuite() {
    delete chunks_;
    delete track_;
  }
  static Track* track_;
  static ChunkedMesh* chunks_;
};
Track* ChunkedCity::track_ = nullptr;
ChunkedMesh* ChunkedCity::chunks_ = nullptr;

TEST_F(ChunkedCity, EveryTriangleOfEitherLevelLiesWhollyInOneOfItsChunksPartBoxes) {
  // The occlusion culler hides a chunk when it hides all its parts: a triangle outside them all
  // could be culled while in sight.
  std::size_t checked = 0;
  for (const Chunk& c : chunks_->chunks) {
    ASSERT_FALSE(c.parts.empty());
    EXPECT_LE(c.parts.size(), 16u);  // 80 m cells in 20 m squares.
    for (const Aabb& part : c.parts) {
      EXPECT_GE(part.low.x, c.box.low.x);
      EXPECT_LE(part.high.z, c.box.high.z);
    }
    for (const auto& [first, count] :
         {std::pair{c.first, c.count}, std::pair{c.mid_first, c.mid_count}, std::pair{c.lod_first, c.lod_count}}) {
      for (std::uint32_t v = first; v + 2 < first + count; v += 3) {
        const SceneVertex* t = &chunks_->vertices[v];
        const bool in_one = std::any_of(c.parts.begin(), c.parts.end(), [&](const Aabb& part) {
          return inside(part, t[0]) && inside(part, t[1]) && inside(part, t[2]);
        });
        ASSERT_TRUE(in_one) << "triangle at vertex " << v << " is in no part box";
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 700000u);
}

TEST_F(ChunkedCity, TheMiddleLevelIsTheWholeBaseAfterThePanesWithoutFrames) {
  std::size_t far = 0;
  for (const Chunk& c : chunks_->chunks) {
    ASSERT_GE(c.mid_count, c.base_count);
    EXPECT_EQ(c.mid_first + c.mid_count, c.first + c.base_count) << "the base ends the middle level";
    far += (c.mid_count - c.base_count) / 3;
    for (std::uint32_t i = c.mid_first; i < c.mid_first + c.mid_count; ++i) ASSERT_TRUE(inside(c.box, chunks_->vertices[i]));
  }
  EXPECT_EQ(far, track_->visual_detail_far.triangleCount());
  // A framed window is ten triangles near and two from afar (curtain glass, ledges, parapets and
  // roof plant stay as they are).
  EXPECT_LT(2 * far, track_->visual_detail.triangleCount());
  EXPECT_GT(far, 10000u);
}

TEST_F(ChunkedCity, PartBoxesAreTighterThanTheChunksBoxes) {
  // What they are for: a chunk's box reaches its tallest roof; most of its parts stay lower.
  std::size_t lower = 0, parts = 0;
  for (const Chunk& c : chunks_->chunks) {
    for (const Aabb& part : c.parts) {
      ++parts;
      if (part.high.z < c.box.high.z - 5.0f) ++lower;
    }
  }
  EXPECT_GT(lower, parts / 3);
}

TEST_F(ChunkedCity, EveryTriangleIsInExactlyOneChunkAtFullDetail) {
  std::size_t full = 0, base = 0, casters = 0;
  for (const Chunk& c : chunks_->chunks) {
    EXPECT_EQ(c.count % 3, 0u);
    EXPECT_LE(c.caster_count, c.base_count);
    EXPECT_LE(c.base_count, c.count);
    full += c.count / 3;
    base += c.base_count / 3;
    casters += c.caster_count / 3;
  }
  EXPECT_EQ(casters, track_->visual_casters);
  EXPECT_EQ(full, track_->visual.triangleCount() + track_->visual_detail.triangleCount());
  EXPECT_EQ(base, track_->visual.triangleCount());
  EXPECT_EQ(chunks_->triangles, full);
}

TEST_F(ChunkedCity, TheCoarseLevelIsSmallerAndEveryLevelStaysInItsBox) {
  std::size_t base = 0, coarse = 0;
  for (const Chunk& c : chunks_->chunks) {
    EXPECT_LE(c.lod_count, c.base_count);
    base += c.base_count;
    coarse += c.lod_count;
    for (std::uint32_t i = c.first; i < c.first + c.count; ++i) ASSERT_TRUE(inside(c.box, chunks_->vertices[i]));
    for (std::uint32_t i = c.lod_first; i < c.lod_first + c.lod_count; ++i) {
      ASSERT_TRUE(inside(c.box, chunks_->vertices[i]));
    }
  }
  EXPECT_LT(coarse, base);
}

TEST_F(ChunkedCity, ChunksAreNoWiderThanACellAndABuilding) {
  // The ground comes in squares on the chunks' own grid, so no chunk box spans the whole ground;
  // a chunk is at most its cell plus the reach of a building or a road section over its edge.
  const double cell = ChunkSettings{}.cell_m;
  for (const Chunk& c : chunks_->chunks) {
    EXPECT_LE(c.box.high.x - c.box.low.x, cell + 40);
    EXPECT_LE(c.box.high.y - c.box.low.y, cell + 40);
  }
}

TEST(ChunkedMesh, FlatVerticesCarryTheFaceNormal) {
  TriangleMesh mesh;
  mesh.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  mesh.triangles = {{0, 1, 2}};
  mesh.colours = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const ChunkedMesh chunks = buildChunkedMesh(mesh, TriangleMesh{}, ChunkSettings{});
  ASSERT_EQ(chunks.chunks.size(), 1u);
  ASSERT_EQ(chunks.chunks[0].count, 3u);
  for (std::uint32_t i = 0; i < 3; ++i) {
    const SceneVertex& v = chunks.vertices[i];
    EXPECT_EQ(v.nx, 0);
    EXPECT_EQ(v.ny, 0);
    EXPECT_EQ(v.nz, 127);  // Counter-clockwise from above: up.
  }
  EXPECT_EQ(chunks.vertices[0].r, 255);
  EXPECT_EQ(chunks.vertices[1].g, 255);
}

}  // namespace
}  // namespace redline
