// The sim car at full throttle on the flat, its gear chosen as the AI chooses it (gear_choice.h,
// a manual box as the race field gives the AI), against the plan's drive model (car_limits.h:
// the engine through the shift map's gear, the spinning mass, drag) with the tires' rolling
// resistance added, integrated in time from the same 60 km/h. Found so: on the straights the AI
// ran 5-14 km/h under its plan at full throttle, and the plan and the bound changed gear in no
// time and (the plan) rolled for free; the car is what the car file says, so the models were
// wrong. The lap-time bound now coasts for gearbox.shift_time_s at each change up
// (laptime_solver.cpp); these hold what it assumes.

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "core/units.h"
#include "sim/aero/aero.h"
#include "sim/ai/car_limits.h"
#include "sim/ai/gear_choice.h"
#include "sim/drivers/path_steering.h"
#include "sim/scenarios/proving_ground_rig.h"
#include "test_car.h"

namespace redline {
namespace {

struct FullThrottleRun {
  std::vector<double> shift_loss_s;  ///< Per change up: the drive time the car fell behind the model.
  /// The largest |a_car − a_model| in gear, averaged over each 10 km/h from 80 to 250 (m/s²).
  double worst_in_gear_mps2 = 0;
};

FullThrottleRun fullThrottleFromRest(const CarSettings& base) {
  CarSettings car = base;
  car.gearbox.shift_map = true;
  car.gearbox.mode = ShiftMode::Manual;
  const CarLimits l = carLimits(car, VehicleModel::Sim, 0.97);
  const double c_rr = car.rear_tire.rolling_resistance_coefficient;
  ProvingGroundRig rig(car, ScenarioOptions{});
  rig.settle();
  const Vec3 start = rig.state().position;
  FullThrottleRun run;
  double model_v = -1, last_v = 0, gap_at_shift = 0;
  std::vector<double> bin_sum(30, 0.0), bin_n(30, 0.0);
  bool was_shifting = false;
  int since_shift = 1000, settle_ticks = 0;
  const int after_ticks = static_cast<int>(0.25 / rig.dt());
  for (int i = 0; i < static_cast<int>(60 / rig.dt()); ++i) {
    DriverInput in;
    in.throttle = 1.0f;
    in.steer = static_cast<float>(steerAlongLine(rig.state(), start, 0.0));
    in.gear = chooseGear(l, rig.state(), 500);
    rig.step(in);
    const VehicleState& s = rig.state();
    const double v = s.forward_speed_mps;
    const double a = (v - last_v) / rig.dt();
    last_v = v;
    if (model_v < 0 && v > 60 / 3.6) model_v = v;
    if (model_v < 0) continue;
    // dv/dt = (F_engine − drag − C_rr·(m·g + downforce)) / m_accelerated.
    const double m = l.acceleratedMassKg(model_v);
    const double model_a =
        (l.engineForceN(model_v) - dragForceN(l.aero, model_v) -
         c_rr * (l.mass_kg * units::kGravity + downforceN(l.aero, model_v))) / m;
    model_v += model_a * rig.dt();
    if (s.shifting && !was_shifting) gap_at_shift = model_v - v;
    if (!s.shifting && was_shifting) since_shift = 0;
    if (++since_shift == after_ticks) {
      run.shift_loss_s.push_back((model_v - v - gap_at_shift) / (l.engineForceN(v) / l.acceleratedMassKg(v)));
    }
    was_shifting = s.shifting;
    const double kmh = units::mpsToKmh(v);
    if (since_shift > after_ticks && !s.shifting && kmh > 80 && kmh < 250 && ++settle_ticks > 60) {
      const double plan_a = (l.engineForceN(v) - dragForceN(l.aero, v) -
                             c_rr * (l.mass_kg * units::kGravity + downforceN(l.aero, v))) / l.acceleratedMassKg(v);
      bin_sum[static_cast<std::size_t>(kmh / 10)] += a - plan_a;
      bin_n[static_cast<std::size_t>(kmh / 10)] += 1;
    }
    if (since_shift <= after_ticks) settle_ticks = 0;
    if (kmh > 260) break;
  }
  for (std::size_t b = 0; b < bin_n.size(); ++b) {
    if (bin_n[b] > 0) run.worst_in_gear_mps2 = std::max(run.worst_in_gear_mps2, std::fabs(bin_sum[b] / bin_n[b]));
  }
  return run;
}

// Each change up leaves the car behind an instant change by close to the gearbox's shift time
// of drive (no drive while it changes, the clutch closing quickly after): what the bound takes.
TEST(PlanAcceleration, EachChangeUpCostsAboutTheShiftTimeOfDrive) {
  const CarSettings& car = test::shippedR8();
  const FullThrottleRun run = fullThrottleFromRest(car);
  ASSERT_GE(run.shift_loss_s.size(), 4u);  // 2nd to 6th between 60 and 260 km/h.
  for (double loss : run.shift_loss_s) {
    EXPECT_GT(loss, 0.6 * car.gearbox.shift_time_s);
    EXPECT_LT(loss, 1.3 * car.gearbox.shift_time_s);
  }
}

// In gear, the car pulls as the engine through the gear, less drag and rolling resistance, says,
// to within the tires' longitudinal slip (1-6 %, which turns the engine faster than the road speed
// says and moves it along its torque curve).
TEST(PlanAcceleration, InGearTheCarPullsAsTheEngineLessDragAndRollingSays) {
  const FullThrottleRun run = fullThrottleFromRest(test::shippedR8());
  EXPECT_LT(run.worst_in_gear_mps2, 0.15);  // Measured: 0.11 at worst (a 10 km/h bin).
}

}  // namespace
}  // namespace redline
