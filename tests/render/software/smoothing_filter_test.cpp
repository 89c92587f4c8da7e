// The smoothing pass on the CPU (render/software/smoothing_filter.h): what it does to an edge, worked by
// hand from the shader's sums; the sky and the rows it leaves; and the same bytes from the AVX2
// and scalar kernels and from any number of threads.

#include "render/software/smoothing_filter.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <random>
#include <thread>
#include <vector>

namespace redline {
namespace {

constexpr std::uint32_t kBlack = 0xff000000u, kWhite = 0xffffffffu, kSky = 0xffe6bf9eu;
constexpr std::uint32_t kUntouched = 0x12345678u;

std::uint32_t grey(std::uint32_t level) { return 0xff000000u | level | (level << 8) | (level << 16); }

struct Picture {
  int width, height;
  std::vector<std::uint32_t> pixels;
  Picture(int w, int h, std::uint32_t fill) : width(w), height(h), pixels(static_cast<std::size_t>(w * h), fill) {}
  std::uint32_t& at(int x, int y) { return pixels[static_cast<std::size_t>(y * width + x)]; }
  [[nodiscard]] ImageView view() const { return {pixels.data(), width, height}; }
};

// 50 x 20 black with a white line down column 25: something for the filter to smooth.
Picture aWhiteLine() {
  Picture in(50, 20, kBlack);
  for (int y = 0; y < 20; ++y) in.at(25, y) = kWhite;
  return in;
}

std::vector<std::uint32_t> smooth(const Picture& in, const std::vector<SmoothingBand>& bands, int threads = 1,
                                  SmoothingFilter::Kernel kernel = SmoothingFilter::Kernel::Best) {
  SmoothingFilter filter(threads, kernel);
  std::vector<std::uint32_t> out(in.pixels.size(), kUntouched);
  filter.run(in.view(), out, bands, kSky);
  return out;
}

TEST(SmoothingFilter, AFlatImageComesBackAsItIs) {
  Picture in(37, 9, grey(120));
  const auto out = smooth(in, {{0, 37, 9}});
  for (const std::uint32_t p : out) EXPECT_EQ(p, grey(120));
}

TEST(SmoothingFilter, AHardVerticalEdgeIsBlendedAQuarterEachWay) {
  // Black left of column 20, white from it. Beside the edge the luma range is 1, the sub-pixel
  // term |¼(0+0+1+0) − 0| / 1 = ¼, smoothed to 0.156, so the blend is its floor, ¼, towards the
  // neighbour across the edge: black takes ¼ of white (63.75 → 64), white ¼ of black (191.25 → 191).
  // Rows 0 and 8 are the image's edge, where the taps clamp: the same there.
  for (const int width : {40, 41, 64}) {
    Picture in(width, 9, kBlack);
    for (int y = 0; y < 9; ++y) {
      for (int x = 20; x < width; ++x) in.at(x, y) = kWhite;
    }
    const auto out = smooth(in, {{0, width, 9}});
    for (int y = 0; y < 9; ++y) {
      for (int x = 0; x < width; ++x) {
        const std::uint32_t expected = x == 19 ? grey(64) : x == 20 ? grey(191) : x < 19 ? kBlack : kWhite;
        ASSERT_EQ(out[static_cast<std::size_t>(y * width + x)], expected) << "width " << width << " x " << x << " y " << y;
      }
    }
  }
}

TEST(SmoothingFilter, TheChangedFlagsMarkTheSpansWherePixelsMoved) {
  // The edge of the test above, between columns 19 and 20 of 40: the span of columns 16..31 in
  // every row moved, the others did not. Rows 0..3 only (the band's top): row 4 keeps its marker.
  constexpr int kWidth = 40, kSpans = SmoothingFilter::changedSpans(kWidth);
  static_assert(kSpans == 3);
  Picture in(kWidth, 6, kBlack);
  for (int y = 0; y < 6; ++y) {
    for (int x = 20; x < kWidth; ++x) in.at(x, y) = kWhite;
  }
  SmoothingFilter filter(2);
  std::vector<std::uint32_t> out(in.pixels.size());
  std::vector<std::uint8_t> changed(static_cast<std::size_t>(kSpans * 6), 7);
  filter.run(in.view(), out, std::vector<SmoothingBand>{{0, kWidth, 4}}, kSky, changed);
  for (int y = 0; y < 6; ++y) {
    for (int span = 0; span < kSpans; ++span) {
      const int expected = y >= 4 ? 7 : span == 1 ? 1 : 0;
      EXPECT_EQ(changed[static_cast<std::size_t>(y * kSpans + span)], expected) << "row " << y << " span " << span;
    }
  }
  // The sky written where the scene is not sky is a change too: columns 32..39 left out of the band.
  filter.run(in.view(), out, std::vector<SmoothingBand>{{0, 32, 4}}, kSky, changed);
  EXPECT_EQ(changed[2], 1);
}

TEST(SmoothingFilter, ALowContrastStepIsLeftAlone) {
  // Levels 100 and 104: a luma range of 0.016, under the edge threshold (0.0312).
  Picture in(24, 6, grey(100));
  for (int y = 0; y < 6; ++y) {
    for (int x = 12; x < 24; ++x) in.at(x, y) = grey(104);
  }
  EXPECT_EQ(smooth(in, {{0, 24, 6}}), in.pixels);
}

TEST(SmoothingFilter, AboveEachBandsTopIsSkyAndAboveTheHighestTheRowsAreLeft) {
  Picture in(30, 10, grey(50));
  // Columns 0..9 smoothed to row 4, 10..19 to row 7; columns 20..29 in no band.
  const auto out = smooth(in, {{0, 10, 4}, {10, 20, 7}});
  for (int y = 0; y < 10; ++y) {
    for (int x = 0; x < 30; ++x) {
      const std::uint32_t p = out[static_cast<std::size_t>(y * 30 + x)];
      if (y >= 7) {
        EXPECT_EQ(p, kUntouched) << x << "," << y;
      } else if ((x < 10 && y < 4) || (x >= 10 && x < 20)) {
        EXPECT_EQ(p, grey(50)) << x << "," << y;
      } else {
        EXPECT_EQ(p, kSky) << x << "," << y;
      }
    }
  }
}

TEST(SmoothingFilter, TheRowsWrittenEndAtTheHighestTopOfABandWithColumns) {
  // A band with no columns in the image, however high, writes nothing.
  EXPECT_EQ(SmoothingFilter::rowsWritten(std::vector<SmoothingBand>{{0, 10, 4}, {10, 10, 9}, {30, 40, 8}}, 30, 20), 4);
  EXPECT_EQ(SmoothingFilter::rowsWritten(std::vector<SmoothingBand>{{0, 30, 50}}, 30, 20), 20);
  EXPECT_EQ(SmoothingFilter::rowsWritten({}, 30, 20), 0);
}

TEST(SmoothingFilter, TheRowsAboveTheHighestTopAreNotRead) {
  // Row 5 (the highest top's row, read by the top row's taps) and below are read; row 6 and
  // above may hold anything, even what was never written.
  Picture in(16, 12, grey(90));
  Picture garbage = in;
  for (int y = 6; y < 12; ++y) {
    for (int x = 0; x < 16; ++x) garbage.at(x, y) = (x * 7919u + y * 104729u) | 0xff000000u;
  }
  EXPECT_EQ(smooth(in, {{0, 16, 5}}), smooth(garbage, {{0, 16, 5}}));
}

TEST(SmoothingFilter, EveryKernelAndThreadCountGivesTheSameBytes) {
  // A noisy image with edges everywhere: the AVX2 kernel (where the CPU has it) against the
  // scalar one, and three and seven threads against one; widths that leave the vector loop a
  // remainder, and bands that start and end inside a block of eight.
  std::mt19937 rng(7);
  for (const int width : {1, 2, 9, 17, 61, 128}) {
    Picture in(width, 23, kBlack);
    for (std::uint32_t& p : in.pixels) p = (rng() & 0x00ffffffu) | ((rng() % 3 == 0) ? 0 : 0xff000000u);
    std::vector<SmoothingBand> bands{{0, width / 3, 23}, {width / 3, width, 11}};
    const auto scalar = smooth(in, bands, 1, SmoothingFilter::Kernel::Scalar);
    EXPECT_EQ(smooth(in, bands, 1), scalar) << width;
    EXPECT_EQ(smooth(in, bands, 3), scalar) << width;
    EXPECT_EQ(smooth(in, bands, 7, SmoothingFilter::Kernel::Scalar), scalar) << width;
  }
  SmoothingFilter scalar(1, SmoothingFilter::Kernel::Scalar);
  EXPECT_FALSE(scalar.vectorised());
  EXPECT_EQ(SmoothingFilter(4).threads(), 4);
}

TEST(SmoothingFilter, RowsReadInWhileItRunsGiveTheSameBytes) {
  // The renderer reads the frame back in pieces while the other threads smooth what is in. Rows
  // not yet delivered hold garbage, so a chunk smoothed before its rows (and the row above) came
  // would differ. Pieces of 5 rows up to the highest top + 1 (row 41), asked for in order.
  std::mt19937 rng(11);
  Picture full(70, 60, kBlack);
  for (std::uint32_t& p : full.pixels) p = static_cast<std::uint32_t>(rng()) | 0xff000000u;
  const std::vector<SmoothingBand> bands{{0, 30, 41}, {30, 70, 23}};
  const auto expected = smooth(full, bands, 3);
  Picture partial(70, 60, 0xff00ff00u);
  std::vector<int> asked;
  SmoothingFilter filter(3);
  std::vector<std::uint32_t> out(full.pixels.size(), kUntouched);
  filter.run(partial.view(), out, bands, kSky, {}, [&](int from) {
    // Slow, as a read-back is: the other threads are waiting for rows, not finding them there.
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
    asked.push_back(from);
    const int to = std::min(from + 5, 60);
    std::copy(full.pixels.begin() + from * 70, full.pixels.begin() + to * 70, partial.pixels.begin() + from * 70);
    return to;
  });
  EXPECT_EQ(out, expected);
  EXPECT_EQ(asked, (std::vector<int>{0, 5, 10, 15, 20, 25, 30, 35, 40}));
  // A source that stops making progress does not hang the run: the rows are taken as they are.
  filter.run(full.view(), out, bands, kSky, {}, [](int from) { return from; });
  EXPECT_EQ(out, expected);
}

TEST(SmoothingFilter, RunsAgainAndAgainOnItsThreads) {
  // The workers wait for each run and finish each: a hundred runs, the last like the first.
  const Picture in = aWhiteLine();
  SmoothingFilter filter(3);
  std::vector<std::uint32_t> first(in.pixels.size()), out(in.pixels.size());
  filter.run(in.view(), first, std::vector<SmoothingBand>{{0, 50, 20}}, kSky);
  for (int k = 0; k < 100; ++k) filter.run(in.view(), out, std::vector<SmoothingBand>{{0, 50, 20}}, kSky);
  EXPECT_EQ(out, first);
  EXPECT_NE(first, in.pixels);  // The line was smoothed.
}

TEST(SmoothingFilter, SharesPartsOfOtherWorkAmongItsThreadsEachOnce) {
  // The CPU upscale runs on the filter's threads between its runs: every part once, on a thread
  // index the caller can give scratch to, and the filter still smooths as before after it.
  const Picture in = aWhiteLine();
  SmoothingFilter filter(3);
  std::vector<std::uint32_t> before(in.pixels.size()), after(in.pixels.size());
  filter.run(in.view(), before, std::vector<SmoothingBand>{{0, 50, 20}}, kSky);
  for (int round = 0; round < 50; ++round) {
    std::vector<std::atomic<int>> runs(37);
    std::atomic<bool> thread_in_range{true};
    filter.shareParts(37, [&](int part, int thread) {
      runs[static_cast<std::size_t>(part)].fetch_add(1);
      if (thread < 0 || thread >= filter.threads()) thread_in_range = false;
    });
    for (const std::atomic<int>& n : runs) ASSERT_EQ(n.load(), 1) << "round " << round;
    ASSERT_TRUE(thread_in_range.load());
  }
  filter.shareParts(0, [](int, int) { ADD_FAILURE() << "no parts, no calls"; });
  filter.run(in.view(), after, std::vector<SmoothingBand>{{0, 50, 20}}, kSky);
  EXPECT_EQ(after, before);
}

}  // namespace
}  // namespace redline
