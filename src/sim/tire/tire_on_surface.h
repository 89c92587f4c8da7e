#pragma once
// A tire on another surface than the dry asphalt its settings are for: its peak and sliding
// friction both scaled by the surface's grip factor, its stiffnesses kept. In the brush model
// the stiffness is the tread's (the rubber's shear before it slides) and the friction is the
// ground's, so on grass the same tire builds force as steeply but saturates lower and earlier.

#include "sim/tire/tire_settings.h"
#include "sim/world/surface.h"

namespace redline {

[[nodiscard]] inline TireSettings tireOnSurface(const TireSettings& tire, const SurfaceSettings& ground) {
  TireSettings on = tire;
  on.peak_mu *= ground.grip_factor;
  on.slide_mu *= ground.grip_factor;
  return on;
}

}  // namespace redline
