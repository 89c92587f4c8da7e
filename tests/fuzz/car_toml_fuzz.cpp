// Fuzzes the car file reader (assets/car_loader.h) on TOML held in memory.
#include <cstddef>
#include <cstdint>

#include "assets/car_loader.h"
#include "fuzz_support.h"

using namespace redline;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const Result<CarSettings> car = parseCarToml(fuzz::asText(data, size), "fuzz/car.toml");
  if (!car) {
    fuzz::checkOneLine(car.error());
    return 0;
  }
  // Every number comes through a bounds check that refuses NaN and infinity; the physics divides
  // by the masses, radii and ratios, so a zero or a non-finite one would be a loader bug.
  const CarSettings& c = car.value();
  fuzz::check(c.chassis.mass_kg > 0 && std::isfinite(c.chassis.mass_kg), "mass > 0");
  fuzz::checkFinite(c.chassis.wheelbase_m, "chassis.wheelbase_m");
  fuzz::checkFinite(c.chassis.cg_height_m, "chassis.cg_height_m");
  fuzz::checkFinite(c.chassis.front_weight_fraction, "chassis.front_weight_fraction");
  for (const WheelSettings* w : {&c.front_wheel, &c.rear_wheel}) {
    fuzz::check(w->rolling_radius_m > 0 && std::isfinite(w->rolling_radius_m), "rolling radius > 0");
    fuzz::check(w->inertia_kg_m2 > 0 && std::isfinite(w->inertia_kg_m2), "wheel inertia > 0");
  }
  for (const TireSettings* t : {&c.front_tire, &c.rear_tire}) {
    fuzz::checkFinite(t->peak_mu, "tire.peak_mu");
    fuzz::checkFinite(t->slide_mu, "tire.slide_mu");
    fuzz::checkFinite(t->nominal_load_N, "tire.nominal_load_N");
  }
  fuzz::checkFinite(c.engine.idle_rpm, "engine.idle_rpm");
  fuzz::checkFinite(c.engine.limiter_rpm, "engine.limiter_rpm");
  fuzz::check(c.engine.inertia_kg_m2 > 0 && std::isfinite(c.engine.inertia_kg_m2), "engine inertia > 0");
  for (const TorquePoint& p : c.engine.torque_curve) {
    fuzz::checkFinite(p.rpm, "engine.torque_curve rpm");
    fuzz::checkFinite(p.torque_Nm, "engine.torque_curve torque");
  }
  fuzz::check(!c.gearbox.forward_ratios.empty(), "at least one forward gear");
  for (double r : c.gearbox.forward_ratios) fuzz::check(r > 0 && std::isfinite(r), "gear ratio > 0");
  fuzz::check(c.gearbox.final_drive > 0 && std::isfinite(c.gearbox.final_drive), "final drive > 0");
  fuzz::checkFinite(c.aero.drag_coefficient, "aero.drag_coefficient");
  fuzz::checkFinite(c.aero.frontal_area_m2, "aero.frontal_area_m2");
  fuzz::checkFinite(c.visual.scale, "visual.scale");
  return 0;
}
