#pragma once
// The renderer draws between the last two sim snapshots (docs/design.md, "Layers and the loop"): with the
// tick at 240 Hz and frames at 60 Hz or any rate, a frame at fraction α of the way from tick
// n−1 to tick n shows lerp(n−1, n, α) — positions linearly, the orientation by normalised lerp
// of the quaternions (nlerp: close to slerp for the small angle one tick turns through).

#include "sim/vehicle/vehicle_state.h"

namespace redline {

/// `previous` at α = 0 to `current` at α = 1; fields the renderer and HUD do not read are
/// taken from `current`.
VehicleState interpolate(const VehicleState& previous, const VehicleState& current, double alpha);

}  // namespace redline
