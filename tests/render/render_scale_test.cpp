#include "render/render_scale.h"

#include <gtest/gtest.h>

namespace redline {
namespace {

TEST(RenderScale, ANumberWithinTheLimitsIsTakenAndAnythingElseRefused) {
  EXPECT_EQ(parseRenderScale("0.5"), 0.5f);
  EXPECT_EQ(parseRenderScale("1"), 1.0f);
  EXPECT_EQ(parseRenderScale("0.25"), 0.25f);
  EXPECT_EQ(parseRenderScale("0.75"), 0.75f);
  for (const char* bad : {"", "0.2", "0.24999", "1.01", "2", "-0.5", "0", "abc", "0.5x", "50%", " 0.5", "nan", "inf", "5e-1", "0x0.8", "+0.5"}) {
    EXPECT_FALSE(parseRenderScale(bad)) << "'" << bad << "'";
  }
}

TEST(RenderScale, TheScenesSideIsTheWindowsScaledAndRounded) {
  EXPECT_EQ(scaledSidePx(1280, 0.75f), 960);
  EXPECT_EQ(scaledSidePx(720, 0.75f), 540);
  EXPECT_EQ(scaledSidePx(1280, 0.6f), 768);
  EXPECT_EQ(scaledSidePx(720, 0.6f), 432);
  EXPECT_EQ(scaledSidePx(1280, 1.0f), 1280);
  EXPECT_EQ(scaledSidePx(3, 0.5f), 2);      // 1.5 rounds up.
  EXPECT_EQ(scaledSidePx(1, 0.25f), 1);     // Never none.
  EXPECT_EQ(scaledSidePx(1000, 0.1f), 250); // Clamped to the limits.
  EXPECT_EQ(scaledSidePx(1000, 3.0f), 1000);
}

}  // namespace
}  // namespace redline
