#include "sim/ai/banked_grip.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/units.h"

namespace redline {
namespace {

constexpr double kG = units::kGravity;

// A flat road: what the car measures is what the tires give, and the limit is the flat one, bit
// for bit (the AI drives the same on every unbanked track).
TEST(BankedGrip, OnAFlatRoadTheMeasuredAccelerationAndTheFlatLimit) {
  const BankedGrip g = bankedGrip(-0.83 * kG, 0.0, 9.4);
  EXPECT_EQ(g.lateral_mps2, -0.83 * kG);
  EXPECT_EQ(g.limit_mps2, 9.4);
}

// The Proving Ground's 10° turns lean the car into a left bend (the right edge up, φ < 0): at a
// measured 1.0 g the tires give (1 − sin 10°) g and hold the flat limit times cos 10° + tan 10°.
TEST(BankedGrip, BankingIntoTheBendTakesSomeOfTheCorneringAndLoadsTheTires) {
  const double phi = -10 * units::kPi / 180;
  const BankedGrip g = bankedGrip(-1.0 * kG, phi, 10.0);
  EXPECT_NEAR(g.lateral_mps2, -(1 - std::sin(10 * units::kPi / 180)) * kG, 1e-12);
  EXPECT_NEAR(g.limit_mps2, 10.0 * (std::cos(phi) + std::tan(10 * units::kPi / 180)), 1e-12);
  // Banked away from the bend, gravity adds to the cornering and unloads the tires.
  const BankedGrip away = bankedGrip(-1.0 * kG, -phi, 10.0);
  EXPECT_GT(std::fabs(away.lateral_mps2), kG);
  EXPECT_LT(away.limit_mps2, 10.0);
}

}  // namespace
}  // namespace redline
