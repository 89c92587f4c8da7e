// What a LAN client sends of its inputs (app/net/input_batcher.h): every 4 ticks the last 8,
// and after skipped ticks none from before them.
#include "app/net/input_batcher.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace redline::net {
namespace {

// An input that says which tick it was made for.
DriverInput madeFor(std::uint32_t tick) {
  DriverInput in;
  in.steer = static_cast<float>(tick) / 100000.0f;
  return in;
}

std::uint32_t tickOf(const DriverInput& in) { return static_cast<std::uint32_t>(std::lround(in.steer * 100000.0)); }

}  // namespace

TEST(InputBatcher, EveryFourTicksTheLastEightEachTickTwice) {
  InputBatcher b;
  int batches = 0;
  for (std::uint32_t t = 1; t <= 40; ++t) {
    const std::optional<InputBatch> batch = b.add(t, madeFor(t));
    ASSERT_EQ(batch.has_value(), t % 4 == 0) << t;
    if (!batch) continue;
    ++batches;
    EXPECT_EQ(batch->last_tick, t);
    ASSERT_EQ(batch->inputs.size(), std::min<std::size_t>(t, 8));
    // The server reads them as consecutive ticks ending at last_tick (RaceServer::queueInputs).
    for (std::size_t k = 0; k < batch->inputs.size(); ++k) EXPECT_EQ(tickOf(batch->inputs[k]), t - (batch->inputs.size() - 1) + k);
  }
  EXPECT_EQ(batches, 10);
}

// A client that fell behind its clock and skipped ticks 101-340: its next batches carry only
// the ticks it made since, each labelled with its own tick.
TEST(InputBatcher, SkippedTicksSendNoneOfTheInputsFromBeforeThem) {
  InputBatcher b;
  for (std::uint32_t t = 1; t <= 100; ++t) b.add(t, madeFor(t));
  for (std::uint32_t t = 341; t <= 352; ++t) {
    const std::optional<InputBatch> batch = b.add(t, madeFor(t));
    if (!batch) continue;
    const std::size_t n = batch->inputs.size();
    EXPECT_EQ(n, std::min<std::size_t>(t - 340, 8)) << t;
    for (std::size_t k = 0; k < n; ++k) EXPECT_EQ(tickOf(batch->inputs[k]), t - (n - 1) + k) << t;
  }
}

}  // namespace redline::net
