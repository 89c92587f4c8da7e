#pragma once
// A brush tire with combined slip, load sensitivity and a friction that falls once the patch
// slides: the sim model's tire.
//
// The tread is a row of bristles. With stiffness-weighted slips φx = Cκ·κ, φy = Cα·tanα and
// φ = |(φx, φy)|, the adhesion region shrinks as φ grows and the force magnitude is
//     F = φ − φ²/(3μFz) + φ³/(27μ²Fz²)        for φ < 3μFz   (linear at first, F = φ)
//     F = μ_s·Fz + (μ − μ_s)·Fz·(3μFz / φ)   beyond           (full slide: falls towards μ_s)
// shared between x and y along (φx, φy), so the force never leaves the friction circle: that is
// the combined-slip limit. Peak F = μFz exactly where the whole patch slides. Load sensitivity
// makes μ fall and the stiffness grow less than proportionally with load, so a loaded tire
// grips less per newton: load transfer costs grip.

#include "sim/tire/tire_settings.h"

namespace redline {

struct TireForce {
  double fx_N = 0;        ///< Along the wheel's heading, positive forward (N).
  double fy_N = 0;        ///< Along the wheel's right axis, positive right (N).
  double sliding = 0;     ///< 0 gripping .. 1 fully sliding (-).
};

/// Effective peak friction coefficient at load `fz_N` (-).
double peakMu(const TireSettings& tire, double fz_N);
/// Cornering stiffness Cα (N/rad) and longitudinal stiffness Cκ (N) at load `fz_N`.
double corneringStiffness(const TireSettings& tire, double fz_N);
double longitudinalStiffness(const TireSettings& tire, double fz_N);

/// Stiffness-weighted slip magnitude at which the whole patch slides: 3·μ·Fz (N).
double slidingOnset(const TireSettings& tire, double fz_N);

/// What the force depends on through the load alone: the two stiffnesses cost a pow() each, and
/// the load holds for a whole tick of tire substeps, so they are worked out once per tick.
struct TireAtLoad {
  double fz_N = 0;
  double longitudinal_stiffness_N = 0;    ///< Cκ (N).
  double cornering_stiffness_N_per_rad = 0;  ///< Cα (N/rad).
  double peak_mu = 0;                     ///< peakMu at this load (-).
};
TireAtLoad tireAtLoad(const TireSettings& tire, double fz_N);

/// Force for slip ratio `kappa` (ωr − v)/|v| and lateral slip `tan_alpha` (−v_y/|v_x|), i.e.
/// positive kappa drives forward and positive tan_alpha pushes right.
TireForce brushForce(const TireSettings& tire, double fz_N, double kappa, double tan_alpha);
/// The same force, bit for bit, from the load's part worked out beforehand.
TireForce brushForce(const TireSettings& tire, const TireAtLoad& at, double kappa, double tan_alpha);

}  // namespace redline
