#pragma once
// The collision body cut into convex pieces, as Bullet collides convex shapes: the lower body
// between each pair of neighbouring outline stations, then the greenhouse likewise. Each piece is
// the eight corners of its two sections; a compound of them follows the outline exactly, where
// one hull of all the stations would fill the waist at the doors.

#include <vector>

#include "core/vec3.h"
#include "sim/vehicle/chassis_settings.h"

namespace redline {

/// The collision body's bottom sits this far above the car's real floor (m); see body_hulls.cpp.
inline constexpr double kFloorMarginM = 0.10;

struct BodyHulls {
  /// Each piece's corners relative to the centre of mass (m): x right, y forward, z up.
  std::vector<std::vector<Vec3>> pieces;
  std::size_t lower_pieces = 0;  ///< pieces[0, lower_pieces) are the lower body, the rest the greenhouse.
};

/// The pieces of `c.outline` around a centre of mass `com_height_m` above the ground, each corner
/// moved `margin_m` inwards: Bullet grows a convex hull by its collision margin in every
/// direction, which brings the piece back out to the outline: exactly on faces square to an axis;
/// where the plan view tapers (the nose, the tail) up to margin × taper proud (6 cm at the nose).
[[nodiscard]] BodyHulls bodyHulls(const ChassisSettings& c, double com_height_m, double margin_m);

/// Where the nose is ahead of the centre of mass (m): the CoM to the front axle, and the overhang.
[[nodiscard]] double noseAheadOfCgM(const ChassisSettings& c);

}  // namespace redline
