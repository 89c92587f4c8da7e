#include "render/skyline.h"

#include <gtest/gtest.h>

#include <random>

namespace redline {
namespace {

Mat4 viewProjection() {
  return perspective(1.0f, 16.0f / 9.0f, 0.3f, 2500.0f) * lookAt({0, 0, 2}, {0, 50, 2}, {0, 0, 1});
}

Aabb box(Vec3f low, Vec3f high) {
  Aabb b;
  b.add(low);
  b.add(high);
  return b;
}

TEST(Skyline, EmptyIsAllSkyAndARectRaisesTheBandsItSpansWithAMargin) {
  Skyline s(16);
  s.begin(viewProjection(), 1280, 720);
  for (int b = 0; b < s.bands(); ++b) EXPECT_EQ(s.top(b), 0);
  s.addRect(100, 0, 150, 300);  // In band 1 (80..160).
  EXPECT_EQ(s.top(1), 302);
  EXPECT_EQ(s.top(0), 0);
  EXPECT_EQ(s.top(2), 0);
  s.addRect(158, 0, 159, 10);  // Within two pixels of band 2.
  EXPECT_EQ(s.top(2), 12);
}

TEST(Skyline, EveryCornerOfABoxInFrontIsBelowItsBandsTop) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(0, 1);
  const Mat4 vp = viewProjection();
  for (int k = 0; k < 300; ++k) {
    Skyline s(16);
    s.begin(vp, 1280, 720);
    const float x = -60 + 120 * u(rng), y = 5 + 200 * u(rng);
    const Aabb b = box({x, y, 0}, {x + 1 + 20 * u(rng), y + 1 + 20 * u(rng), 1 + 60 * u(rng)});
    s.addBox(b);
    for (int c = 0; c < 8; ++c) {
      const Vec3f p{(c & 1) ? b.high.x : b.low.x, (c & 2) ? b.high.y : b.low.y, (c & 4) ? b.high.z : b.low.z};
      const auto row = [&](int r) { return vp.at(r, 0) * p.x + vp.at(r, 1) * p.y + vp.at(r, 2) * p.z + vp.at(r, 3); };
      const float w = row(3);
      const float sx = (row(0) / w * 0.5f + 0.5f) * 1280, sy = (row(1) / w * 0.5f + 0.5f) * 720;
      if (sx < 0 || sx >= 1280 || sy < 0) continue;  // Off the screen.
      const int band = static_cast<int>(sx) * 16 / 1280;
      EXPECT_GE(static_cast<float>(s.top(band)), std::min(sy, 720.0f)) << "box " << k << " corner " << c;
    }
  }
}

TEST(Skyline, ABoxBehindTheEyeAddsNothingAndOneBesideItCountsByItsPartInFront) {
  Skyline s(16);
  s.begin(viewProjection(), 1280, 720);
  s.addBox(box({-5, -40, 0}, {5, -30, 30}));
  for (int b = 0; b < s.bands(); ++b) EXPECT_EQ(s.top(b), 0) << "behind the eye";
  // A tall block along the left of the street, from behind the eye to 60 m ahead: the left
  // bands rise to the top of the screen, the right ones stay sky.
  s.addBox(box({-20, -20, 0}, {-6, 60, 40}));
  EXPECT_EQ(s.top(0), 720);
  EXPECT_EQ(s.top(15), 0);
}

}  // namespace
}  // namespace redline
