#pragma once
// Strengths of the force-feedback effects (docs/design.md, "The force-feedback model"). Each effect is
// first normalised to about -1..1 at its full-scale value below, weighted by its strength, the
// sum scaled by `gain` and clamped to -1..1: the output a device maps to its own peak force.

namespace redline {

struct FeedbackSettings {
  double gain = 1.0;                 ///< Overall (0..2).
  double lateral_strength = 0.6;     ///< Steering force from lateral g (0..1).
  double aligning_strength = 0.3;    ///< Self-aligning torque of the front tires (0..1).
  double throttle_strength = 0.7;    ///< Throttle force from longitudinal g (0..1).
  double collision_strength = 0.8;   ///< Jolt on contact onset (0..1).
  double rumble_strength = 0.15;     ///< Road/kerb rumble (0..1).

  double full_scale_g = 1.5;             ///< Lateral/longitudinal g that gives a full effect (g).
  double peak_slip_angle_rad = 0.12;     ///< Front slip angle of the aligning torque's peak (rad).
  double nominal_wheel_load_N = 4000;    ///< Front wheel load of a full aligning term (N).
  double jolt_full_mps = 1.0;            ///< Velocity change in one tick of a full jolt (m/s).
  double jolt_decay_s = 0.08;            ///< The jolt's exponential time constant (s).
  double roughness_full_mps = 0.3;       ///< High-passed suspension speed of full rumble (m/s).
  double rumble_wavelength_m = 1.0;      ///< Road distance per rumble cycle (kerb stripes, m).
};

}  // namespace redline
