// When a car is put back on the road by itself: the AI's when it stops, goes the wrong way or is
// upset, a person's only when it is upset (stuck_watch.h).
#include "sim/race/stuck_watch.h"

#include <gtest/gtest.h>

namespace redline {
namespace {

constexpr double kDtS = 1.0 / 240;

// The first time (s) `watch` asks for a reset with the car in `state` from t = 0, within `for_s`;
// -1 if it never does.
double firstResetS(StuckWatch watch, const VehicleState& state, double for_s, bool wrong_way = false) {
  for (int tick = 1; tick * kDtS <= for_s; ++tick) {
    if (watch.update(state, wrong_way, tick * kDtS, kDtS)) return tick * kDtS;
  }
  return -1;
}

VehicleState standing() { return VehicleState{}; }

VehicleState onItsSide() {
  VehicleState s;
  s.up_z = 0.05;
  return s;
}

VehicleState driving() {
  VehicleState s;
  s.velocity = {20, 0, 0};
  return s;
}

}  // namespace

TEST(StuckWatch, TheAisStoppedCarIsPutBackAfterFourSeconds) {
  const double at = firstResetS(StuckWatch(false), standing(), 10);
  EXPECT_NEAR(at, StuckWatch::kStuckAfterS, 2 * kDtS);
}

TEST(StuckWatch, APersonsStoppedCarIsLeftWhereItIs) {
  EXPECT_EQ(firstResetS(StuckWatch(true), standing(), 60), -1);
}

TEST(StuckWatch, AnUpsetCarIsPutBackWhoeverDrivesIt) {
  EXPECT_NEAR(firstResetS(StuckWatch(true), onItsSide(), 10), StuckWatch::kStuckAfterS, 2 * kDtS);
  EXPECT_NEAR(firstResetS(StuckWatch(false), onItsSide(), 10), StuckWatch::kStuckAfterS, 2 * kDtS);
}

TEST(StuckWatch, AMovingUprightCarIsNeverPutBack) {
  EXPECT_EQ(firstResetS(StuckWatch(false), driving(), 60), -1);
}

// At speed, the wrong way: the AI's car is put back (it drives on the way it faces), a person's
// is left to turn round.
TEST(StuckWatch, TheAisCarGoingTheWrongWayIsPutBackAfterFourSeconds) {
  EXPECT_NEAR(firstResetS(StuckWatch(false), driving(), 10, true), StuckWatch::kStuckAfterS, 2 * kDtS);
  EXPECT_EQ(firstResetS(StuckWatch(true), driving(), 60, true), -1);
}

// Going the wrong way and then the right way before 4 s is up (a spin it came out of): never
// put back, and the count starts again.
TEST(StuckWatch, TurningRoundInTimeIsNotPutBack) {
  StuckWatch watch(false);
  const VehicleState s = driving();
  double t = 0;
  bool reset = false;
  for (int round = 0; round < 5; ++round) {
    for (int k = 0; k < 3 * 240; ++k) reset = reset || watch.update(s, true, t += kDtS, kDtS);
    reset = reset || watch.update(s, false, t += kDtS, kDtS);
  }
  EXPECT_FALSE(reset);
}

}  // namespace redline
