#pragma once
// The AI's racing line: a lateral offset at every centerline point, chosen to make the path as
// little curved as the road allows (minimum curvature), and a speed for every point from the
// car's grip and power (speed_profile.h).
//
// Minimum curvature as a quadratic programme in the offsets αᵢ (the TUMFTM/Heilmeier problem,
// with finite differences for its splines): the line's points are Pᵢ = cᵢ + αᵢ·nᵢ (cᵢ the
// centre, nᵢ its unit left normal) and, for points about h apart, the second difference
// Dᵢ = Pᵢ₋₁ − 2Pᵢ + Pᵢ₊₁ has mᵢ·Dᵢ ≈ κᵢ·h² across the line (mᵢ the line's unit normal), so the
// line minimises E = Σ(mᵢ·Dᵢ)² subject to |αᵢ| ≤ half_widthᵢ − margin. With mᵢ held, E is a
// convex quadratic in α; mᵢ is re-taken from the line as it moves (linearised and iterated).
//
// It is solved by projected Gauss–Seidel, each αᵢ in turn set to the exact minimum of E along
// it and clamped to the road (racing_line.cpp). Gauss–Seidel on this
// biharmonic energy damps the lap-long modes only over ~n⁴ sweeps, so it runs coarse to fine:
// first on every 32nd point, then 16th, ... 1st, each level starting from the coarser one's
// line interpolated, so that each level has only its own short wavelengths left to settle.
//
// (The previous relaxation moved each point to its neighbours' midpoint: that minimises
// Σ|Pᵢ₊₁ − Pᵢ|², the line's length, a shortest path that tightens apexes; it is kept as
// shortestPathLine for comparison.)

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
  std::vector<double> banking_rad; ///< The road's cross slope at each point, left edge up (rad).
  std::vector<double> speed_mps;   ///< Target speed at each point, filled by the speed profile.
  double margin_m = 0;             ///< Its closest approach to the road's edge, centre of car (m).
  CarLimits limits;                ///< What the speed profile planned with (fillSpeedProfile).
};

/// The minimum-curvature line. `margin_m`: how close to the edge the line's centre may pass
/// (half the car's width plus room). `sweeps`: Gauss–Seidel sweeps at each level.
RacingLine computeRacingLine(const Centerline& line, double margin_m, int sweeps = 400);

/// The old relaxation (each point to its neighbours' midpoint): a shortest path, for comparison.
RacingLine shortestPathLine(const Centerline& line, double margin_m, int iterations = 1500);

/// E = Σ(mᵢ·(Pᵢ₋₁ − 2Pᵢ + Pᵢ₊₁))² over the closed line, mᵢ its unit normal (m²): Σκᵢ²hᵢ⁴, what
/// computeRacingLine minimises.
double curvatureEnergy(const RacingLine& r);

}  // namespace redline
