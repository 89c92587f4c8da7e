#include "input/pedal_calibration.h"

#include <gtest/gtest.h>

namespace redline {
namespace {

TEST(PedalCalibration, AnUntouchedPedalReadsZero) {
  PedalCalibration p;
  EXPECT_EQ(p.update(12000), 0.0);
  EXPECT_EQ(p.update(12100), 0.0);  // Noise, less than the minimum span.
  EXPECT_FALSE(p.calibrated());
}

TEST(PedalCalibration, LearnsTheRangeFromTheTravelSeen) {
  PedalCalibration p;
  p.update(-20000);
  p.update(30000);
  EXPECT_TRUE(p.calibrated());
  EXPECT_EQ(p.minRaw(), -20000);
  EXPECT_EQ(p.maxRaw(), 30000);
  EXPECT_NEAR(p.update(5000), 0.5, 1e-12);
  EXPECT_NEAR(p.travel(-20000), 0.0, 1e-12);
  EXPECT_NEAR(p.travel(30000), 1.0, 1e-12);
  // Further travel widens the range instead of going past 1.
  EXPECT_NEAR(p.update(32767), 1.0, 1e-12);
  EXPECT_NEAR(p.travel(30000), 50000.0 / 52767.0, 1e-12);
}

TEST(PedalCalibration, APedalThatRestsHighReadsReleasedThere) {
  PedalCalibration p(true);
  p.setRange(-32768, 32767);
  EXPECT_NEAR(p.travel(32767), 0.0, 1e-12);
  EXPECT_NEAR(p.travel(-32768), 1.0, 1e-12);
}

}  // namespace
}  // namespace redline
