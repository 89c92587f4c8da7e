#include "sim/tire/brush_tire.h"

#include <algorithm>
#include <cmath>

namespace redline {

double peakMu(const TireSettings& tire, double fz_N) {
  const double rel = fz_N / tire.nominal_load_N;
  // Floor at the sliding value's half so that an absurd load can never give negative grip.
  return std::max(0.5 * tire.slide_mu, tire.peak_mu * (1.0 - tire.load_sensitivity * (rel - 1.0)));
}

static double stiffnessScale(const TireSettings& tire, double fz_N) {
  const double rel = std::max(0.0, fz_N / tire.nominal_load_N);
  return tire.nominal_load_N * std::pow(rel, tire.stiffness_load_exponent);
}

double corneringStiffness(const TireSettings& tire, double fz_N) {
  return tire.cornering_stiffness_per_load * stiffnessScale(tire, fz_N);
}

double longitudinalStiffness(const TireSettings& tire, double fz_N) {
  return tire.longitudinal_stiffness_per_load * stiffnessScale(tire, fz_N);
}

double slidingOnset(const TireSettings& tire, double fz_N) { return 3.0 * peakMu(tire, fz_N) * fz_N; }

TireAtLoad tireAtLoad(const TireSettings& tire, double fz_N) {
  TireAtLoad at;
  at.fz_N = fz_N;
  const double scale = stiffnessScale(tire, fz_N);  // As the two stiffnesses' own, once.
  at.longitudinal_stiffness_N = tire.longitudinal_stiffness_per_load * scale;
  at.cornering_stiffness_N_per_rad = tire.cornering_stiffness_per_load * scale;
  at.peak_mu = peakMu(tire, fz_N);
  return at;
}

TireForce brushForce(const TireSettings& tire, double fz_N, double kappa, double tan_alpha) {
  if (fz_N <= 0) return {};
  return brushForce(tire, tireAtLoad(tire, fz_N), kappa, tan_alpha);
}

TireForce brushForce(const TireSettings& tire, const TireAtLoad& at, double kappa, double tan_alpha) {
  TireForce out;
  const double fz_N = at.fz_N;
  if (fz_N <= 0) return out;
  const double phi_x = at.longitudinal_stiffness_N * kappa;
  const double phi_y = at.cornering_stiffness_N_per_rad * tan_alpha;
  const double phi = std::sqrt(phi_x * phi_x + phi_y * phi_y);
  if (phi < 1e-9) return out;
  const double mu = at.peak_mu;
  const double limit = mu * fz_N;
  const double onset = 3.0 * limit;  // φ at which the whole patch slides.
  double force;
  if (phi < onset) {
    const double r = phi / onset;
    force = phi * (1.0 - r + r * r / 3.0);  // φ − φ²/(3μFz) + φ³/(27μ²Fz²)
    out.sliding = r;
  } else {
    const double slide = std::min(tire.slide_mu, mu) * fz_N;
    force = slide + (limit - slide) * (onset / phi);
    out.sliding = 1.0;
  }
  out.fx_N = force * phi_x / phi;
  out.fy_N = force * phi_y / phi;
  return out;
}

}  // namespace redline
