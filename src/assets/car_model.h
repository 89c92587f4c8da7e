#pragma once
// A car body made in another tool (the car file's [visual] model), read through assimp and put
// into the car frame the renderer draws in: origin at the centre of mass, x right, y forward,
// z up, metres. The wheels stay the procedural ones, placed and spun from the sim; a model
// should leave its wheels out.

#include "core/error.h"
#include "sim/vehicle/car_settings.h"
#include "sim/world/triangle_mesh.h"

namespace redline {

/// The model of `visual` in the car frame; an unreadable file is the Error, naming it.
Result<TriangleMesh> loadCarModel(const CarVisualModel& visual);

}  // namespace redline
