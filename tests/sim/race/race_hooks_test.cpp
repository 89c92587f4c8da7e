// RaceOptions' hooks: a race fed back its own recorded inputs is the same race, bit for bit; laps
// are reported the tick they are completed.

#include <gtest/gtest.h>

#include <string>

#include "assets/track_builder.h"
#include "assets/track_spec.h"
#include "sim/race/race.h"
#include "test_car.h"
#include "test_track.h"

namespace redline {
namespace {

using test::shortLoop;

struct Recorded {
  RaceResult result;
  std::vector<DriverInput> inputs;  // tick-major, one per car.
};

Recorded recordRace(RaceOptions options) {
  Recorded rec;
  options.on_inputs = [&rec](std::int64_t, const std::vector<DriverInput>& in) {
    rec.inputs.insert(rec.inputs.end(), in.begin(), in.end());
  };
  rec.result = runRace(shortLoop(), test::shippedR8(), options);
  return rec;
}

RaceResult replayRace(RaceOptions options, const std::vector<DriverInput>& inputs) {
  const std::size_t cars = static_cast<std::size_t>(options.cars);
  options.input_source = [&inputs, cars](std::int64_t tick, std::vector<DriverInput>& out) {
    const std::size_t at = static_cast<std::size_t>(tick) * cars;
    if (at + cars > inputs.size()) return false;
    out.assign(inputs.begin() + static_cast<std::ptrdiff_t>(at),
               inputs.begin() + static_cast<std::ptrdiff_t>(at + cars));
    return true;
  };
  return runRace(shortLoop(), test::shippedR8(), options);
}

void expectSameLaps(const RaceResult& a, const RaceResult& b) {
  ASSERT_EQ(a.cars.size(), b.cars.size());
  for (std::size_t i = 0; i < a.cars.size(); ++i) {
    ASSERT_EQ(a.cars[i].laps.size(), b.cars[i].laps.size()) << "car " << i;
    for (std::size_t k = 0; k < a.cars[i].laps.size(); ++k) {
      EXPECT_EQ(a.cars[i].laps[k].time_s, b.cars[i].laps[k].time_s) << "car " << i << " lap " << k;
      EXPECT_EQ(a.cars[i].laps[k].sector_times_s, b.cars[i].laps[k].sector_times_s);
    }
  }
}

}  // namespace

TEST(RaceHooks, RecordedInputsReplayToTheSameStateAndLaps) {
  for (const int cars : {1, 3}) {
    RaceOptions options;
    options.laps = 2;
    options.cars = cars;
    const Recorded rec = recordRace(options);
    ASSERT_TRUE(rec.result.cars[0].finished);
    ASSERT_EQ(rec.inputs.size() % static_cast<std::size_t>(cars), 0u);
    const RaceResult again = replayRace(options, rec.inputs);
    EXPECT_EQ(again.state_hash, rec.result.state_hash) << cars << " cars";
    EXPECT_EQ(again.sim_seconds, rec.result.sim_seconds);
    expectSameLaps(again, rec.result);
  }
}

TEST(RaceHooks, TheReplayDrivesTheCarsNotTheAi) {
  RaceOptions options;
  options.cars = 2;
  Recorded rec = recordRace(options);
  // One tick of the second car steered differently: a replay that ignored its inputs would
  // still give the recorded hash.
  DriverInput& one = rec.inputs[2 * 500 + 1];
  one.steer = one.steer > 0 ? -1.0f : 1.0f;
  EXPECT_NE(replayRace(options, rec.inputs).state_hash, rec.result.state_hash);
}

TEST(RaceHooks, ARaceEndsWhenItsInputsDo) {
  RaceOptions options;
  const Recorded rec = recordRace(options);
  std::vector<DriverInput> first(rec.inputs.begin(), rec.inputs.begin() + 480);
  const RaceResult cut = replayRace(options, first);
  EXPECT_DOUBLE_EQ(cut.sim_seconds, 480.0 / options.tick_hz);
  EXPECT_FALSE(cut.cars[0].finished);
}

TEST(RaceHooks, EachLapIsReportedTheTickItIsCompleted) {
  RaceOptions options;
  options.laps = 3;
  options.cars = 2;
  std::vector<std::pair<int, LapRecord>> seen;
  options.on_lap = [&seen](int car, const LapRecord& lap, const CarRaceResult& so_far) {
    // The result so far already holds this lap, and no later one.
    ASSERT_FALSE(so_far.laps.empty());
    EXPECT_EQ(so_far.laps.back().lap, lap.lap);
    EXPECT_EQ(static_cast<int>(so_far.laps.size()), lap.lap);
    seen.emplace_back(car, lap);
  };
  const RaceResult r = runRace(shortLoop(), test::shippedR8(), options);
  std::size_t reported = 0;
  for (std::size_t i = 0; i < r.cars.size(); ++i) {
    std::vector<double> times;
    for (const auto& [car, lap] : seen) {
      if (car == static_cast<int>(i)) times.push_back(lap.time_s);
    }
    ASSERT_EQ(times.size(), r.cars[i].laps.size());
    for (std::size_t k = 0; k < times.size(); ++k) EXPECT_EQ(times[k], r.cars[i].laps[k].time_s);
    reported += times.size();
  }
  EXPECT_EQ(reported, seen.size());
  EXPECT_EQ(reported, 6u);
}

}  // namespace redline

namespace redline {
namespace {

// --telemetry-car: the telemetry is the chosen car's, tick for tick where it is, and the race
// itself is the same whoever's is recorded.
TEST(RaceTelemetry, RecordsTheCarItIsAskedFor) {
  RaceOptions options;
  options.cars = 3;
  options.max_ticks = 240;
  options.telemetry_every_ticks = 4;
  const RaceResult first = runRace(test::shortLoop(), test::shippedR8(), options);
  options.telemetry_car = 2;
  const RaceResult chosen = runRace(test::shortLoop(), test::shippedR8(), options);
  EXPECT_EQ(first.state_hash, chosen.state_hash);
  ASSERT_EQ(first.telemetry.size(), chosen.telemetry.size());
  ASSERT_FALSE(chosen.telemetry.empty());
  // The grid puts the cars in different places: car 3's samples are not car 1's.
  const TelemetrySample& a = first.telemetry.back();
  const TelemetrySample& b = chosen.telemetry.back();
  EXPECT_NE(a.lap_distance_m, b.lap_distance_m);
  EXPECT_NE(a.x_m, b.x_m);
  // Each is where its car ended up: the last sample is the last tick's.
  EXPECT_NEAR(a.distance_m, first.cars[0].distance_m, 0.5);
  EXPECT_NEAR(b.distance_m, chosen.cars[2].distance_m, 0.5);
}

}  // namespace
}  // namespace redline
