#pragma once
// Ghost cars: extra car poses the renderer draws translucent after the opaque scene (the best
// lap beside the player). A pose is the body's place only; the wheels are drawn where the
// player's own car has them relative to its body, unsteered.

#include <array>

#include "core/vec3.h"

namespace redline {

struct GhostPose {
  Vec3 position;                                  ///< Centre of mass (m).
  std::array<double, 4> orientation{0, 0, 0, 1};  ///< Quaternion x, y, z, w.
  float alpha = 0.35f;                            ///< Opacity, 0..1.
};

}  // namespace redline
