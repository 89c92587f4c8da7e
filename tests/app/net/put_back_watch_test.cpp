// The one way both LAN clients tell that the server put their car back on the road
// (app/net/put_back_watch.h): its three signs, each alone, and what is not one.
#include "app/net/put_back_watch.h"

#include <gtest/gtest.h>

#include <cmath>

#include "test_track.h"

namespace redline::net {
namespace {

constexpr double kTickS = 1.0 / 240;
constexpr std::uint32_t kEvery = 8;  // A snapshot every 8 ticks, as the server sends them.

// Our car in a snapshot: at (x, y), moving at vx along x, in `gear`.
CarSnapshot car(double x, double y, double vx, int gear) {
  CarSnapshot c;
  c.x_m = static_cast<float>(x);
  c.y_m = static_cast<float>(y);
  c.vx_mps = static_cast<float>(vx);
  c.forward_speed_mps = static_cast<float>(vx);
  c.gear = static_cast<std::int8_t>(gear);
  return c;
}

// A car driving along x at 30 m/s, in third, snapshot after snapshot, predicted tick by tick:
// counts the rejoins asked for.
int steadyDrive(PutBackWatch& watch, std::uint32_t& tick, double& x, int snapshots) {
  int rejoins = 0;
  for (int k = 0; k < snapshots; ++k) {
    for (std::uint32_t t = 0; t < kEvery; ++t) {
      x += 30 * kTickS;
      rejoins += watch.rejoinNow({x, 0, 0}) ? 1 : 0;
    }
    tick += kEvery;
    EXPECT_FALSE(watch.onSnapshot(tick, RacePhase::Racing, car(x, 0, 30, 3), 3));
  }
  return rejoins;
}

}  // namespace

TEST(PutBackWatch, ACarDrivingOnIsNeverPutBack) {
  PutBackWatch watch(test::shortLoop(), kTickS);
  std::uint32_t tick = 0;
  double x = 0;
  EXPECT_EQ(steadyDrive(watch, tick, x, 100), 0);
  EXPECT_EQ(watch.rejoins(), 0);
}

// Sign 1: 3 m sideways between two snapshots 33 ms apart at rest (a car stuck against a wall,
// put on the road's centre): a rejoin at the next tick, once.
TEST(PutBackWatch, ASnapshotFartherThanItsSpeedAllowsIsAPutBack) {
  PutBackWatch watch(test::shortLoop(), kTickS);
  EXPECT_FALSE(watch.onSnapshot(800, RacePhase::Racing, car(10, 0, 0.2, 1), 1));
  EXPECT_FALSE(watch.rejoinNow({10, 0, 0}));
  EXPECT_FALSE(watch.onSnapshot(808, RacePhase::Racing, car(10, 3, 0, 1), 1));  // In gear: not sign 2.
  EXPECT_TRUE(watch.rejoinNow({10, 0.1, 0}));
  EXPECT_FALSE(watch.rejoinNow({10, 0.1, 0}));
  EXPECT_EQ(watch.rejoins(), 1);
  EXPECT_EQ(watch.putBackInNeutral(), 0);
  // What its speed allows is no put-back: 1.2 m in 33 ms at 36 m/s.
  EXPECT_FALSE(watch.onSnapshot(816, RacePhase::Racing, car(11.2, 3, 36, 3), 3));
  EXPECT_FALSE(watch.rejoinNow({11.2, 3, 0}));
}

// Sign 2: the server's car in neutral mid-race, once a snapshot has shown it in gear, and the
// prediction still in gear: the prediction goes to the road's pose there, and the AI rejoins.
// Again only after the server's car has been seen in gear once more.
TEST(PutBackWatch, TheServersCarInNeutralMidRaceIsAPutBackThePredictionFollows) {
  const Track& track = test::shortLoop();
  PutBackWatch watch(track, kTickS);
  // Off the grid: neutral there is the start, not a put-back, and under the lights likewise.
  EXPECT_FALSE(watch.onSnapshot(8, RacePhase::Lights, car(0, 0, 0, 0), 1));
  EXPECT_FALSE(watch.onSnapshot(16, RacePhase::Racing, car(0, 0, 0, 0), 1));
  EXPECT_FALSE(watch.onSnapshot(24, RacePhase::Racing, car(0.1, 0, 5, 1), 1));
  EXPECT_FALSE(watch.rejoinNow({0.1, 0, 0}));
  // Put back where it stood (sign 1 quiet: it did not move).
  const std::optional<Pose> at = watch.onSnapshot(32, RacePhase::Racing, car(0.2, 0, 0, 0), 2);
  ASSERT_TRUE(at);
  const Pose road = track.roadPose(track.centerline.nearest({0.2, 0, 0}));
  EXPECT_NEAR(at->ground.x, road.ground.x, 1e-9);
  EXPECT_NEAR(at->ground.y, road.ground.y, 1e-9);
  EXPECT_NEAR(at->heading_rad, road.heading_rad, 1e-9);
  EXPECT_TRUE(watch.rejoinNow({0.2, 0, 0}));
  EXPECT_EQ(watch.putBackInNeutral(), 1);
  // The prediction now in neutral too, and the server's car still: nothing more.
  EXPECT_FALSE(watch.onSnapshot(40, RacePhase::Racing, car(0.2, 0, 0, 0), 0));
  // Our first reached it; neutral again, with the prediction in gear, is another put-back.
  EXPECT_FALSE(watch.onSnapshot(48, RacePhase::Racing, car(0.3, 0, 3, 1), 1));
  EXPECT_TRUE(watch.onSnapshot(56, RacePhase::Racing, car(0.4, 0, 0, 0), 1));
  EXPECT_EQ(watch.putBackInNeutral(), 2);
  // The prediction in neutral as well (it was put back with it already): no put-back.
  PutBackWatch other(track, kTickS);
  EXPECT_FALSE(other.onSnapshot(8, RacePhase::Racing, car(0, 0, 5, 1), 1));
  EXPECT_FALSE(other.onSnapshot(16, RacePhase::Racing, car(0.1, 0, 0, 0), 0));
}

// Sign 2 when our first gear was lost on the way: off the grid the server's car stays in
// neutral while the prediction went into first. Not a put-back for a round trip and more (the
// Up on its way); kLostGearS on, the prediction goes back to neutral (the AI asks again), once;
// and then the same wait again.
TEST(PutBackWatch, AFirstGearLostOnTheWayIsAskedForAgain) {
  const Track& track = test::shortLoop();
  PutBackWatch watch(track, kTickS);
  EXPECT_FALSE(watch.onSnapshot(8, RacePhase::Lights, car(0, 0, 0, 0), 0));
  EXPECT_FALSE(watch.onSnapshot(16, RacePhase::Racing, car(0, 0, 0, 0), 0));  // Our Up not sent yet.
  const auto lost_ticks = static_cast<std::uint32_t>(PutBackWatch::kLostGearS / kTickS);
  std::uint32_t tick = 24;  // The prediction in first from here; the server's car never.
  for (; tick < 24 + lost_ticks; tick += kEvery) {
    EXPECT_FALSE(watch.onSnapshot(tick, RacePhase::Racing, car(0, 0, 0, 0), 1)) << tick;
  }
  const std::optional<Pose> at = watch.onSnapshot(tick, RacePhase::Racing, car(0, 0, 0, 0), 1);
  ASSERT_TRUE(at);
  EXPECT_NEAR(at->heading_rad, track.roadPose(track.centerline.nearest({0, 0, 0})).heading_rad, 1e-9);
  EXPECT_TRUE(watch.rejoinNow({0, 0, 0}));
  EXPECT_EQ(watch.putBackInNeutral(), 1);
  // The prediction in neutral, then in first again: this Up gets its wait too, and arrives.
  EXPECT_FALSE(watch.onSnapshot(tick += kEvery, RacePhase::Racing, car(0, 0, 0, 0), 0));
  EXPECT_FALSE(watch.onSnapshot(tick += kEvery, RacePhase::Racing, car(0, 0, 0, 0), 1));
  EXPECT_FALSE(watch.onSnapshot(tick += 72, RacePhase::Racing, car(0, 0, 0, 0), 1));  // 0.3 s on.
  EXPECT_FALSE(watch.onSnapshot(tick += kEvery, RacePhase::Racing, car(0.1, 0, 1, 1), 1));
  EXPECT_EQ(watch.putBackInNeutral(), 1);
  EXPECT_FALSE(watch.rejoinNow({0.1, 0, 0}));
}

// Sign 3: the predicted car moved more than kJumpM in one tick (a correction brought in a
// put-back whose snapshots were lost); no less.
TEST(PutBackWatch, APredictedJumpIsAPutBack) {
  PutBackWatch watch(test::shortLoop(), kTickS);
  std::uint32_t tick = 0;
  double x = 0;
  EXPECT_EQ(steadyDrive(watch, tick, x, 10), 0);
  EXPECT_FALSE(watch.rejoinNow({x, PutBackWatch::kJumpM * 0.9, 0}));
  EXPECT_TRUE(watch.rejoinNow({x, -PutBackWatch::kJumpM * 0.2, 0}));
  EXPECT_FALSE(watch.rejoinNow({x, -PutBackWatch::kJumpM * 0.2, 0}));
  EXPECT_EQ(watch.rejoins(), 1);
}

}  // namespace redline::net
