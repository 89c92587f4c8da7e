#include "sim/laptime/laptime_solver.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/units.h"
#include "laptime_test_car.h"
#include "sim/laptime/grip_limits.h"
#include "sim/laptime/wheel_drive.h"

namespace redline {
namespace {

using test::circlePath;
using test::roundNumberCar;
using test::stadiumPath;
using test::straightPath;

TEST(LapTimeSolver, CircleWithoutDownforceRunsAtRootMuGR) {
  const double r = 100;
  const LapTimeCar car = roundNumberCar();
  const Result<LapTimeResult> lap = simulateLap(circlePath(r), car);
  ASSERT_TRUE(lap) << lap.error().message();
  const double v = std::sqrt(car.mu * units::kGravity * r);
  EXPECT_NEAR(lap.value().min_speed_mps, v, 0.001 * v);
  EXPECT_NEAR(lap.value().max_speed_mps, v, 0.001 * v);
  const double t = 2 * units::kPi * r / v;
  EXPECT_NEAR(lap.value().lap_time_s, t, 0.001 * t);
  EXPECT_NEAR(lap.value().corner_share, 1.0, 1e-9);
}

TEST(LapTimeSolver, DownforceRaisesCornerSpeedAsTheClosedFormSays) {
  const double r = 100;
  LapTimeCar car = roundNumberCar();
  const double flat = std::sqrt(car.mu * units::kGravity * r);
  car.lift_area_m2 = 3;
  // μ(m·g + ½ρ·ClA·v²) = m·v²/r  ⇒  v² = μ·g / (1/r − μ·ρ·ClA/(2m)).
  const double c = 0.5 * car.air_density_kg_m3 * car.lift_area_m2 / car.mass_kg;
  const double v = std::sqrt(car.mu * units::kGravity / (1 / r - car.mu * c));
  const Result<LapTimeResult> lap = simulateLap(circlePath(r), car);
  ASSERT_TRUE(lap) << lap.error().message();
  EXPECT_GT(v, 1.15 * flat);
  EXPECT_NEAR(lap.value().min_speed_mps, v, 0.001 * v);
  EXPECT_NEAR(lap.value().lap_time_s, 2 * units::kPi * r / v, 0.001 * 2 * units::kPi * r / v);
}

TEST(LapTimeSolver, StraightGivesTheEnginesAccelerationAndTheDragLimitedTopSpeed) {
  LapTimeCar car = roundNumberCar();
  car.drag_area_m2 = 0.8;  // Drag ½·1.25·0.8·v² = 0.5·v²: equal to the 4000 N pull at √8000 m/s.
  const Result<LapTimeResult> run = simulateLap(straightPath(12000), car);
  ASSERT_TRUE(run) << run.error().message();
  const std::vector<double>& v = run.value().speed_mps;
  // Over the first metre from rest: v₁² = 2·a·1 m, a = F/m = 4 m/s² (drag is 0.0005 v²).
  EXPECT_NEAR(v[1] * v[1] / 2, 4000.0 / car.mass_kg, 0.001 * 4.0);
  EXPECT_EQ(run.value().limit[1], SpeedLimit::Power);
  const double top = std::sqrt(8000.0);
  EXPECT_NEAR(run.value().max_speed_mps, top, 0.001 * top);
  EXPECT_LE(run.value().max_speed_mps, top + 1e-9);
  EXPECT_NEAR(flatTopSpeed(car).speed_mps, top, 1e-6);
  EXPECT_FALSE(flatTopSpeed(car).rev_limited);
}

// Two gears, 8000 N in 1st to its limiter at 65.45 m/s, then 4000 N in 2nd; no drag, rolling or
// spinning mass, so a change up coasts at a constant speed for the shift time. From rest to
// 600 m (the road ends at 1000 m, braked for): 1st to 65.45 m/s in v²/(2·8) m, the shift's v·t_s m
// at that speed, the rest in 2nd at 4 m/s², each phase in closed form.
TEST(LapTimeSolver, AChangeUpCoastsForTheShiftTime) {
  LapTimeCar car = roundNumberCar();
  car.gear_ratios = {2.0, 1.0};
  const double change = 10000 * units::kRpmToRadPerS / 8 * 0.5;
  const auto closedForm = [&](double shift_s) {
    const double first_m = change * change / (2 * 8.0), coast_m = change * shift_s;
    const double end = std::sqrt(change * change + 2 * 4.0 * (600 - first_m - coast_m));
    return change / 8.0 + shift_s + (end - change) / 4.0;
  };
  for (const double shift_s : {0.0, 0.5}) {
    car.shift_time_s = shift_s;
    const Result<LapTimeResult> run = simulateLap(straightPath(1000), car);
    ASSERT_TRUE(run) << run.error().message();
    EXPECT_NEAR(run.value().elapsed_s[600], closedForm(shift_s), 0.002 * closedForm(shift_s)) << shift_s;
  }
  EXPECT_GT(closedForm(0.5) - closedForm(0.0), 0.1);  // The shift costs a time the tolerance sees.
}

TEST(LapTimeSolver, ARevLimitBelowTheDragLimitCapsTheTopSpeed) {
  LapTimeCar car = roundNumberCar();
  car.drag_area_m2 = 0.8;
  car.limiter_rpm = car.top_gear_rpm_cap = 5000;  // 5000 rpm / 4 · 0.5 m = 65.4 m/s < √8000.
  const double cap = 5000 * units::kRpmToRadPerS / 4 * 0.5;
  EXPECT_NEAR(flatTopSpeed(car).speed_mps, cap, 1e-6);
  EXPECT_TRUE(flatTopSpeed(car).rev_limited);
  const Result<LapTimeResult> run = simulateLap(straightPath(3000), car);
  ASSERT_TRUE(run) << run.error().message();
  EXPECT_LE(run.value().max_speed_mps, cap * 1.001);
}

TEST(LapTimeSolver, BackwardPassNeverBrakesHarderThanTheLimit) {
  LapTimeCar car = roundNumberCar();
  car.drag_area_m2 = 0.8;
  car.cg_height_m = 0.5;  // Load moves forward under braking: the bias limits, not μ·m·g.
  car.brake_front_bias = 0.6;
  const LapPath path = stadiumPath(800, 30);
  const Result<LapTimeResult> lap = simulateLap(path, car);
  ASSERT_TRUE(lap) << lap.error().message();
  const LapTimeResult& r = lap.value();
  const std::size_t n = path.curvature.size();
  int braking_steps = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    const double decel = (r.speed_mps[i] * r.speed_mps[i] - r.speed_mps[j] * r.speed_mps[j]) / (2 * path.step_m[i]);
    if (decel <= 0) continue;
    ++braking_steps;
    PathPoint p;
    p.curvature = path.curvature[j];
    const double v = r.speed_mps[j];
    const double limit = (brakeLimitN(car, p, v) * ellipseShare(car, p, v) + car.dragN(v)) / car.mass_kg;
    EXPECT_LE(decel, limit * (1 + 1e-9)) << "step " << i;
    // And never more than the tires' whole grip.
    EXPECT_LE(decel, car.mu * units::kGravity + car.dragN(v) / car.mass_kg) << "step " << i;
  }
  EXPECT_GT(braking_steps, 50);
  EXPECT_GT(r.brake_share, 0.05);
  EXPECT_GT(r.power_share, 0.3);
  EXPECT_NEAR(r.corner_share + r.power_share + r.traction_share + r.brake_share + r.rev_limit_share, 1, 1e-9);
}

TEST(LapTimeSolver, ForwardPassNeverPullsHarderThanTheEngine) {
  LapTimeCar car = roundNumberCar();
  car.drag_area_m2 = 0.8;
  const LapPath path = stadiumPath(800, 30);
  const Result<LapTimeResult> lap = simulateLap(path, car);
  ASSERT_TRUE(lap) << lap.error().message();
  const LapTimeResult& r = lap.value();
  for (std::size_t i = 0; i + 1 < path.curvature.size(); ++i) {
    const double accel = (r.speed_mps[i + 1] * r.speed_mps[i + 1] - r.speed_mps[i] * r.speed_mps[i]) / 2;
    EXPECT_LE(accel, 4.0 * (1 + 1e-9)) << "step " << i;
  }
}

TEST(LapTimeSolver, ElapsedTimeAddsUpToTheLap) {
  LapTimeCar car = roundNumberCar();
  car.drag_area_m2 = 0.8;
  const Result<LapTimeResult> lap = simulateLap(stadiumPath(500, 40), car);
  ASSERT_TRUE(lap) << lap.error().message();
  const LapTimeResult& r = lap.value();
  EXPECT_EQ(r.elapsed_s.front(), 0);
  EXPECT_GT(r.elapsed_s.back(), 0.99 * r.lap_time_s);
  EXPECT_LT(r.elapsed_s.back(), r.lap_time_s);
  EXPECT_NEAR(r.length_m, 2 * 500 + 2 * std::lround(units::kPi * 40) * (units::kPi * 40 / std::lround(units::kPi * 40)), 1e-6);
}

TEST(LapTimeSolver, BadInputIsAnErrorNotACrash) {
  const LapTimeCar car = roundNumberCar();
  const Result<LapTimeResult> empty = simulateLap(LapPath{}, car);
  ASSERT_FALSE(empty);
  EXPECT_NE(empty.error().message().find("path"), std::string::npos);

  LapTimeCar massless = car;
  massless.mass_kg = 0;
  const Result<LapTimeResult> no_mass = simulateLap(circlePath(50), massless);
  ASSERT_FALSE(no_mass);
  EXPECT_NE(no_mass.error().message().find("mass_kg"), std::string::npos);

  LapPath zero_step = circlePath(50);
  zero_step.step_m[7] = 0;
  ASSERT_FALSE(simulateLap(zero_step, car));

  LapPath nan_curve = circlePath(50);
  nan_curve.curvature[3] = std::nan("");
  ASSERT_FALSE(simulateLap(nan_curve, car));

  LapPath short_banking = circlePath(50);
  short_banking.banking_rad = {0.1};
  ASSERT_FALSE(simulateLap(short_banking, car));

  LapTimeCar no_gears = car;
  no_gears.gear_ratios.clear();
  ASSERT_FALSE(simulateLap(circlePath(50), no_gears));

  LapTimeCar no_engine = car;
  no_engine.torque_curve.clear();
  ASSERT_FALSE(simulateLap(circlePath(50), no_engine));
}

TEST(LapTimeSolver, AClimbTheCarCannotMakeIsAnError) {
  LapTimeCar car = roundNumberCar();
  LapPath hill = straightPath(200);
  hill.grade.assign(hill.curvature.size(), 1.0);  // 45°: g·sin 45° = 6.9 m/s² > 4 m/s² of pull.
  const Result<LapTimeResult> run = simulateLap(hill, car);
  ASSERT_FALSE(run);
  EXPECT_NE(run.error().message().find("stops"), std::string::npos);
}

}  // namespace
}  // namespace redline

namespace redline {
namespace {

TEST(LapTimeSolver, TheLapIsTheSameWhereverThePathStarts) {
  LapTimeCar car = test::roundNumberCar();
  car.drag_area_m2 = 0.8;
  const LapPath path = test::stadiumPath(600, 35);
  const Result<LapTimeResult> lap = simulateLap(path, car);
  ASSERT_TRUE(lap) << lap.error().message();
  for (std::size_t shift : {1u, 137u, 700u}) {
    LapPath turned = path;
    std::rotate(turned.curvature.begin(), turned.curvature.begin() + static_cast<std::ptrdiff_t>(shift),
                turned.curvature.end());
    std::rotate(turned.step_m.begin(), turned.step_m.begin() + static_cast<std::ptrdiff_t>(shift), turned.step_m.end());
    const Result<LapTimeResult> again = simulateLap(turned, car);
    ASSERT_TRUE(again) << again.error().message();
    EXPECT_NEAR(again.value().lap_time_s, lap.value().lap_time_s, 1e-9 * lap.value().lap_time_s) << shift;
    EXPECT_NEAR(again.value().speed_mps[0], lap.value().speed_mps[shift], 1e-9) << shift;
  }
}

TEST(LapTimeSolver, AClimbTakesGravitysShareFromTheAcceleration) {
  const LapTimeCar car = test::roundNumberCar();
  LapPath hill = test::straightPath(100);
  const double grade = 0.2;
  hill.grade.assign(hill.curvature.size(), grade);
  const Result<LapTimeResult> run = simulateLap(hill, car);
  ASSERT_TRUE(run) << run.error().message();
  // a = F/m − g·sin(atan 0.2) over the first metre.
  const double a = 4.0 - units::kGravity * grade / std::sqrt(1 + grade * grade);
  EXPECT_NEAR(run.value().speed_mps[1] * run.value().speed_mps[1] / 2, a, 1e-9);
}

}  // namespace
}  // namespace redline

namespace redline {
namespace {

TEST(LapTimeSolver, TheEngineAlsoSpinsUpItselfAndTheWheels) {
  LapTimeCar car = test::roundNumberCar();
  car.engine_inertia_kg_m2 = 1.0;       // 1 × 4² / 0.5² = 64 kg on the road.
  car.wheels_equivalent_mass_kg = 36;
  const Result<LapTimeResult> run = simulateLap(test::straightPath(100), car);
  ASSERT_TRUE(run) << run.error().message();
  EXPECT_NEAR(run.value().speed_mps[1] * run.value().speed_mps[1] / 2, 4000.0 / (1000 + 64 + 36), 1e-9);
}

TEST(LapTimeSolver, WeakBrakesAlsoStopTheWheelsSpin) {
  LapTimeCar car = test::roundNumberCar();
  car.brake_torque_Nm = 1000;           // 2000 N at the road, far below the tires' 14.7 kN.
  car.wheels_equivalent_mass_kg = 60;
  const LapPath path = test::stadiumPath(1000, 20);
  const Result<LapTimeResult> lap = simulateLap(path, car);
  ASSERT_TRUE(lap) << lap.error().message();
  const LapTimeResult& r = lap.value();
  double hardest = 0;
  for (std::size_t i = 0; i < path.curvature.size(); ++i) {
    const std::size_t j = (i + 1) % path.curvature.size();
    hardest = std::max(hardest, (r.speed_mps[i] * r.speed_mps[i] - r.speed_mps[j] * r.speed_mps[j]) / (2 * path.step_m[i]));
  }
  EXPECT_NEAR(hardest, 2000.0 / (1000 + 60), 1e-9);
}

}  // namespace
}  // namespace redline
