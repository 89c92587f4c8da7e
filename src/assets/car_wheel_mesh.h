#pragma once
// The R8's wheel at a level of detail: a tire with rounded shoulders and bulging sidewalls, an
// 18-inch rim of five twin spokes dished in from its flange, the brake disc turning behind them,
// and the caliper (its own mesh: it steers with the wheel but does not turn with it).
// Unit wheel: axis along x, x in −0.5..0.5 (scaled by the tire's width), radius 1 (scaled by the
// tire's radius); the rim's face at +x (mirrored for the left side). Angle a round the axis from
// +y (forward) towards +z (up): a point is (x, r·cos a, r·sin a).

#include "sim/vehicle/car_settings.h"
#include "sim/world/triangle_mesh.h"

namespace redline {

struct CarWheelMeshes {
  TriangleMesh wheel;    ///< Tire, rim and disc: spins.
  TriangleMesh caliper;  ///< Steers, does not spin.
};

/// `level` 0 (finest) .. 2, as the body's (car_body_mesh.h). The rim and disc are sized from the
/// front wheel's rim diameter against its tire's radius.
CarWheelMeshes buildCarWheel(const WheelSettings& wheel, int level);

}  // namespace redline
