// A tuning change reaches the car through Simulation::queueSettings (what GameSession's
// applySettings, the game's tuning path, calls) at the next tick, and does what it says: a
// lower drag coefficient Cx gives a higher top speed.

#include <gtest/gtest.h>

#include "app/game/game_session.h"
#include "assets/car_loader.h"
#include "sim/scenarios/proving_ground_rig.h"

namespace redline {
namespace {

CarSettings r8() {
  const Result<CarSettings> car = loadCarFile(std::string(REDLINE_DATA_DIR) + "/cars/audi_r8.toml");
  EXPECT_TRUE(car) << car.error().message();
  return car.value();
}

/// Speed after `seconds` flat out from 250 km/h on the proving ground, with `cx` queued after
/// the settle, as the tuning panel would between two ticks (km/h).
double speedAfter(double cx, double seconds) {
  const CarSettings car = r8();
  ProvingGroundRig rig(car, ScenarioOptions{});
  rig.settle();
  CarSettings tuned = car;
  tuned.aero.drag_coefficient = cx;
  rig.simulation().queueSettings(0, tuned);
  EXPECT_DOUBLE_EQ(rig.car().aero.drag_coefficient, car.aero.drag_coefficient) << "applied before the tick";
  rig.step(DriverInput{});
  EXPECT_DOUBLE_EQ(rig.car().aero.drag_coefficient, cx) << "not applied at the next tick";
  rig.simulation().vehicle(0).setForwardSpeed(250 / 3.6);
  DriverInput flat_out;
  flat_out.throttle = 1;
  const double end = rig.time() + seconds;
  while (rig.time() < end) rig.step(flat_out);
  return rig.state().forward_speed_mps * 3.6;
}

TEST(TuningApply, LowerDragCoefficientGivesHigherTopSpeed) {
  const double stock = speedAfter(0.34, 25);
  const double slippery = speedAfter(0.20, 25);
  // Top speed is where drive force = ½ρ·Cx·A·v²: v ∝ Cx^(−1/3) at equal power, so 0.20 instead of
  // 0.34 should be ~19 % faster where the gearing allows; ask for a clear 5 %.
  EXPECT_GT(slippery, stock * 1.05) << "stock " << stock << " km/h, Cx 0.20 " << slippery << " km/h";
}

}  // namespace
}  // namespace redline
