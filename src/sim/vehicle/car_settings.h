#pragma once
// Everything a car file sets: what the loader (assets/car_loader) fills and what the tuning
// panel edits a copy of. No state here; vehicles hold their own.

#include <array>
#include <string>

#include "sim/aero/aero_settings.h"
#include "sim/driveline/driveline_settings.h"
#include "sim/engine/engine_settings.h"
#include "sim/gearbox/gearbox_settings.h"
#include "sim/tire/tire_settings.h"
#include "sim/vehicle/chassis_settings.h"
#include "sim/vehicle/classic_settings.h"
#include "sim/vehicle/sim_settings.h"

namespace redline {

/// Published figures kept for reference and reports (report Table 1); the physics uses the
/// settings below, which these are checked against in tests.
struct CarSpec {
  std::string name;               ///< Display name.
  double length_m = 0.0;          ///< Overall length (m).
  double width_m = 0.0;           ///< Overall width as the report gives it (m).
  double height_m = 0.0;          ///< Overall height (m).
  double power_hp = 0.0;          ///< Rated power (SAE hp).
  double power_rpm = 0.0;         ///< Speed of rated power (rev/min).
  double peak_torque_Nm = 0.0;    ///< Peak torque (N·m).
  double peak_torque_rpm = 0.0;   ///< Speed of peak torque (rev/min).
};

/// A body made in another tool instead of the procedural one (the car file's optional [visual]
/// table). The renderer's only; the physics never looks at it.
struct CarVisualModel {
  std::string path;          ///< Absolute, resolved from the car file's folder; empty: procedural.
  bool gltf_axes = false;    ///< Written y up, +z forward (glTF's convention), not the car frame.
  double scale = 1.0;        ///< Model units to metres.
  std::array<double, 3> offset_m{0, 0, 0};  ///< Added after scaling, in the car frame (m).
};

struct CarSettings {
  std::string id;  ///< File stem, e.g. "audi_r8".
  CarSpec spec;
  CarVisualModel visual;
  ChassisSettings chassis;
  WheelSettings front_wheel;
  WheelSettings rear_wheel;
  SteeringSettings steering;
  BrakeSettings brakes;
  DrivetrainSettings drivetrain;
  ClutchSettings clutch;
  TireSettings front_tire;
  TireSettings rear_tire;
  EngineSettings engine;
  GearboxSettings gearbox;
  AeroSettings aero;
  ClassicSettings classic;
  SimSettings sim;
};

}  // namespace redline
