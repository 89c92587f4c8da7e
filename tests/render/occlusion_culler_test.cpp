#include "render/occlusion_culler.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>
#include <vector>

namespace redline {
namespace {

// The eye 2 m up at the origin, looking along +y: 1280×720's aspect, 1 rad vertical field.
Mat4 viewProjection(Vec3f eye = {0, 0, 2}, Vec3f target = {0, 50, 2}) {
  return perspective(1.0f, 16.0f / 9.0f, 0.3f, 2500.0f) * lookAt(eye, target, {0, 0, 1});
}

Aabb box(Vec3f low, Vec3f high) {
  Aabb b;
  b.add(low);
  b.add(high);
  return b;
}

// The bottom counter-clockwise seen from above, then the top, as OcclusionCuller::addBox takes them.
std::array<Vec3f, 8> corners(const Aabb& b) {
  const float x[4] = {b.low.x, b.high.x, b.high.x, b.low.x}, y[4] = {b.low.y, b.low.y, b.high.y, b.high.y};
  std::array<Vec3f, 8> c;
  for (std::size_t k = 0; k < 8; ++k) c[k] = {x[k % 4], y[k % 4], k < 4 ? b.low.z : b.high.z};
  return c;
}

class Culler : public testing::Test {
 protected:
  void SetUp() override { culler.begin(viewProjection()); }
  void solid(const Aabb& b) { culler.addBox(corners(b)); }
  OcclusionCuller culler;
};

TEST_F(Culler, NothingDrawnHidesNothing) {
  EXPECT_FALSE(culler.hidden(box({-2, 30, 0}, {2, 34, 4})));
}

TEST_F(Culler, AWallAcrossTheViewHidesABoxBehindItButNotOneInFront) {
  solid(box({-40, 10, 0}, {40, 12, 30}));
  EXPECT_EQ(culler.boxesDrawn(), 1);
  EXPECT_TRUE(culler.hidden(box({-2, 30, 0}, {2, 34, 4})));
  EXPECT_FALSE(culler.hidden(box({-2, 5, 0}, {2, 8, 4}))) << "in front of the wall";
  EXPECT_TRUE(culler.hidden(box({-2, 11, 0}, {2, 34, 4}))) << "inside the wall and behind it";
  EXPECT_FALSE(culler.hidden(box({-2, 9, 0}, {2, 34, 4}))) << "reaching out in front of the wall";
}

TEST_F(Culler, ATowerBehindALowWallShowsAboveIt) {
  solid(box({-40, 10, 0}, {40, 12, 3}));
  EXPECT_FALSE(culler.hidden(box({-2, 60, 0}, {2, 64, 40})));
}

TEST_F(Culler, AGapBetweenTwoWallsNarrowerThanACoarsePixelStaysOpen) {
  // 10 m away a coarse pixel (a fifth of 1280 across 1.78 rad) is about 14 cm wide; the gap is 4.
  solid(box({-40, 10, 0}, {-0.02f, 12, 30}));
  solid(box({0.02f, 10, 0}, {40, 12, 30}));
  EXPECT_FALSE(culler.hidden(box({-1, 100, 0}, {1, 102, 10})));
  EXPECT_TRUE(culler.hidden(box({-30, 100, 0}, {-20, 102, 10})));
}

TEST_F(Culler, ABuildingBesideTheEyeAndBehindItStillHides) {
  // Along the left of the street from 20 m behind the eye to 80 m ahead: clipped at the near
  // plane, not dropped.
  solid(box({-14, -20, 0}, {-4, 80, 25}));
  EXPECT_EQ(culler.boxesDrawn(), 1);
  EXPECT_TRUE(culler.hidden(box({-30, 30, 0}, {-25, 35, 10})));
  EXPECT_FALSE(culler.hidden(box({-2, 30, 0}, {2, 35, 4}))) << "down the street";
}

TEST_F(Culler, ABoxRoundTheEyeIsNeverHidden) {
  solid(box({-40, 10, 0}, {40, 12, 30}));
  EXPECT_FALSE(culler.hidden(box({-1, -1, 0}, {1, 40, 4})));
}

TEST_F(Culler, OffTheScreenIsNotHidden) {
  solid(box({-40, 10, 0}, {40, 12, 30}));
  EXPECT_FALSE(culler.hidden(box({-2, -40, 0}, {2, -30, 4}))) << "behind the eye";
}

// Whether the segment from `eye` to `p` passes through the solid box `b` (slab test).
bool segmentHits(Vec3f eye, Vec3f p, const Aabb& b) {
  float t0 = 0, t1 = 1;
  const float o[3] = {eye.x, eye.y, eye.z}, d[3] = {p.x - eye.x, p.y - eye.y, p.z - eye.z};
  const float lo[3] = {b.low.x, b.low.y, b.low.z}, hi[3] = {b.high.x, b.high.y, b.high.z};
  for (int a = 0; a < 3; ++a) {
    if (std::fabs(d[a]) < 1e-9f) {
      if (o[a] < lo[a] || o[a] > hi[a]) return false;
      continue;
    }
    float ta = (lo[a] - o[a]) / d[a], tb = (hi[a] - o[a]) / d[a];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta), t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  return t1 < 1.0f || t0 < 1.0f;
}

TEST(CullerConservative, EveryPointOfABoxCalledHiddenIsBehindASolidSeenFromTheEye) {
  // A random street: blocks either side, boxes behind them. Where the culler calls a box hidden,
  // every sampled point of it must have a solid on its line of sight.
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(0, 1);
  const Vec3f eye{0, 0, 2};
  int hidden = 0, tested = 0;
  for (int scene = 0; scene < 40; ++scene) {
    OcclusionCuller culler;
    const float yaw = (u(rng) - 0.5f) * 1.0f;
    const Mat4 vp = viewProjection(eye, {50 * std::sin(yaw), 50 * std::cos(yaw), 2 + 10 * (u(rng) - 0.5f)});
    culler.begin(vp);
    // A point off the screen is hidden from the eye however it stands.
    const auto on_screen = [&](Vec3f p) {
      const auto row = [&](int r) { return vp.at(r, 0) * p.x + vp.at(r, 1) * p.y + vp.at(r, 2) * p.z + vp.at(r, 3); };
      const float w = row(3);
      return w > 0 && std::fabs(row(0) / w) <= 1 && std::fabs(row(1) / w) <= 1;
    };
    std::vector<Aabb> solids;
    for (int k = 0; k < 25; ++k) {
      const float side = u(rng) < 0.5f ? -1.0f : 1.0f;
      const float x = side * (6 + 20 * u(rng)), y = -20 + 140 * u(rng);
      const Aabb s = box({x, y, 0}, {x + side * (3 + 15 * u(rng)), y + 3 + 25 * u(rng), 3 + 40 * u(rng)});
      solids.push_back(Aabb{{std::min(s.low.x, s.high.x), s.low.y, s.low.z}, {std::max(s.low.x, s.high.x), s.high.y, s.high.z}});
      culler.addBox(corners(solids.back()));
    }
    for (int k = 0; k < 200; ++k) {
      const float x = -150 + 300 * u(rng), y = 20 + 300 * u(rng);
      const Aabb b = box({x, y, 0}, {x + 1 + 30 * u(rng), y + 1 + 30 * u(rng), 1 + 50 * u(rng)});
      ++tested;
      if (!culler.hidden(b)) continue;
      ++hidden;
      for (int s = 0; s < 300; ++s) {
        const Vec3f p{b.low.x + (b.high.x - b.low.x) * u(rng), b.low.y + (b.high.y - b.low.y) * u(rng),
                      b.low.z + (b.high.z - b.low.z) * u(rng)};
        bool blocked = !on_screen(p);
        for (const Aabb& o : solids) blocked = blocked || segmentHits(eye, p, o);
        ASSERT_TRUE(blocked) << "scene " << scene << ": a point of a hidden box is in sight: " << p.x << "," << p.y << "," << p.z << " box " << b.low.x << "," << b.low.y << "," << b.low.z << " - " << b.high.x << "," << b.high.y << "," << b.high.z;
      }
      for (const Vec3f& p : corners(b)) {
        bool blocked = !on_screen(p);
        for (const Aabb& o : solids) blocked = blocked || segmentHits(eye, p, o);
        ASSERT_TRUE(blocked) << "scene " << scene << ": a corner of a hidden box is in sight";
      }
    }
  }
  // Not vacuous: the streets hide a good share of what stands behind them.
  EXPECT_GT(hidden, tested / 10);
  EXPECT_LT(hidden, tested);
}

}  // namespace
}  // namespace redline
