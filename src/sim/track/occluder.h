#pragma once
// A solid, upright box in the visual mesh (a building's tier): everything behind it from the eye
// is hidden. The sim never reads it; it rides on the Track so that a renderer may leave out what
// the city hides (render/occlusion_culler.h) without reverse-engineering boxes from triangles.

#include <array>

#include "core/vec3.h"

namespace redline {

struct Occluder {
  std::array<Vec3, 4> footprint;  ///< The footprint's corners, counter-clockwise seen from above (m; z unused).
  double bottom_m = 0;            ///< Height of the floor (m), as the shell's walls start there.
  double top_m = 0;               ///< Height of the roof (m).
};

}  // namespace redline
