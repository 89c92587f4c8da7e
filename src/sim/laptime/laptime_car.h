#pragma once
// The car as a quasi-steady-state lap-time simulation sees it: a point mass with the engine's
// full-load curve through every gear, the spin inertia the engine must also accelerate, drag and
// downforce, each axle's tires as the sim's tire model gives their peak force at a load, the load
// that shifts between the axles under acceleration and between the wheels of an axle in a
// corner (split by the roll stiffness of the springs and anti-roll bars), and a brake limit.
// Built from a car file's own values (lapTimeCarFor); every field says where it comes from.

#include <limits>
#include <vector>

#include "core/error.h"
#include "sim/engine/engine_settings.h"
#include "sim/tire/tire_settings.h"
#include "sim/vehicle/car_settings.h"
#include "sim/vehicle/vehicle_model.h"

namespace redline {

struct LapTimeCar {
  // Body.
  double mass_kg = 0;                  ///< Car and driver (kg): chassis.mass_kg + driver_mass_kg.
  double front_weight_fraction = 0.5;  ///< Static front axle load / total (-): chassis.
  double cg_height_m = 0;              ///< Centre of mass above the road (m): chassis.
  double wheelbase_m = 0;              ///< Front to rear axle (m): chassis.
  double track_front_m = 1.6;          ///< Between the front tires' centres (m): chassis.
  double track_rear_m = 1.6;           ///< Between the rear tires' centres (m): chassis.
  /// The front axle's share of the car's roll stiffness (-), which sets its share of the
  /// lateral load transfer: see lapTimeCarFor.
  double roll_stiffness_front_share = 0.5;

  // Engine and driveline.
  std::vector<TorquePoint> torque_curve;  ///< Full-load crank torque (rpm, N·m): the engine's table
                                          ///< (sim model) or equation 1 sampled (classic model).
  double idle_rpm = 0;                 ///< No gear is used below this, but 1st (rev/min): engine.
  double launch_rpm = 0;               ///< Below it in 1st the clutch slips with the engine held
                                       ///< here (rev/min): clutch.launch_rpm.
  double limiter_rpm = 0;              ///< No gear is used above this (rev/min): engine.limiter_rpm
                                       ///< (top gear: the lower of it and gearbox.top_gear_rpm_cap).
  double top_gear_rpm_cap = 0;         ///< (rev/min): gearbox.top_gear_rpm_cap.
  std::vector<double> gear_ratios;     ///< Forward gears, 1st first (-): gearbox.ratios.
  double final_drive = 0;              ///< Axle ratio (-): gearbox.final_drive.
  double driveline_efficiency = 1;     ///< Wheel torque / crank torque × ratio (-): gearbox.efficiency.
  double wheel_radius_m = 0;           ///< Driven wheels' rolling radius (m): the rear wheels' for
                                       ///< rear and all-wheel drive, the front's for front drive.
  double front_drive_share = 0;        ///< Share of the drive at the front axle (-): drivetrain
                                       ///< (RWD 0, FWD 1, AWD front_drive_fraction).
  /// Crank, flywheel and clutch (kg·m²): engine.inertia_kg_m2 for the sim model; 0 for the
  /// classic model, whose rpm follows the road speed with no inertia of its own.
  double engine_inertia_kg_m2 = 0;
  /// The four wheels' spin inertia as mass on the road, Σ I/r² (kg): wheels' inertia_kg_m2 and
  /// rolling_radius_m for the sim model; 0 for the classic model (btRaycastVehicle's wheels have
  /// no spin inertia).
  double wheels_equivalent_mass_kg = 0;
  /// Time with no drive while the box changes up a gear (s): gearbox.shift_time_s for the sim
  /// model, classic.shift_time_s for the classic model. The car coasts meanwhile, slowed by its
  /// drag and rolling: measured on the sim car at full throttle with the AI's gear choice, each
  /// upshift leaves it 0.08-0.09 s of drive behind an instant change (tests/sim/ai/
  /// plan_acceleration_test.cpp). 0: changes are instant.
  double shift_time_s = 0;
  /// Each axle's differential (sim model): in a corner the outer wheel turns faster, so a
  /// limited-slip unit moves torque to the inner one, (preload + lock·|T_axle|) of difference
  /// between the two wheels at most (sim/driveline/differential.h). Open (all 0) for the classic
  /// model, whose Bullet wheels are driven each on its own.
  LimitedSlipSettings front_diff;
  LimitedSlipSettings rear_diff;
  double front_wheel_radius_m = 0;  ///< Front wheels' rolling radius (m): front_wheel.
  double rear_wheel_radius_m = 0;   ///< Rear wheels' rolling radius (m): rear_wheel.

  // Tires and brakes.
  /// Peak tire friction at the static load (-): see lapTimeCarFor. Reported; the limits use the
  /// tires below at each wheel's own load.
  double mu = 1;
  /// Each axle's tire, whose peak force at a load Fz is peakMu(tire, Fz)·Fz (sim/tire): the sim
  /// model's brush tires; the classic model's law scaled to its friction step's μ.
  TireSettings front_tire;
  TireSettings rear_tire;
  /// The tires make their cornering force by slipping at an angle, as the sim model's brush tire
  /// does, so the force also drags (slipDragN, grip_limits.h); false for the classic model,
  /// whose Bullet wheels hold their side force as a constraint, with no slip angle.
  bool tires_slip = false;
  /// The most lateral acceleration the car holds whatever its tires (m/s²): the classic model's
  /// friction step drops an axle to its sliding μ above drop_above_g, so it never corners
  /// steadily beyond it (the lower axle's, × g); +∞ for the sim model.
  double lateral_accel_cap_mps2 = std::numeric_limits<double>::infinity();
  double rolling_resistance = 0;       ///< Rolling resistance / load (-): tires, load-weighted.
  double brake_torque_Nm = 0;          ///< All four brakes at full pedal (N·m): brakes.max_torque_Nm.
  double brake_front_bias = 0.5;       ///< Front share of the brake torque (-): brakes.front_bias.
  double brake_radius_m = 0;           ///< Mean rolling radius the brake torque acts at (m): wheels.

  // Air.
  double drag_area_m2 = 0;             ///< Cd·A (m²): aero.drag_coefficient × frontal_area_m2.
  double lift_area_m2 = 0;             ///< Downforce Cl·A (m²): aero.downforce_coefficient × frontal_area_m2.
  double air_density_kg_m3 = 1.2;      ///< ρ (kg/m³): aero.air_density_kg_m3.
  double downforce_front_share = 0.5;  ///< Share of the downforce on the front axle (-): the sim
                                       ///< model's sim.downforce_front_fraction; the classic
                                       ///< model's acts at the centre of mass (the weight's split).

  [[nodiscard]] double dragN(double speed_mps) const {
    return 0.5 * air_density_kg_m3 * drag_area_m2 * speed_mps * speed_mps;
  }
  [[nodiscard]] double downforceN(double speed_mps) const {
    return 0.5 * air_density_kg_m3 * lift_area_m2 * speed_mps * speed_mps;
  }
};

/// A tire whose peak friction is `mu` at every load (-): load transfer costs it nothing.
TireSettings constantMuTire(double mu);

/// The car file's values as `model` drives them. μ: the sim model's brush tire reaches its peak,
/// μ(Fz) = peak_mu·(1 − load_sensitivity·(Fz/Fz0 − 1)), where the whole patch slides; each
/// axle's μ is taken at its static wheel load (car and driver) and the two are averaged weighted
/// by those loads. The classic model's friction step grips up to grip_mu but drops the axle to
/// its sliding value above drop_above_g of lateral acceleration: μ is the least of the four. Its
/// tires are the car's tire law with its peak at the lower grip_mu (raycast_tire_vehicle.h scales
/// Bullet's μ·Fz so), or constantMuTire(grip_mu) without classic.load_sensitive_tires, and its
/// lateral acceleration is capped at the lower drop_above_g.
/// Roll stiffness per axle, with roll about the road (the sim model applies the tire forces at
/// the contact points, so there is no roll centre above the ground): rolling by φ compresses the
/// outer spring t·φ/2 and extends the inner, and the bar adds k_arb·t·φ to each, so each wheel's
/// load changes by (k_s/2 + k_arb)·t·φ and the axle resists with K = (k_s/2 + k_arb)·t² (N·m/rad).
/// The R8: 1.632² × 39500 = 105 kN·m/rad front, 1.593² × 38000 = 96 kN·m/rad rear, 52 % front.
/// The classic model's Bullet springs (no bar): K = k·m/2·t².
LapTimeCar lapTimeCarFor(const CarSettings& car, VehicleModel model);

/// The car can be driven: mass, radii, ratios, μ and efficiency > 0, a torque curve. An Error
/// names the first bad field.
Result<bool> checkLapTimeCar(const LapTimeCar& car);

}  // namespace redline
