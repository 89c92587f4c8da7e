// The automatic clutch (auto_clutch.h): when it closes, when it waits, how fast it closes.

#include "sim/driveline/auto_clutch.h"

#include <gtest/gtest.h>

namespace redline {
namespace {

constexpr double kDt = 1.0 / 240;

struct ClutchRun {
  ClutchSettings clutch;
  EngineSettings engine;
  AutoClutch auto_clutch;

  /// `seconds` of ticks in gear (drive engaged) with the engine at `rpm`, the clutch not locked
  /// and no clutch pedal; the last engagement.
  double inGear(double rpm, double throttle, double seconds) {
    double e = 0;
    for (double t = 0; t < seconds; t += kDt) {
      e = auto_clutch.update(clutch, engine, true, rpm, throttle, false, 0.0, kDt);
    }
    return e;
  }
};

}  // namespace

// A change down under braking leaves the clutch open with the engine rev-matched to the road in
// the new gear, well above the bite (4900 rpm in 4th at 178 km/h on the R8). With the throttle
// shut it must close again: left open, the engine idled down through the braking zone and the
// clutch, closing on the throttle at the apex, pulled the car back at 0.3 g.
TEST(AutoClutch, ClosesAfterAChangeDownWithTheThrottleShut) {
  ClutchRun run;
  EXPECT_DOUBLE_EQ(run.inGear(4900, 0.0, run.clutch.engage_time_s + 0.05), 1.0);
}

// It closes over engage_time_s, not at once: half way through it is half closed.
TEST(AutoClutch, ClosesOverTheEngageTime) {
  ClutchRun run;
  const double half = run.inGear(4900, 0.0, run.clutch.engage_time_s / 2);
  EXPECT_NEAR(half, 0.5, 2 * kDt / run.clutch.engage_time_s);
}

// Standing still at idle with the throttle shut the clutch waits for the pedal: no creep.
TEST(AutoClutch, AStationaryCarWithTheThrottleShutDoesNotCreep) {
  ClutchRun run;
  EXPECT_DOUBLE_EQ(run.inGear(run.engine.idle_rpm, 0.0, 2.0), 0.0);
}

// With the throttle shut the engine must turn clear of the bite before the clutch closes: an
// engine just above the slip speed (rpm_slip = 1.2·idle with no throttle) is not yet matched.
TEST(AutoClutch, WithTheThrottleShutItWaitsForTheEngineAboveTheBite) {
  ClutchRun run;
  EXPECT_DOUBLE_EQ(run.inGear(1.2 * run.engine.idle_rpm + 200, 0.0, 1.0), 0.0);
}

// Pulling away with the throttle open it slips, held near the slip speed (engagement ½ there).
TEST(AutoClutch, PullingAwayItSlipsAtTheSlipSpeed) {
  ClutchRun run;
  const double slip_rpm = 1.2 * run.engine.idle_rpm + 0.5 * (run.clutch.launch_rpm - 1.2 * run.engine.idle_rpm);
  EXPECT_NEAR(run.inGear(slip_rpm, 0.5, 1.0), 0.5, 1e-9);
}

// Out of gear or shifting it opens at once, and a clutch pedal overrides it.
TEST(AutoClutch, OpensAtOnceOutOfGearAndThePedalOverridesIt) {
  ClutchRun run;
  run.auto_clutch.engageFully();
  EXPECT_DOUBLE_EQ(run.auto_clutch.update(run.clutch, run.engine, false, 5000, 1.0, true, 0.0, kDt), 0.0);
  run.auto_clutch.engageFully();
  EXPECT_DOUBLE_EQ(run.auto_clutch.update(run.clutch, run.engine, true, 5000, 1.0, true, 0.75, kDt), 0.25);
}

}  // namespace redline
