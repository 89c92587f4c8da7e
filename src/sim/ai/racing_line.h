#pragma once
// The AI's racing line: a lateral offset at every centerline point, chosen to make the path as
// straight as the road allows (minimum curvature), and a speed for every point from the car's
// grip and power (speed_profile.h).
//
// Minimum curvature by relaxation: each point moves towards the midpoint of its neighbours,
// projected onto its own cross-section and clamped inside the road less a margin. That step
// lowers Σ|Pᵢ₋₁ − 2Pᵢ + Pᵢ₊₁|², the discrete curvature energy of evenly spaced points; repeated
// (Gauss–Seidel) it settles on the line that clips the apexes and uses the whole width.

#include <vector>

#include "core/vec3.h"
#include "sim/ai/car_limits.h"
#include "sim/track/centerline.h"

namespace redline {

struct RacingLine {
  std::vector<double> offset_m;    ///< Left of the centre at each centerline point (m).
  std::vector<Vec3> points;        ///< The line itself (m).
  std::vector<double> curvature;   ///< Signed, positive left (1/m).
  std::vector<double> step_m;      ///< Distance from point i to point i+1 along the line (m).
  std::vector<double> speed_mps;   ///< Target speed at each point, filled by the speed profile.
  double margin_m = 0;             ///< Its closest approach to the road's edge, centre of car (m).
  CarLimits limits;                ///< What the speed profile planned with (fillSpeedProfile).
};

/// `margin_m`: how close to the edge the line may pass (half the car's width plus room).
RacingLine computeRacingLine(const Centerline& line, double margin_m, int iterations = 1500);

}  // namespace redline
