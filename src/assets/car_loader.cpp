#include "assets/car_loader.h"

#include <toml++/toml.h>

#include <cmath>

#include "assets/io/regular_file.h"
#include "assets/toml_table_reader.h"
#include "sim/vehicle/raycast_geometry.h"

namespace redline {
namespace {

using R = TomlTableReader;

// The envelope of what Redline simulates as a car: from a 50 kg kart to a 60 t truck. A value
// outside it is a typo or a hostile file, not a vehicle: a drag coefficient of 1e6 took the sim
// to 7e26 km/h, springs of 4e9 N/m ring at ~1 kHz, above what a 240 Hz tick can integrate.
// Each bound sits well past the most extreme real vehicle of its kind, named beside it.
constexpr double kMinCarMassKg = 50;            // a racing kart without its driver is ~75 kg
constexpr double kMaxCarMassKg = 60000;         // a 6-axle 44 t lorry, with margin
constexpr double kMaxPowerHp = 5000;            // the Koenigsegg Gemera, 1700 hp; top-fuel dragsters ~11000, not road cars
constexpr double kMaxEngineRpm = 25000;         // a 2006 F1 V8 revved to 20000
constexpr double kMaxEngineTorqueNm = 20000;    // a lorry's diesel, 3500 N·m at the crank
constexpr double kMaxFrictionMu = 5;            // a racing slick on a warm surface, ~1.8
constexpr double kMaxSpringNPerM = 1e7;         // an F1 car's wheel rate, ~3e5 N/m
constexpr double kMaxDamperNsPerM = 1e6;        // a lorry's damper, ~5e4 N·s/m

void readSpec(R t, CarSpec& s) {
  s.length_m = t.number("length_m", Bounds::openClosed(0, 30), "m");
  s.width_m = t.number("width_m", Bounds::openClosed(0, 5), "m");
  s.height_m = t.number("height_m", Bounds::openClosed(0, 5), "m");
  s.power_hp = t.number("power_hp", Bounds::openClosed(0, kMaxPowerHp), "hp");
  s.power_rpm = t.number("power_rpm", Bounds::openClosed(0, kMaxEngineRpm), "rev/min");
  s.peak_torque_Nm = t.number("peak_torque_Nm", Bounds::openClosed(0, kMaxEngineTorqueNm), "N·m");
  s.peak_torque_rpm = t.number("peak_torque_rpm", Bounds::openClosed(0, kMaxEngineRpm), "rev/min");
  t.finish();
}

/// [chassis.outline]: the body's shape for collisions, stations along the car from the nose.
void readOutline(R t, ChassisSettings& c) {
  BodyOutline& o = c.outline;
  const Bounds length = Bounds::closed(0, c.body_length_m), height = Bounds::closed(0, c.body_height_m);
  const Bounds half_width = Bounds::closed(0, 0.5 * c.body_width_m);
  o.front_axle_from_nose_m = t.number("front_axle_from_nose_m", Bounds::open(0, c.body_length_m), "m");
  const std::vector<double> at = t.numbers("from_nose_m", 2, length, "m");
  const std::vector<double> bottom = t.numbers("bottom_m", 2, height, "m");
  const std::vector<double> top = t.numbers("top_m", 2, height, "m");
  const std::vector<double> hw = t.numbers("half_width_m", 2, half_width, "m");
  const std::vector<double> cab_at = t.numbers("cabin_from_nose_m", 2, length, "m");
  const std::vector<double> roof = t.numbers("cabin_roof_m", 2, height, "m");
  const std::vector<double> base_hw = t.numbers("cabin_base_half_width_m", 2, half_width, "m");
  const std::vector<double> roof_hw = t.numbers("cabin_roof_half_width_m", 2, half_width, "m");
  t.finish();
  // After an earlier error every read is a no-op returning nothing: there is nothing to check.
  if (at.size() < 2 || cab_at.size() < 2) return;
  if (bottom.size() != at.size() || top.size() != at.size() || hw.size() != at.size()) {
    t.fail("bottom_m", "bottom_m, top_m and half_width_m with one value per from_nose_m station");
    return;
  }
  if (roof.size() != cab_at.size() || base_hw.size() != cab_at.size() || roof_hw.size() != cab_at.size()) {
    t.fail("cabin_roof_m", "cabin_roof_m and the cabin half widths with one value per cabin_from_nose_m station");
    return;
  }
  if (at.front() != 0.0 || std::abs(at.back() - c.body_length_m) > 0.01) {
    t.fail("from_nose_m", "stations from 0 (the nose) to body_length_m (the tail)");
  }
  if (o.front_axle_from_nose_m + c.wheelbase_m >= c.body_length_m) {
    t.fail("front_axle_from_nose_m", "a front overhang that leaves the rear axle inside the body (+ wheelbase_m < body_length_m)");
  }
  o.body.clear();
  o.cabin.clear();
  for (std::size_t i = 0; i < at.size(); ++i) {
    if (i > 0 && at[i] <= at[i - 1]) t.fail("from_nose_m", "stations in increasing order");
    if (bottom[i] >= top[i]) t.fail("bottom_m", "each bottom below the top_m at its station");
    o.body.push_back({at[i], bottom[i], top[i], hw[i]});
  }
  for (std::size_t i = 0; i < cab_at.size(); ++i) {
    if (i > 0 && cab_at[i] <= cab_at[i - 1]) t.fail("cabin_from_nose_m", "stations in increasing order");
    if (roof_hw[i] > base_hw[i]) t.fail("cabin_roof_half_width_m", "a roof no wider than the cabin's base");
    o.cabin.push_back({cab_at[i], roof[i], base_hw[i], roof_hw[i]});
  }
  for (std::size_t i = 0; i < cab_at.size(); ++i) {
    if (roof[i] < o.topAt(cab_at[i])) t.fail("cabin_roof_m", "a roof at or above the body's top_m under it");
  }
}

void readChassis(R t, ChassisSettings& c) {
  c.mass_kg = t.number("mass_kg", Bounds::closed(kMinCarMassKg, kMaxCarMassKg), "kg");
  c.driver_mass_kg = t.number("driver_mass_kg", Bounds::closed(0, 500), "kg");
  c.front_weight_fraction = t.number("front_weight_fraction", Bounds::open(0, 1), "-");
  c.wheelbase_m = t.number("wheelbase_m", Bounds::openClosed(0, 20), "m");
  c.track_front_m = t.number("track_front_m", Bounds::openClosed(0, 5), "m");
  c.track_rear_m = t.number("track_rear_m", Bounds::openClosed(0, 5), "m");
  c.body_length_m = t.number("body_length_m", Bounds::openClosed(0, 30), "m");
  c.body_width_m = t.number("body_width_m", Bounds::openClosed(0, 5), "m");
  c.body_height_m = t.number("body_height_m", Bounds::openClosed(0, 5), "m");
  c.ground_clearance_m = t.number("ground_clearance_m", Bounds::openClosed(0, 2), "m");
  c.cg_height_m = t.number("cg_height_m", Bounds::openClosed(0, 5), "m");
  if (c.ground_clearance_m >= c.body_height_m) {
    t.fail("ground_clearance_m", "a clearance below body_height_m");
  }
  if (c.cg_height_m >= c.body_height_m) t.fail("cg_height_m", "a height below body_height_m");
  // Optional: a car file without an outline gets the R8's, stretched to its own size.
  c.outline = BodyOutline{}.scaledTo(kOutlineLengthM, kOutlineWidthM, kOutlineHeightM, c.body_length_m,
                                     c.body_width_m, c.body_height_m);
  if (t.has("outline")) readOutline(t.table("outline"), c);
  t.finish();
}

void readWheel(R t, WheelSettings& w) {
  w.rolling_radius_m = t.number("rolling_radius_m", Bounds::openClosed(0, 2), "m");
  w.tire_width_m = t.number("tire_width_m", Bounds::openClosed(0, 2), "m");
  w.rim_diameter_m = t.number("rim_diameter_m", Bounds::openClosed(0, 3), "m");
  w.rim_width_m = t.number("rim_width_m", Bounds::openClosed(0, 2), "m");
  w.inertia_kg_m2 = t.number("inertia_kg_m2", Bounds::openClosed(0, 1000), "kg·m²");
  if (w.rim_diameter_m >= 2.0 * w.rolling_radius_m) {
    t.fail("rim_diameter_m", "a rim smaller than the tire (rim_diameter_m < 2 x rolling_radius_m)");
  }
  t.finish();
}

void readDiff(R t, LimitedSlipSettings& d) {
  d.preload_Nm = t.number("preload_Nm", Bounds::closed(0, 1e5), "N·m");
  d.lock_drive = t.number("lock_drive", Bounds::closed(0, 100), "-, locking torque / input torque");
  d.lock_coast = t.number("lock_coast", Bounds::closed(0, 100), "-, locking torque / input torque");
  t.finish();
}

void readDrivetrain(R t, DrivetrainSettings& d) {
  const std::string layout = t.string("layout", {"awd", "rwd", "fwd"});
  d.front_drive_fraction = t.number("front_drive_fraction", Bounds::closed(0, 1), "-");
  d.centre_viscous_Nm_s_per_rad =
      t.number("centre_viscous_Nm_s_per_rad", Bounds::closed(0, 1e5), "N·m·s/rad");
  readDiff(t.table("front_diff"), d.front_diff);
  readDiff(t.table("rear_diff"), d.rear_diff);
  if (layout == "awd") {
    d.layout = DriveLayout::AllWheel;
    if (d.front_drive_fraction <= 0 || d.front_drive_fraction >= 1) {
      t.fail("front_drive_fraction", "a share in (0, 1) for layout \"awd\"");
    }
  } else if (layout == "rwd") {
    d.layout = DriveLayout::RearWheel;
    if (d.front_drive_fraction != 0) t.fail("front_drive_fraction", "0 for layout \"rwd\"");
  } else if (layout == "fwd") {
    d.layout = DriveLayout::FrontWheel;
    if (d.front_drive_fraction != 1) t.fail("front_drive_fraction", "1 for layout \"fwd\"");
  }
  t.finish();
}

void readEngine(R t, EngineSettings& e) {
  e.idle_rpm = t.number("idle_rpm", Bounds::openClosed(0, kMaxEngineRpm), "rev/min");
  e.limiter_rpm = t.number("limiter_rpm", Bounds::openClosed(0, kMaxEngineRpm), "rev/min");
  if (e.limiter_rpm <= e.idle_rpm) t.fail("limiter_rpm", "a limiter above idle_rpm");
  const std::string source = t.string("torque_source", {"equation1", "table"});
  e.torque_source = source == "table" ? TorqueSource::Table : TorqueSource::Equation1;
  e.inertia_kg_m2 = t.number("inertia_kg_m2", Bounds::openClosed(0, 100), "kg·m²");
  e.friction_Nm = t.number("friction_Nm", Bounds::closed(0, kMaxEngineTorqueNm), "N·m");
  e.friction_per_krpm_Nm = t.number("friction_per_krpm_Nm", Bounds::closed(0, kMaxEngineTorqueNm), "N·m per 1000 rpm");

  R poly = t.table("equation1");
  e.polynomial.a2 = poly.number("a2", Bounds::closed(-1, 1), "N·m/rpm²");
  e.polynomial.a1 = poly.number("a1", Bounds::closed(-100, 100), "N·m/rpm");
  e.polynomial.a0 = poly.number("a0", Bounds::closed(-kMaxEngineTorqueNm, kMaxEngineTorqueNm), "N·m");
  poly.finish();

  R curve = t.table("torque_curve");
  const std::vector<double> rpm = curve.numbers("rpm", 2, Bounds::closed(0, kMaxEngineRpm), "rev/min");
  const std::vector<double> torque = curve.numbers("torque_Nm", 2, Bounds::closed(0, kMaxEngineTorqueNm), "N·m");
  if (rpm.size() != torque.size()) {
    curve.fail("torque_Nm", "as many torque values as rpm values (" + std::to_string(rpm.size()) + ")",
               std::to_string(torque.size()));
  }
  for (std::size_t i = 1; i < rpm.size(); ++i) {
    if (rpm[i] <= rpm[i - 1]) {
      curve.fail("rpm", "rpm values that increase", "rpm[" + std::to_string(i) + "] = " +
                                                        std::to_string(static_cast<int>(rpm[i])) +
                                                        " after " +
                                                        std::to_string(static_cast<int>(rpm[i - 1])));
      break;
    }
  }
  e.torque_curve.clear();
  for (std::size_t i = 0; i < rpm.size() && i < torque.size(); ++i) {
    e.torque_curve.push_back({rpm[i], torque[i]});
  }
  curve.finish();
  t.finish();
}

void readGearbox(R t, GearboxSettings& g, double limiter_rpm) {
  const std::string mode = t.string("mode", {"automatic", "manual"});
  g.mode = mode == "manual" ? ShiftMode::Manual : ShiftMode::Automatic;
  g.forward_ratios = t.numbers("ratios", 1, Bounds::openClosed(0, 50), "-");
  for (std::size_t i = 1; i < g.forward_ratios.size(); ++i) {
    if (g.forward_ratios[i] >= g.forward_ratios[i - 1]) {
      t.fail("ratios", "gear ratios that decrease from 1st to top",
             "ratios[" + std::to_string(i) + "] >= ratios[" + std::to_string(i - 1) + "]");
      break;
    }
  }
  g.final_drive = t.number("final_drive", Bounds::openClosed(0, 50), "-");
  g.reverse_ratio = t.number("reverse_ratio", Bounds::openClosed(0, 50), "-");
  g.efficiency = t.number("efficiency", Bounds::openClosed(0, 1), "-");
  g.shift_time_s = t.number("shift_time_s", Bounds::closed(0, 5), "s");
  g.upshift_rpm = t.number("upshift_rpm", Bounds::openClosed(0, kMaxEngineRpm), "rev/min");
  if (g.upshift_rpm >= limiter_rpm) t.fail("upshift_rpm", "an upshift point below engine.limiter_rpm");
  g.downshift_rpm_per_ratio = t.number("downshift_rpm_per_ratio", Bounds::closed(0, kMaxEngineRpm), "rev/min");
  // After an upshift from gear i the engine turns upshift·rᵢ₊₁/rᵢ and the next downshift waits
  // for d·rᵢ₊₁: d < upshift/rᵢ for every gear, or the automatic hunts up and down.
  if (!g.forward_ratios.empty() &&
      g.downshift_rpm_per_ratio >= g.upshift_rpm / g.forward_ratios.front()) {
    t.fail("downshift_rpm_per_ratio",
           "a downshift point below upshift_rpm / ratios[0] = " +
               std::to_string(static_cast<int>(g.upshift_rpm / g.forward_ratios.front())) +
               " rev/min (or the automatic shifts up and down without end)");
  }
  g.top_gear_rpm_cap = t.number("top_gear_rpm_cap", Bounds::openClosed(0, kMaxEngineRpm), "rev/min");
  g.direction_change_max_speed_mps =
      t.number("direction_change_max_speed_mps", Bounds::closed(0, 100), "m/s");
  // Optional: the road-speed shift map (Gearbox::shiftMapRules). The game turns it on for the
  // player's car and writes it into a session replay's car file, so the replay drives the same box.
  if (t.has("shift_map")) g.shift_map = t.boolean("shift_map");
  t.finish();
}

void readAero(R t, AeroSettings& a) {
  a.drag_coefficient = t.number("drag_coefficient", Bounds::closed(0, 3), "-");
  a.downforce_coefficient = t.number("downforce_coefficient", Bounds::closed(0, 10), "-");
  a.frontal_area_m2 = t.number("frontal_area_m2", Bounds::openClosed(0, 20), "m²");
  a.air_density_kg_m3 = t.number("air_density_kg_m3", Bounds::openClosed(0, 2), "kg/m³");
  t.finish();
}

void readAxleSuspension(R t, ClassicAxleSuspension& s) {
  s.stiffness_per_kg = t.number("stiffness_per_kg", Bounds::openClosed(0, 1000), "1/s², N/m per kg");
  s.compression_per_kg = t.number("compression_per_kg", Bounds::closed(0, 100), "1/s");
  s.relaxation_per_kg = t.number("relaxation_per_kg", Bounds::closed(0, 100), "1/s");
  t.finish();
}

void readFriction(R t, FrictionStepSettings& f) {
  f.grip_mu = t.number("grip_mu", Bounds::openClosed(0, kMaxFrictionMu), "-");
  f.slide_mu = t.number("slide_mu", Bounds::openClosed(0, kMaxFrictionMu), "-");
  f.drop_above_g = t.number("drop_above_g", Bounds::openClosed(0, 10), "g");
  f.restore_below_g = t.number("restore_below_g", Bounds::openClosed(0, 10), "g");
  if (f.slide_mu > f.grip_mu) t.fail("slide_mu", "a sliding value <= grip_mu");
  if (f.restore_below_g > f.drop_above_g) t.fail("restore_below_g", "a bound <= drop_above_g");
  t.finish();
}

void readClassic(R t, CarSettings& car) {
  ClassicSettings& c = car.classic;
  c.lateral_accel_filter_s = t.number("lateral_accel_filter_s", Bounds::openClosed(0, 10), "s");
  c.shift_time_s = t.number("shift_time_s", Bounds::closed(0, 5), "s");

  R s = t.table("suspension");
  ClassicSuspension& susp = c.suspension;
  susp.rest_length_min_m = s.number("rest_length_min_m", Bounds::openClosed(0, 2), "m");
  susp.rest_length_max_m = s.number("rest_length_max_m", Bounds::openClosed(0, 2), "m");
  if (susp.rest_length_max_m <= susp.rest_length_min_m) {
    s.fail("rest_length_max_m", "an upper bound above rest_length_min_m");
  }
  susp.rest_length_m = s.number(
      "rest_length_m", Bounds::closed(susp.rest_length_min_m, susp.rest_length_max_m), "m");
  susp.max_travel_m = s.number("max_travel_m", Bounds::openClosed(0, 2), "m");
  susp.max_force_N = s.number("max_force_N", Bounds::openClosed(0, 1e7), "N");
  susp.roll_influence = s.number("roll_influence", Bounds::closed(0, 1), "-");
  if (s.has("bump_stop_N_per_m")) {  // Optional: older car files keep the default stop.
    susp.bump_stop_N_per_m = s.number("bump_stop_N_per_m", Bounds::closed(0, 1e9), "N/m");
  }
  readAxleSuspension(s.table("front"), susp.front);
  readAxleSuspension(s.table("rear"), susp.rear);
  s.finish();

  R friction = t.table("friction");
  readFriction(friction.table("front"), c.friction_front);
  readFriction(friction.table("rear"), c.friction_rear);
  friction.finish();

  R ar = t.table("anti_rollover");
  c.anti_rollover.cg_lowering_m = ar.number("cg_lowering_m", Bounds::closed(0, 5), "m");
  c.anti_rollover.physics_radius_front_m = ar.number("physics_radius_front_m", Bounds::openClosed(0, 2), "m");
  c.anti_rollover.physics_radius_rear_m = ar.number("physics_radius_rear_m", Bounds::openClosed(0, 2), "m");
  if (c.anti_rollover.physics_radius_front_m > car.front_wheel.rolling_radius_m) {
    ar.fail("physics_radius_front_m", "a radius <= wheels.front.rolling_radius_m");
  }
  if (c.anti_rollover.physics_radius_rear_m > car.rear_wheel.rolling_radius_m) {
    ar.fail("physics_radius_rear_m", "a radius <= wheels.rear.rolling_radius_m");
  }
  if (c.anti_rollover.cg_lowering_m >= car.chassis.cg_height_m) {
    ar.fail("cg_lowering_m", "a lowering smaller than chassis.cg_height_m");
  }
  ar.finish();
  t.finish();

  // The springs must hold the car up: static sag below the rest length, within the travel.
  for (bool front : {true, false}) {
    const double sag = staticSagM(car, front);
    if (sag >= susp.rest_length_m || sag >= susp.max_travel_m) {
      s.fail(front ? "front" : "rear",
             "springs stiff enough to hold the car (static sag " + std::to_string(sag) +
                 " m must be below rest_length_m and max_travel_m)");
    }
  }
}

void readTire(R t, TireSettings& tire) {
  tire.peak_mu = t.number("peak_mu", Bounds::openClosed(0, kMaxFrictionMu), "-");
  tire.slide_mu = t.number("slide_mu", Bounds::openClosed(0, kMaxFrictionMu), "-");
  if (tire.slide_mu > tire.peak_mu) t.fail("slide_mu", "a sliding friction <= peak_mu");
  tire.nominal_load_N = t.number("nominal_load_N", Bounds::openClosed(0, 1e6), "N");
  tire.load_sensitivity = t.number("load_sensitivity", Bounds::closed(0, 0.9), "-");
  tire.cornering_stiffness_per_load =
      t.number("cornering_stiffness_per_load", Bounds::openClosed(0, 100), "1/rad");
  tire.longitudinal_stiffness_per_load =
      t.number("longitudinal_stiffness_per_load", Bounds::openClosed(0, 100), "-");
  tire.stiffness_load_exponent = t.number("stiffness_load_exponent", Bounds::closed(0, 1), "-");
  tire.lateral_relaxation_m = t.number("lateral_relaxation_m", Bounds::openClosed(0, 10), "m");
  tire.longitudinal_relaxation_m = t.number("longitudinal_relaxation_m", Bounds::openClosed(0, 10), "m");
  tire.rolling_resistance_coefficient =
      t.number("rolling_resistance_coefficient", Bounds::closed(0, 0.1), "-");
  t.finish();
}

void readClutch(R t, ClutchSettings& c, const EngineSettings& engine) {
  c.capacity_Nm = t.number("capacity_Nm", Bounds::openClosed(0, 1e5), "N·m");
  c.launch_rpm = t.number("launch_rpm", Bounds::open(1.2 * engine.idle_rpm, engine.limiter_rpm),
                          "rev/min, between 120% of idle (a gentle start) and the limiter");
  c.engage_time_s = t.number("engage_time_s", Bounds::openClosed(0, 10), "s");
  t.finish();
}

void readSuspension(R t, SuspensionSettings& s, double static_load_N) {
  s.spring_N_per_m = t.number("spring_N_per_m", Bounds::openClosed(0, kMaxSpringNPerM), "N/m");
  s.bump_N_s_per_m = t.number("bump_N_s_per_m", Bounds::closed(0, kMaxDamperNsPerM), "N·s/m");
  s.rebound_N_s_per_m = t.number("rebound_N_s_per_m", Bounds::closed(0, kMaxDamperNsPerM), "N·s/m");
  s.anti_roll_N_per_m = t.number("anti_roll_N_per_m", Bounds::closed(0, kMaxSpringNPerM), "N/m");
  s.rest_length_m = t.number("rest_length_m", Bounds::openClosed(0, 2), "m");
  s.bump_travel_m = t.number("bump_travel_m", Bounds::openClosed(0, 1), "m");
  s.bump_stop_N_per_m = t.number("bump_stop_N_per_m", Bounds::closed(0, 1e8), "N/m");
  const double sag = static_load_N / s.spring_N_per_m;
  if (sag >= s.rest_length_m || sag >= s.bump_travel_m) {
    t.fail("spring_N_per_m", "a spring stiff enough to hold the car (static sag " +
                                 std::to_string(sag) + " m must be below rest_length_m and bump_travel_m)");
  }
  t.finish();
}

void readSim(R t, CarSettings& car) {
  SimSettings& s = car.sim;
  s.substeps = t.integer("substeps", 1, 32);
  s.downforce_front_fraction = t.number("downforce_front_fraction", Bounds::closed(0, 1), "-");
  const ChassisSettings& c = car.chassis;
  R susp = t.table("suspension");
  readSuspension(susp.table("front"), s.front_suspension,
                 0.5 * c.front_weight_fraction * c.totalMassKg() * 9.80665);
  readSuspension(susp.table("rear"), s.rear_suspension,
                 0.5 * (1 - c.front_weight_fraction) * c.totalMassKg() * 9.80665);
  susp.finish();
  R assists = t.table("assists");
  s.assists.abs = assists.boolean("abs");
  s.assists.abs_slip = assists.number("abs_slip", Bounds::open(0, 1), "-");
  s.assists.traction_control = assists.boolean("traction_control");
  s.assists.traction_slip = assists.number("traction_slip", Bounds::open(0, 1), "-");
  // Optional: car files from before ESC existed have no key, and their cars none.
  if (assists.has("stability_control")) s.assists.stability_control = assists.boolean("stability_control");
  assists.finish();
  t.finish();
}

// [visual]: model = "file" (OBJ, glTF, Collada or 3DS, beside the car file), axes = "car" (x right,
// y forward, z up: the default) or "gltf" (y up, z forward), scale, offset_m = [x, y, z].
void readVisual(R t, CarVisualModel& v, const std::filesystem::path& car_dir) {
  const std::string file = t.string("model", {});
  const std::filesystem::path path = car_dir / file;
  std::error_code ec;
  if (file.empty() || !std::filesystem::is_regular_file(path, ec)) {
    t.fail("model", "a mesh file beside the car file (OBJ, glTF, Collada or 3DS)", "'" + file + "'");
  }
  v.path = std::filesystem::absolute(path, ec).string();
  if (t.has("axes")) v.gltf_axes = t.string("axes", {"car", "gltf"}) == "gltf";
  if (t.has("scale")) v.scale = t.number("scale", Bounds::openClosed(0, 1000), "m per model unit");
  if (t.has("offset_m")) {
    const std::vector<double> o = t.numbers("offset_m", 3, Bounds::closed(-10, 10), "m");
    if (o.size() == 3) {
      v.offset_m = {o[0], o[1], o[2]};
    } else if (!o.empty()) {
      t.fail("offset_m", "three numbers [x, y, z] (m)", std::to_string(o.size()) + " numbers");
    }
  }
  t.finish();
}

CarSettings readCar(R root, const std::string& id, const std::filesystem::path& car_dir) {
  CarSettings car;
  car.id = id;
  R meta = root.table("car");
  car.spec.name = meta.string("name", {});
  meta.finish();
  readSpec(root.table("spec"), car.spec);
  readChassis(root.table("chassis"), car.chassis);
  R wheels = root.table("wheels");
  readWheel(wheels.table("front"), car.front_wheel);
  readWheel(wheels.table("rear"), car.rear_wheel);
  wheels.finish();

  R steering = root.table("steering");
  car.steering.max_angle_rad = steering.number("max_angle_rad", Bounds::open(0, 1.2), "rad");
  steering.finish();
  R brakes = root.table("brakes");
  car.brakes.max_torque_Nm = brakes.number("max_torque_Nm", Bounds::openClosed(0, 1e5), "N·m");
  car.brakes.front_bias = brakes.number("front_bias", Bounds::closed(0, 1), "-");
  car.brakes.handbrake_torque_Nm = brakes.number("handbrake_torque_Nm", Bounds::closed(0, 1e5), "N·m");
  brakes.finish();
  readDrivetrain(root.table("drivetrain"), car.drivetrain);
  R tires = root.table("tires");
  readTire(tires.table("front"), car.front_tire);
  readTire(tires.table("rear"), car.rear_tire);
  tires.finish();
  readEngine(root.table("engine"), car.engine);
  readClutch(root.table("clutch"), car.clutch, car.engine);
  readGearbox(root.table("gearbox"), car.gearbox, car.engine.limiter_rpm);
  readAero(root.table("aero"), car.aero);
  readClassic(root.table("classic"), car);
  readSim(root.table("sim"), car);
  if (root.has("visual")) readVisual(root.table("visual"), car.visual, car_dir);
  root.finish();
  return car;
}

}  // namespace

Result<CarSettings> parseCarToml(std::string_view text, const std::string& path) {
  toml::table root;
  if (auto error = parseToml(text, path, root)) return *error;
  ConfigFile file{path, std::nullopt};
  const std::string id = std::filesystem::path(path).stem().string();
  CarSettings car = readCar(R(file, &root, "", 1), id, std::filesystem::path(path).parent_path());
  if (file.error) return *file.error;
  return car;
}

Result<CarSettings> loadCarFile(const std::filesystem::path& path) {
  const Result<std::string> text = readWholeFile(path, "a readable car file (data/cars/NAME.toml or a path)");
  if (!text) return text.error();
  return parseCarToml(text.value(), path.string());
}

}  // namespace redline
