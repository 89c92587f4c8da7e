// The rollover manoeuvres (issue 16): NHTSA's fishhook, ISO 3888-2's double lane change and
// ISO 7401's step steer lift no wheel of a road car with the R8's track and centre-of-mass height
// more than 50 mm, on either model; and the same manoeuvres do roll a car whose static stability
// factor t/2h is below its tires' grip, so the measurement can see a rollover when there is one.

#include <gtest/gtest.h>

#include "sim/scenarios/fishhook.h"
#include "sim/scenarios/lane_change.h"
#include "sim/scenarios/step_steer.h"
#include "test_car.h"

namespace redline {
namespace {

constexpr double kMaxLiftMm = 50.0;

class RolloverScenarios : public ::testing::TestWithParam<VehicleModel> {
 protected:
  [[nodiscard]] ScenarioOptions options() const { return {.model = GetParam()}; }
};

// The car these tests are about: the shipped R8 (Audi: 1.632 m / 1.593 m track; 0.47 m centre of
// mass, an estimate), t/2h = 1.7.
TEST(RolloverCar, IsARoadCarWithTheR8sTrackAndCentreOfMass) {
  const ChassisSettings& c = test::shippedR8().chassis;
  EXPECT_NEAR(c.track_front_m, 1.64, 0.02);
  EXPECT_NEAR(c.track_rear_m, 1.60, 0.02);
  EXPECT_GE(c.cg_height_m, 0.45);
  EXPECT_LE(c.cg_height_m, 0.50);
}

TEST_P(RolloverScenarios, FishhookLiftsNoWheel) {
  const FishhookResult r = runFishhook(test::shippedR8(), options());
  ASSERT_EQ(r.runs.size(), 8u);  // 35, 40, 45, 50 mph, each way.
  EXPECT_GT(r.amplitude_deg, r.steer_0_3g_deg);
  EXPECT_LE(r.max_wheel_lift_mm, kMaxLiftMm);
  EXPECT_FALSE(r.rolled);
}

TEST_P(RolloverScenarios, StepSteerLiftsNoWheelEvenAtFullLock) {
  const StepSteerResult r = runStepSteer(test::shippedR8(), options());
  ASSERT_EQ(r.runs.size(), 6u);
  EXPECT_LE(r.max_wheel_lift_mm, kMaxLiftMm);
  EXPECT_FALSE(r.rolled);
  // ISO 7401's step reaches its 4 m/s² (0.41 g) within a tenth of g.
  EXPECT_NEAR(r.runs[0].lateral_g, 0.41, 0.1);
}

TEST_P(RolloverScenarios, LaneChangeLiftsNoWheelAndPassesAtSomeSpeed) {
  const LaneChangeResult r = runLaneChange(test::shippedR8(), options());
  EXPECT_GT(r.max_entry_kmh, 40.0);
  // The last run, the one that touched a cone, is the fastest and the hardest; it counts too.
  EXPECT_LE(r.max_wheel_lift_mm, kMaxLiftMm);
  EXPECT_FALSE(r.rolled);
}

// A car whose centre of mass is so high that t/2h = 1.61 / 2.2 = 0.73 is below the tires' grip
// at the load they carry as the inner wheels lift: the fishhook must tip it. The tires' μ falls
// with load on both models (the classic's step-function μ 1.0 keeps 0.85 at twice the static
// load, raycast_tire_vehicle.h), so 0.9 m (t/2h 0.89) no longer tips the classic.
TEST_P(RolloverScenarios, FishhookRollsACarWithAStabilityFactorBelowItsGrip) {
  CarSettings tall = test::shippedR8();
  tall.chassis.cg_height_m = 1.1;
  const FishhookResult r = runFishhook(tall, options());
  EXPECT_GT(r.max_wheel_lift_mm, kMaxLiftMm);
  EXPECT_TRUE(r.rolled);
}

INSTANTIATE_TEST_SUITE_P(BothModels, RolloverScenarios,
                         ::testing::Values(VehicleModel::Sim, VehicleModel::Classic),
                         [](const auto& param_info) {
                           return std::string(param_info.param == VehicleModel::Sim ? "Sim" : "Classic");
                         });

}  // namespace
}  // namespace redline

namespace redline {
namespace {

// Stability control at work on the sim model: the full-lock step overshoots its yaw rate less, and
// the lane change is passed at least as fast (measured: 22% → 16%, 58 → 64 km/h).
TEST(StabilityControlScenarios, CalmsTheFullLockStepAndHelpsTheLaneChange) {
  CarSettings with = test::shippedR8();
  with.sim.assists.stability_control = true;
  CarSettings without = test::shippedR8();
  without.sim.assists.stability_control = false;
  const ScenarioOptions sim{.model = VehicleModel::Sim};
  const StepSteerResult a = runStepSteer(without, sim), b = runStepSteer(with, sim);
  ASSERT_EQ(a.runs.back().step, "full_lock");
  EXPECT_LT(b.runs.back().yaw_overshoot_pct, a.runs.back().yaw_overshoot_pct);
  EXPECT_GE(runLaneChange(with, sim).max_entry_kmh, runLaneChange(without, sim).max_entry_kmh);
}

}  // namespace
}  // namespace redline
