// The window client's prediction (app/net/own_car_prediction.h) against a server's field
// (sim/race/race_field.h, as race_server.cpp runs it), with no network: the snapshots go
// through the codec, so they are rounded as the real ones are.

#include "app/net/own_car_prediction.h"

#include <gtest/gtest.h>

#include <cmath>
#include <deque>
#include <functional>

#include "app/net/car_snapshot_of.h"
#include "app/net/message_codec.h"
#include "app/net/race_car.h"
#include "app/net/remote_cars.h"
#include "sim/ai/difficulty.h"
#include "sim/race/race_field.h"
#include "test_car.h"
#include "test_track.h"

namespace redline::net {
namespace {

DriverInput scripted(std::uint32_t t) {
  const double s = t / 240.0;
  DriverInput in;
  in.throttle = s < 4 ? 0.9f : 0.5f;
  in.steer = static_cast<float>(0.12 * std::sin(0.9 * s));
  return asSent(in);
}

// The server's field of one car driven by a person, as race_server.cpp makes it.
std::unique_ptr<RaceField> serverField() {
  FieldOptions options;
  options.cars = 1;
  options.rolling_start = false;
  options.ai = aiSettingsFor(Difficulty::Pro);
  options.driven_by_person = {true};
  return std::make_unique<RaceField>(test::shortLoop(), test::shippedR8(), options);
}

// Car 0 of `field` as a snapshot brings it: the server's own snapshot of it (car_snapshot_of.h),
// through encodeMessage and decodeMessage.
CarSnapshot sent(const RaceField& field) {
  Snapshot snap;
  snap.tick = 8;
  snap.cars.push_back(carSnapshotOf(field, 0, false));
  return std::get<Snapshot>(decodeMessage(encodeMessage(snap)).value()).cars[0];
}

double distance(const Vec3& a, const Vec3& b) { return std::hypot(a.x - b.x, a.y - b.y, a.z - b.z); }

OwnCarPrediction predictionFor(bool person) {
  return OwnCarPrediction(test::shortLoop(), raceCarFor(test::shippedR8(), person, aiSettingsFor(Difficulty::Pro)),
                          test::shortLoop().gridPose(0), 240);
}

}  // namespace

// A snapshot of the server's car after tick `tick`, arriving `kAgeTicks` later.
struct Sent {
  std::uint32_t tick;
  CarSnapshot car;
};
constexpr std::uint32_t kAgeTicks = 24;  // A 100 ms round trip.

TEST(OwnCarPrediction, TheSameInputsAsTheServerNeedNoCorrection) {
  std::unique_ptr<RaceField> server = serverField();
  OwnCarPrediction own = predictionFor(true);
  std::deque<Sent> in_flight;
  for (std::uint32_t t = 1; t <= 240 * 8; ++t) {
    own.step(t, scripted(t));
    server->observe();
    server->step({scripted(t)});
    if (t % 8 == 0) in_flight.push_back({t, sent(*server)});
    while (!in_flight.empty() && in_flight.front().tick + kAgeTicks <= t) {
      own.reconcile(in_flight.front().tick, in_flight.front().car);
      in_flight.pop_front();
    }
  }
  EXPECT_EQ(own.stats().compared, 240 - 3);
  EXPECT_EQ(own.stats().missed, 0);
  EXPECT_EQ(own.stats().corrections, 0);
  // Only the snapshot's rounding (floats; the quaternion to 1/32767).
  EXPECT_LT(own.stats().max_error_m, 1e-3);
  EXPECT_EQ(own.state().position.y, server->state(0).position.y);  // The very same sim.
}

TEST(OwnCarPrediction, AServerThatDisagreesIsFollowedAndTheDrawnCarDoesNotJump) {
  std::unique_ptr<RaceField> server = serverField();
  OwnCarPrediction own = predictionFor(true);
  std::deque<Sent> in_flight;
  bool checked_blend = false;
  for (std::uint32_t t = 1; t <= 240 * 8; ++t) {
    own.step(t, scripted(t));
    // The server held another steer for a sixth of a second (its inputs lost, say).
    DriverInput at_server = scripted(t);
    if (t >= 600 && t < 640) at_server.steer += 0.3f;
    server->observe();
    server->step({at_server});
    if (t % 8 == 0) in_flight.push_back({t, sent(*server)});
    while (!in_flight.empty() && in_flight.front().tick + kAgeTicks <= t) {
      const std::int64_t before = own.stats().corrections;
      const VehicleState drawn_before = own.drawn(1.0);
      own.reconcile(in_flight.front().tick, in_flight.front().car);
      in_flight.pop_front();
      if (own.stats().corrections > before && !checked_blend) {
        checked_blend = true;
        // The car drawn stays where it was drawn; the prediction itself moved.
        EXPECT_LT(distance(own.drawn(1.0).position, drawn_before.position), 1e-6);
        EXPECT_GT(distance(own.state().position, drawn_before.position), 1e-4);
      }
    }
  }
  EXPECT_TRUE(checked_blend);
  EXPECT_GT(own.stats().corrections, 0);
  // Long after, the prediction drives where the server's car is, to well under a car's length.
  EXPECT_LT(distance(own.state().position, server->state(0).position), 0.1);
  // And what is drawn is the prediction again (the blend is 0.1 s; the last correction older).
  EXPECT_LT(distance(own.drawn(1.0).position, own.state().position), 0.1);
}

TEST(OwnCarPrediction, ASnapshotBeforeTheHistoryIsNotComparedOneAheadIsLater) {
  OwnCarPrediction own = predictionFor(true);
  for (std::uint32_t t = 1; t <= 10; ++t) own.step(t, scripted(t));
  own.reconcile(0, CarSnapshot{});  // Before the first tick.
  EXPECT_EQ(own.stats().missed, 1);
  EXPECT_EQ(own.stats().compared, 0);
  // Ahead of us: kept until we get there, then compared (a car at the origin: corrected).
  own.reconcile(12, CarSnapshot{});
  own.step(11, scripted(11));
  EXPECT_EQ(own.stats().compared, 0);
  own.step(12, scripted(12));
  EXPECT_EQ(own.stats().compared, 1);
  EXPECT_EQ(own.stats().corrections, 1);
}

TEST(OwnCarPrediction, ThePredictedCarIsTheOneTheServerRaces) {
  FieldOptions options;
  options.cars = 2;
  options.rolling_start = false;
  options.ai = aiSettingsFor(Difficulty::Pro);
  options.driven_by_person = {true, false};
  const RaceField field(test::shortLoop(), test::shippedR8(), options);
  for (std::size_t i = 0; i < 2; ++i) {
    const CarSettings ours = raceCarFor(test::shippedR8(), i == 0, options.ai);
    const CarSettings& theirs = field.sim().vehicle(static_cast<int>(i)).settings();
    EXPECT_EQ(ours.gearbox.mode, theirs.gearbox.mode) << "car " << i;
    EXPECT_EQ(ours.gearbox.shift_map, theirs.gearbox.shift_map) << "car " << i;
  }
  EXPECT_EQ(raceCarFor(test::shippedR8(), false, options.ai).gearbox.mode, ShiftMode::Manual);
}

// A bot's car (a manual box, its driver's Up requests) on the server and predicted here, with
// the server's inputs those sent but for `server_gear(t)`'s gear request at each tick; the
// prediction's gear against the server's at the end, and the stats.
struct GearRun {
  int predicted_gear = 0, server_gear = 0;
  PredictionStats stats;
};
GearRun raceGears(const std::function<GearRequest(std::uint32_t t, GearRequest sent)>& server_gear) {
  FieldOptions options;
  options.cars = 1;
  options.rolling_start = false;
  options.ai = aiSettingsFor(Difficulty::Pro);
  options.driven_by_person = {false};
  RaceField server(test::shortLoop(), test::shippedR8(), options);
  OwnCarPrediction own(test::shortLoop(), raceCarFor(test::shippedR8(), false, options.ai), test::shortLoop().gridPose(0), 240);
  std::deque<Sent> in_flight;
  for (std::uint32_t t = 1; t <= 240 * 8; ++t) {
    DriverInput in = scripted(t);
    in.throttle = 0.6f;
    // Into first, then up a gear every 1.5 s.
    if (t == 1 || t % 360 == 0) in.gear = GearRequest::Up;
    own.step(t, in);
    DriverInput at_server = in;
    at_server.gear = server_gear(t, in.gear);
    server.observe();
    server.step({at_server});
    if (t % 8 == 0) in_flight.push_back({t, sent(server)});
    while (!in_flight.empty() && in_flight.front().tick + kAgeTicks <= t) {
      own.reconcile(in_flight.front().tick, in_flight.front().car);
      in_flight.pop_front();
    }
  }
  return {own.state().gear, server.state(0).gear, own.stats()};
}

TEST(OwnCarPrediction, TheSameGearRequestsAsTheServerNeedNoGearCorrection) {
  const GearRun run = raceGears([](std::uint32_t, GearRequest sent) { return sent; });
  EXPECT_GE(run.server_gear, 4);  // It did shift: 1, then 2, 3, 4 (and 5 if the road allowed).
  EXPECT_EQ(run.predicted_gear, run.server_gear);
  EXPECT_EQ(run.stats.gear_mismatched, 0);
  EXPECT_EQ(run.stats.gear_corrections, 0);
}

// One Up lost on the way (both its messages): the server's car stays a gear lower, and after
// gear_mismatch_s the prediction is in the server's gear, not a gear above it for good.
TEST(OwnCarPrediction, AGearRequestTheServerNeverHadIsTakenBackFromThePrediction) {
  const GearRun run = raceGears([](std::uint32_t t, GearRequest sent) { return t == 720 ? GearRequest::None : sent; });
  EXPECT_GT(run.stats.gear_mismatched, 0);
  EXPECT_EQ(run.stats.gear_corrections, 1);
  EXPECT_EQ(run.predicted_gear, run.server_gear);
}

// Each Up reaching the server's car 6 ticks after ours took it (ticks the server skipped and
// held, in our tick's numbers): the gears differ for those ticks only, and ours stays ours.
TEST(OwnCarPrediction, AShiftSeenAFewTicksApartIsNotCorrected) {
  const GearRun run = raceGears([](std::uint32_t t, GearRequest sent) {
    if (t > 1 && t % 360 == 0) return GearRequest::None;
    if (t > 1 && t % 360 == 6) return GearRequest::Up;
    return sent;
  });
  EXPECT_EQ(run.stats.gear_corrections, 0);
  EXPECT_EQ(run.predicted_gear, run.server_gear);
}

TEST(RemoteCars, DrawnBetweenTheSnapshotsAroundTheirDelay) {
  const double tick_s = 1.0 / 240, delay_s = 16 * tick_s;
  RemoteCars cars(tick_s, delay_s);
  EXPECT_TRUE(cars.at(0).empty());
  for (std::uint32_t tick : {8u, 16u, 24u}) {
    Snapshot s;
    s.tick = tick;
    CarSnapshot c;
    c.x_m = static_cast<float>(tick);  // 1 m a tick along x.
    s.cars.push_back(c);
    cars.add(s, tick * tick_s + 0.05);  // Each 50 ms in flight.
  }
  // At client time 0.05 + 28 ticks, 16 ticks behind is server tick 12: halfway from 8 to 16.
  const std::vector<VehicleState> at = cars.at(0.05 + 28 * tick_s);
  ASSERT_EQ(at.size(), 1u);
  EXPECT_NEAR(at[0].position.x, 12, 1e-6);
  // Past the newest, the newest is held.
  EXPECT_NEAR(cars.at(10).front().position.x, 24, 1e-6);
}

}  // namespace redline::net
