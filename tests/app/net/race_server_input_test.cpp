// The race server's input rule (RaceServer::queueInputs, takeInput) over a client's stall: its
// inputs stop arriving for a second and then come in a burst, as a stalled network or a client
// thread starved of CPU makes them. Tick by tick, no network: the client batches as both
// clients do (input_batcher.h), each batch arriving kDelayTicks after it was sent.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <map>
#include <vector>

#include "app/net/input_batcher.h"
#include "app/net/race_server.h"

namespace redline::net {
namespace {

constexpr std::uint32_t kDelayTicks = 36;  // 150 ms at 240 Hz.

DriverInput madeFor(std::uint32_t tick) {
  DriverInput in;
  in.steer = static_cast<float>(tick) / 100000.0f;
  return in;
}

std::uint32_t tickOf(const DriverInput& in) { return static_cast<std::uint32_t>(std::lround(in.steer * 100000.0)); }

// A batch of 8 neutral inputs, the last for client tick `last` (an input batcher's size).
InputBatch eightTicksTo(std::uint32_t last) {
  InputBatch batch;
  batch.last_tick = last;
  batch.inputs.assign(8, DriverInput{});
  return batch;
}

// What the server's car took, tick by tick: the client tick its input was made for, 0 for the
// AI's; and the client tick the server says it was (Client::applied_tick).
struct Taken {
  std::uint32_t made_for = 0, labelled = 0;
};

// `ticks` server ticks with a client whose batch sent at client tick t arrives at server tick
// arrives(t) (nothing arrives where it returns 0), and which makes no input for the ticks in
// (skip_from, skip_to] (its thread stalled; it goes on at skip_to + 1).
std::vector<Taken> serve(std::uint32_t ticks, const std::function<std::uint32_t(std::uint32_t)>& arrives,
                         std::uint32_t skip_from = 0, std::uint32_t skip_to = 0) {
  RaceServer::Client client;
  InputBatcher batcher;
  std::multimap<std::uint32_t, InputBatch> in_flight;
  std::vector<Taken> taken;
  for (std::uint32_t s = 1; s <= ticks; ++s) {
    // The client's tick s (the two clocks start together).
    if (!(s > skip_from && s <= skip_to)) {
      if (const std::optional<InputBatch> batch = batcher.add(s, madeFor(s))) {
        if (const std::uint32_t at = arrives(s)) in_flight.emplace(at, *batch);
      }
    }
    for (auto it = in_flight.begin(); it != in_flight.end() && it->first <= s;) {
      RaceServer::queueInputs(client, it->second);
      it = in_flight.erase(it);
    }
    const std::optional<DriverInput> in = RaceServer::takeInput(client);
    taken.push_back({in ? tickOf(*in) : 0, in ? client.applied_tick : 0});
  }
  return taken;
}

}  // namespace

// The network stalls for a second (client ticks 1201-1440 held), then delivers all at once.
TEST(ServerInputStall, HeldThenTheAisThenTheNewestInOrder) {
  const std::vector<Taken> taken = serve(2400, [](std::uint32_t t) { return t <= 1200 || t > 1440 ? t + kDelayTicks : 1440 + kDelayTicks; });
  // Before: every tick's input, once, in order, kDelayTicks and at most one batch's 3 ticks late.
  std::uint32_t last = 0;
  for (std::uint32_t s = 100; s <= 1200; ++s) {
    const Taken& t = taken[s - 1];
    EXPECT_EQ(t.made_for, t.labelled);
    EXPECT_EQ(t.made_for, last == 0 ? t.made_for : last + 1) << s;
    EXPECT_GE(s - t.made_for, kDelayTicks - 3) << s;
    EXPECT_LE(s - t.made_for, kDelayTicks + 3) << s;
    last = t.made_for;
  }
  // The stall reaches the server about kDelayTicks on: once it has taken the last input before
  // it, the car holds that for kStarvedTicks more...
  std::uint32_t s = 1200;
  while (taken[s - 1].made_for != 1200) ++s;
  const std::uint32_t first = s;
  while (taken[s - 1].made_for == 1200) ++s;
  EXPECT_EQ(s - first - 1, static_cast<std::uint32_t>(RaceServer::kStarvedTicks));
  // ...then the car is the AI's until the burst arrives.
  const std::uint32_t burst = 1440 + kDelayTicks;
  for (; s < burst; ++s) EXPECT_EQ(taken[s - 1].made_for, 0u) << s;
  // The burst: the newest kInputQueueTicks of it, not a second of old inputs played late.
  EXPECT_GE(taken[burst - 1].made_for, 1440 - RaceServer::kInputQueueTicks);
  // After it, again each tick once, in order, labelled with its own tick.
  for (s = burst + 1; s <= 2400; ++s) {
    EXPECT_EQ(taken[s - 1].made_for, taken[s - 2].made_for + 1) << s;
    EXPECT_EQ(taken[s - 1].made_for, taken[s - 1].labelled) << s;
  }
}

// The client's thread stalls for a second (it makes no input for client ticks 1201-1440, then
// goes on from its clock): the server's car never takes an input from before the stall as one
// made after it.
TEST(ServerInputStall, AClientThatSkippedTicksSendsNoneOfTheOldOnesAsNew) {
  const std::vector<Taken> taken = serve(2400, [](std::uint32_t t) { return t + kDelayTicks; }, 1200, 1440);
  for (std::uint32_t s = 1; s <= 2400; ++s) {
    const Taken& t = taken[s - 1];
    if (t.made_for == 0) continue;  // The AI's.
    EXPECT_EQ(t.made_for, t.labelled) << "server tick " << s;
  }
  // And it took the first input made after the stall.
  bool after = false;
  for (const Taken& t : taken) after = after || t.made_for == 1441 || t.made_for == 1442;
  EXPECT_TRUE(after);
}

// An Up, then no input for a while (late, lost): the car holds the steering and pedals of the
// last, but asks for the Up once. Held, it shifted again each time a shift ended.
TEST(ServerInputStall, AHeldInputHoldsTheHandsButAsksForItsGearOnce) {
  RaceServer::Client client;
  InputBatch batch = eightTicksTo(8);
  batch.inputs.back().steer = 0.25f;
  batch.inputs.back().throttle = 1.0f;
  batch.inputs.back().gear = GearRequest::Up;
  RaceServer::queueInputs(client, batch);
  int ups = 0;
  for (int t = 0; t < 8 + RaceServer::kStarvedTicks; ++t) {
    const std::optional<DriverInput> in = RaceServer::takeInput(client);
    ASSERT_TRUE(in);
    if (in->gear == GearRequest::Up) ++ups;
    if (t >= 7) {
      EXPECT_EQ(in->steer, 0.25f);
      EXPECT_EQ(in->throttle, 1.0f);
    }
  }
  EXPECT_EQ(ups, 1);
  EXPECT_EQ(client.tally.held, RaceServer::kStarvedTicks);  // The server's count of them (ServerStats::inputs).
}

// A burst over the queue's length (a stalled client's): the oldest ticks go, but not the gear
// request one of them carried.
TEST(ServerInputStall, ABurstsDroppedTicksKeepTheirGearRequest) {
  RaceServer::Client client;
  for (std::uint32_t last : {8u, 16u}) {
    InputBatch batch = eightTicksTo(last);
    if (last == 8) batch.inputs[1].gear = GearRequest::Up;  // Tick 2: among the dropped.
    RaceServer::queueInputs(client, batch);
  }
  ASSERT_EQ(client.inputs.size(), RaceServer::kInputQueueTicks);
  int ups = 0;
  while (!client.inputs.empty()) {
    const std::optional<DriverInput> in = RaceServer::takeInput(client);
    ASSERT_TRUE(in);
    if (in->gear == GearRequest::Up) ++ups;
  }
  EXPECT_EQ(ups, 1);
  EXPECT_EQ(client.applied_tick, 16u);
  EXPECT_EQ(client.tally.dropped, 16 - static_cast<std::int64_t>(RaceServer::kInputQueueTicks));
  EXPECT_EQ(client.tally.missing, 0);
}

// Both batches with ticks 9-16 lost: the next one's first tick is counted 8 ticks on.
TEST(ServerInputStall, TicksNeverReceivedAreCounted) {
  RaceServer::Client client;
  for (std::uint32_t last : {8u, 24u}) {
    RaceServer::queueInputs(client, eightTicksTo(last));
    // Every input this batch brought, taken.
    while (RaceServer::takeInput(client) && !client.inputs.empty()) {
    }
  }
  EXPECT_EQ(client.tally.missing, 8);
  EXPECT_EQ(client.tally.dropped, 0);
}

}  // namespace redline::net
