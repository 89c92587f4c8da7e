// render/passes/effects_emit.h: smoke and skid marks from the wheels' slip (no GL context).

#include "render/passes/effects_emit.h"

#include "effects_test_car.h"

#include <gtest/gtest.h>

#include <cmath>

namespace redline {
namespace {

// A car at `speed_mps` along +y, its four wheels on the road with slip ratio κ and slip angle α.
VehicleState car(double speed_mps, double kappa, double alpha_rad, double y_m = 0) {
  VehicleState s = effects_test::carOnTheRoad(speed_mps, y_m);
  for (WheelState& wheel : s.wheels) {
    wheel.slip_ratio = kappa;
    wheel.slip_angle_rad = alpha_rad;
  }
  return s;
}

// Runs `seconds` of frames at 60 Hz with the car moving along y at its speed.
void drive(EffectsState& fx, double speed_mps, double kappa, double alpha_rad, double seconds, double& y_m) {
  const double dt = 1.0 / 60;
  for (double t = 0; t < seconds; t += dt) {
    const VehicleState s = car(speed_mps, kappa, alpha_rad, y_m);
    fx.step(dt, {&s});
    y_m += speed_mps * dt;
  }
}

TEST(EffectsEmit, TheSlipSpeedIsTheContactPatchsSpeedOverTheRoad) {
  // A locked wheel at 20 m/s (κ = −1) slides at 20 m/s; a 5° slip angle at 30 m/s, 30·tan 5°.
  EXPECT_NEAR(contactSlipSpeedMps(car(20, -1, 0).wheels[0], car(20, -1, 0)), 20.0, 1e-9);
  const VehicleState s = car(30, 0, 5.0 * M_PI / 180);
  EXPECT_NEAR(contactSlipSpeedMps(s.wheels[0], s), 30 * std::tan(5.0 * M_PI / 180), 1e-9);
  VehicleState air = car(30, -1, 0);
  air.wheels[0].in_contact = false;
  EXPECT_EQ(contactSlipSpeedMps(air.wheels[0], air), 0.0);
}

TEST(EffectsEmit, NoSmokeAndNoMarksWithoutSlip) {
  // Cruising at 40 m/s with the 2 % slip ratio and 1° slip angle of ordinary grip.
  EffectsState fx;
  double y = 0;
  drive(fx, 40, 0.02, 1.0 * M_PI / 180, 3.0, y);
  EXPECT_EQ(fx.smoke().alive(), 0u);
  EXPECT_EQ(fx.marks().size(), 0u);
}

TEST(EffectsEmit, ALockedSlideSmokesAndLaysMarksBehindEachWheel) {
  EffectsState fx;
  double y = 0;
  drive(fx, 20, -1, 0, 1.0, y);  // 20 m of a locked slide.
  EXPECT_GT(fx.smoke().alive(), 20u);
  // Four wheels, 20 m each in 0.3 m segments: about 66 a wheel, less each trail's first point.
  EXPECT_GT(fx.marks().size(), 4u * 55);
  EXPECT_LE(fx.marks().size(), 4u * 67);
  for (std::size_t i = 0; i < fx.marks().size(); ++i) {
    const SkidSegment& s = fx.marks().at(i);
    EXPECT_NEAR(s.from.z, 0.0, 1e-9) << "a mark lies on the road, under the wheel";
    EXPECT_LE(std::hypot(s.to.x - s.from.x, s.to.y - s.from.y), 0.5);
  }
}

TEST(EffectsEmit, ASlowSlideMarksButDoesNotSmoke) {
  // The patch sliding at 2 m/s: over the mark's 1.5 m/s, under the smoke's 4 m/s.
  EffectsState fx;
  double y = 0;
  drive(fx, 10, -0.2, 0, 2.0, y);
  EXPECT_GT(fx.marks().size(), 0u);
  EXPECT_EQ(fx.smoke().alive(), 0u);
}

TEST(EffectsEmit, TheSkidRingWrapsKeepingTheNewest) {
  SkidRing ring(8);
  for (int i = 0; i < 20; ++i) ring.add(SkidSegment{{0, double(i), 0}, {0, double(i) + 0.3, 0}, 0, 1, 0.24});
  EXPECT_EQ(ring.size(), 8u);
  EXPECT_EQ(ring.at(0).from.y, 12.0);  // The oldest kept.
  EXPECT_EQ(ring.at(7).from.y, 19.0);  // The newest.
}

TEST(EffectsEmit, MarksFadeWithAge) {
  SkidRing ring(4);
  ring.add(SkidSegment{{}, {0, 0.3, 0}, 0, 1, 0.24});
  ring.step(10);
  EXPECT_NEAR(ring.at(0).alpha(40), 0.75, 1e-12);
  ring.step(40);
  EXPECT_EQ(ring.at(0).alpha(40), 0.0);
}

TEST(EffectsEmit, TheSmokePoolReusesItsSlots) {
  // A pool of 16 under a long slide never holds more than 16, and its puffs die once the slide ends.
  EffectsState fx(EffectsSettings{}, 16, 64);
  double y = 0;
  drive(fx, 25, -1, 0, 2.0, y);
  EXPECT_EQ(fx.smoke().puffs().size(), 16u);
  EXPECT_EQ(fx.smoke().alive(), 16u);
  drive(fx, 25, 0, 0, 4.0, y);  // Gripping again, for longer than a puff lives.
  EXPECT_EQ(fx.smoke().alive(), 0u);
}

TEST(EffectsEmit, SmokeRisesThinsAndGrows) {
  SmokePool pool(4);
  pool.emit(SmokePuff{{0, 0, 0.2}, {5, 0, 0}, 0, 2.0, 0.3, 0.8});
  const double a0 = pool.puffs()[0].alpha();
  pool.step(1.0);
  const SmokePuff& p = pool.puffs()[0];
  EXPECT_GT(p.position.z, 0.2);
  EXPECT_GT(p.size_m, 0.3);
  EXPECT_LT(p.alpha(), a0);
  EXPECT_LT(p.velocity.x, 5.0 * 0.5);  // Dragged towards still air.
}

}  // namespace
}  // namespace redline
