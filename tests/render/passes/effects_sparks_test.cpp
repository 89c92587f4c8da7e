// render/passes/effects_sparks.h and EffectsState's sparks: emitted from the body contact report,
// more with the sliding speed and the normal force, flying along the slide, falling and going out.

#include "render/passes/effects_sparks.h"

#include "effects_test_car.h"

#include <gtest/gtest.h>

#include <cmath>

#include "render/passes/effects_emit.h"

namespace redline {
namespace {

// A car at `speed_mps` along +y on its four wheels (road at z = 0), its right side scraping a
// wall at x = 1 with the normal force `force_N` (an impulse of force·dt at 240 Hz).
VehicleState scraping(double speed_mps, double force_N, double y_m = 0) {
  VehicleState s = effects_test::carOnTheRoad(speed_mps, y_m);
  BodyContact& c = s.body_contact;
  c.touching = force_N > 0;
  c.point = {1.0, y_m + 1.0, 0.4};
  c.normal = {-1, 0, 0};
  c.sliding_velocity_mps = {0, speed_mps, 0};
  c.sliding_speed_mps = speed_mps;
  c.normal_impulse_Ns = force_N / 240;
  c.normal_force_N = force_N;
  return s;
}

// `seconds` of 60 Hz frames of the scrape, the car moving on; returns the sparks made (counted
// as the pool's live ones after each frame grow: the pool is large enough not to wrap here).
std::size_t scrape(EffectsState& fx, double speed_mps, double force_N, double seconds) {
  const double dt = 1.0 / 60;
  double y = 0;
  std::size_t made = 0, before = 0;
  for (double t = 0; t < seconds; t += dt) {
    const VehicleState s = scraping(speed_mps, force_N, y);
    fx.step(dt, {&s});
    const std::size_t now = fx.sparks().alive();
    if (now > before) made += now - before;
    before = now;
    y += speed_mps * dt;
  }
  return made;
}

TEST(EffectsSparks, AWallScrapeSparksAndNothingElseDoes) {
  EffectsState fx;
  EXPECT_GT(scrape(fx, 20, 5000, 0.5), 20u);
  // Not touching, touching too slowly to strip hot metal, or sliding fast without any force.
  EffectsState none;
  EXPECT_EQ(scrape(none, 20, 0, 0.5), 0u);
  EXPECT_EQ(scrape(none, 2.5, 5000, 0.5), 0u);
  VehicleState no_force = scraping(20, 5000);
  no_force.body_contact.normal_impulse_Ns = 0;
  no_force.body_contact.normal_force_N = 0;
  none.step(1.0 / 60, {&no_force});
  EXPECT_EQ(none.sparks().alive(), 0u);
}

TEST(EffectsSparks, MoreSparksWithSpeedAndWithForce) {
  const SparkSettings k;
  const BodyContact slow = scraping(10, 5000).body_contact, fast = scraping(30, 5000).body_contact;
  const BodyContact light = scraping(20, 2000).body_contact, hard = scraping(20, 8000).body_contact;
  EXPECT_GT(sparkRatePerS(fast, k), sparkRatePerS(slow, k));
  EXPECT_GT(sparkRatePerS(hard, k), sparkRatePerS(light, k));
  // Proportional to the speed over the threshold at a given force: (30 − 3)/(10 − 3).
  EXPECT_NEAR(sparkRatePerS(fast, k) / sparkRatePerS(slow, k), 27.0 / 7.0, 1e-9);
  // And what the pool is fed follows the rate (frame rounding aside).
  EffectsState a, b;
  const std::size_t made_slow = scrape(a, 10, 5000, 0.2), made_fast = scrape(b, 30, 5000, 0.2);
  EXPECT_GT(made_fast, 3 * made_slow);
}

TEST(EffectsSparks, SparksFlyAlongTheSlideThenFallAndGoOut) {
  EffectsState fx;
  const VehicleState s = scraping(25, 5000);
  fx.step(1.0 / 60, {&s});
  fx.step(1.0 / 60, {&s});
  ASSERT_GT(fx.sparks().alive(), 0u);
  double along = 0, across = 0;
  int n = 0;
  for (const Spark& p : fx.sparks().sparks()) {
    if (!p.alive()) continue;
    along += p.velocity.y;
    across += std::abs(p.velocity.x);
    // Off the wall's face, on the car's side of it.
    EXPECT_LT(p.position.x, 1.0);
    EXPECT_LT(p.velocity.x, 0.0);
    ++n;
  }
  EXPECT_GT(along / n, 0.3 * 25);
  EXPECT_GT(along / n, 3 * across / n);
  // Left alone: gravity bends them down, drag slows them, they bounce on the road and go out.
  SparkPool pool(1);
  Spark one;
  one.position = {0, 0, 0.5};
  one.velocity = {0, 20, 0};
  one.life_s = 2;
  one.floor_z_m = 0;
  pool.emit(one);
  double lowest = 1;
  for (int i = 0; i < 30; ++i) {
    pool.step(1.0 / 60, SparkSettings{});
    lowest = std::min(lowest, pool.sparks()[0].position.z);
  }
  EXPECT_LT(pool.sparks()[0].velocity.y, 20 * std::exp(-0.5 / 0.35) * 1.01);
  EXPECT_GE(lowest, 0.0);  // Never under the road.
  EXPECT_LT(lowest, 0.05);  // But it got down there.
  for (int i = 0; i < 120; ++i) pool.step(1.0 / 60, SparkSettings{});
  EXPECT_EQ(pool.alive(), 0u);
}

TEST(EffectsSparks, AHeldScrapeLeavesATrailNotAClump) {
  // At 15 fps the contact moves 1.7 m a frame at 25 m/s: the sparks spread over that way.
  EffectsState fx;
  double y = 0;
  for (int f = 0; f < 3; ++f) {
    const VehicleState s = scraping(25, 5000, y);
    fx.step(1.0 / 15, {&s});
    y += 25.0 / 15;
  }
  double lo = 1e9, hi = -1e9;
  for (const Spark& p : fx.sparks().sparks()) {
    if (!p.alive() || p.age_s > 1.0 / 15) continue;  // The last frame's.
    lo = std::min(lo, p.position.y);
    hi = std::max(hi, p.position.y);
  }
  EXPECT_GT(hi - lo, 1.0);
}

TEST(EffectsSparks, ThePoolReusesItsSlotsAndClearEmptiesIt) {
  SparkPool pool(4);
  Spark s;
  s.life_s = 1;
  for (int i = 0; i < 10; ++i) pool.emit(s);
  EXPECT_EQ(pool.alive(), 4u);
  EffectsState fx;
  scrape(fx, 20, 5000, 0.3);
  ASSERT_GT(fx.sparks().alive(), 0u);
  fx.clear();
  EXPECT_EQ(fx.sparks().alive(), 0u);
}

}  // namespace
}  // namespace redline
