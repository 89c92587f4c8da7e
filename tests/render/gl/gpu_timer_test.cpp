// gl/gpu_timer.h's check on what a timer query reads: no pass, and no frame, longer than the CPU
// saw the frame take from its start to the reading (no GL context needed).

#include "render/gl/gpu_timer.h"

#include <gtest/gtest.h>

#include <limits>

namespace redline {
namespace {

GpuFrameTimes frame(double shadow, double opaque) {
  GpuFrameTimes t;
  t.pass_ms.fill(-1);  // Not drawn.
  t.pass_ms[static_cast<std::size_t>(GpuPass::Shadow)] = shadow;
  t.pass_ms[static_cast<std::size_t>(GpuPass::Opaque)] = opaque;
  t.total_ms = shadow + opaque;
  return t;
}

TEST(GpuTimer, AFrameShorterThanItsSpanIsKept) {
  EXPECT_TRUE(plausibleGpuFrame(frame(2.0, 70.0), 110.0));
  EXPECT_TRUE(plausibleGpuFrame(frame(0.0, 0.0), 0.5));  // A pass that drew nothing.
}

TEST(GpuTimer, LlvmpipesUptimeReadingIsRejected) {
  // The reading `render --frames 3` reported: 47625280 ms for a shadow pass of a 110 ms frame.
  EXPECT_FALSE(plausibleGpuFrame(frame(47625280.374867, 68.8), 110.0));
}

TEST(GpuTimer, PassesThatOverlapAreKeptAndOneTooLongIsNot) {
  // On llvmpipe a frame of 171 ms held passes summing to 216 ms (its tiles' threads run the passes
  // side by side): each pass fits, so the frame is kept; one pass past the span is not.
  EXPECT_TRUE(plausibleGpuFrame(frame(60.0, 60.0), 100.0));
  EXPECT_FALSE(plausibleGpuFrame(frame(1.0, 100.5), 100.0));
}

TEST(GpuTimer, ANegativeOrNanTotalIsRejected) {
  GpuFrameTimes t = frame(1.0, 1.0);
  t.total_ms = -1;
  EXPECT_FALSE(plausibleGpuFrame(t, 10.0));
  t.total_ms = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(plausibleGpuFrame(t, 10.0));
}

}  // namespace
}  // namespace redline
