// The in-gear scenario: one gear held, full throttle, timed between two speeds. Its structure on
// both models, and the sim model against evo's figures for the R8 4.2.

#include <gtest/gtest.h>

#include <cmath>

#include "core/units.h"
#include "sim/scenarios/in_gear.h"
#include "test_car.h"

namespace redline {
namespace {

const ScenarioOptions kSim{.model = VehicleModel::Sim};
const ScenarioOptions kClassic{.model = VehicleModel::Classic};

// What every run must be, whatever its time: held in its gear with no shift, the speed rising
// tick by tick, and the engine turning with the road (the rpm ratio is the speed ratio when the
// gear and clutch hold: 70/50 = 1.4, 130/110 = 1.18).
void expectHeldInGear(const InGearRun& run, int gear) {
  EXPECT_EQ(run.gear, gear);
  EXPECT_EQ(run.min_gear, gear);
  EXPECT_EQ(run.max_gear, gear);
  EXPECT_FALSE(run.shifted);
  EXPECT_TRUE(run.speed_monotonic);
  ASSERT_TRUE(run.time_s.has_value());
  EXPECT_TRUE(std::isfinite(*run.time_s));
  EXPECT_GT(*run.time_s, 0.0);
  ASSERT_GT(run.rpm_from, 0.0);
  EXPECT_NEAR(run.rpm_to / run.rpm_from, run.to_mps / run.from_mps, 0.03);
}

void expectStructure(const InGearResult& r) {
  expectHeldInGear(r.fourth_50_70_mph, 4);
  expectHeldInGear(r.sixth_110_130_mph, 6);
  EXPECT_DOUBLE_EQ(r.fourth_50_70_mph.from_mps, 50 * units::kMphToMps);
  EXPECT_DOUBLE_EQ(r.sixth_110_130_mph.to_mps, 130 * units::kMphToMps);
  // The same 20 mph in 6th, at 2.6 times the drag and with 0.66 of 4th's ratio, takes longer.
  ASSERT_TRUE(r.fourth_50_70_mph.time_s && r.sixth_110_130_mph.time_s);
  EXPECT_GT(*r.sixth_110_130_mph.time_s, *r.fourth_50_70_mph.time_s);
}

}  // namespace

TEST(InGearScenario, SimHoldsEachGearAndTheSpeedOnlyRises) {
  expectStructure(runInGearTests(test::shippedR8(), kSim));
}

TEST(InGearScenario, ClassicHoldsEachGearAndTheSpeedOnlyRises) {
  expectStructure(runInGearTests(test::shippedR8(), kClassic));
}

TEST(InGearScenario, AnEngineTooWeakForTheGearNeverStopsTheClock) {
  // 60 N·m through 6th gives ~510 N at the wheels, under the ~1300 N of drag and rolling
  // resistance at 110 mph: the car cannot reach 130 mph, and the run says so.
  CarSettings car = test::shippedR8();
  car.engine.torque_curve = {{0, 60}, {9000, 60}};
  const InGearRun run = runInGear(car, kSim, 6, 110 * units::kMphToMps, 130 * units::kMphToMps);
  EXPECT_FALSE(run.time_s.has_value());
}

TEST(InGearScenario, ACarWithoutTheGearHasNoFigureForIt) {
  CarSettings car = test::shippedR8();
  car.gearbox.forward_ratios.pop_back();  // A five-speed.
  const InGearResult r = runInGearTests(car, kSim);
  EXPECT_TRUE(r.fourth_50_70_mph.time_s.has_value());
  EXPECT_FALSE(r.sixth_110_130_mph.time_s.has_value());
  EXPECT_EQ(r.sixth_110_130_mph.max_gear, 5);
}

TEST(InGearScenario, TheSameRunHashesTheSame) {
  EXPECT_EQ(runInGearTests(test::shippedR8(), kSim).state_hash,
            runInGearTests(test::shippedR8(), kSim).state_hash);
}

TEST(SimInGearScenario, WithinTenPercentOfEvosFigures) {
  // evo, "RS6 Avant vs R8" (VBOX): 50–70 mph in 4th 3.4 s, 110–130 mph in 6th 7.2 s. The issue's
  // band is 10%; docs/validation.md gives the reason for each error.
  const InGearResult r = runInGearTests(test::shippedR8(), kSim);
  ASSERT_TRUE(r.fourth_50_70_mph.time_s && r.sixth_110_130_mph.time_s);
  EXPECT_NEAR(*r.fourth_50_70_mph.time_s, 3.4, 0.10 * 3.4);
  EXPECT_NEAR(*r.sixth_110_130_mph.time_s, 7.2, 0.10 * 7.2);
}

}  // namespace redline
