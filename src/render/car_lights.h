#pragma once
// How bright the car's lamps are drawn, from its snapshot, and which level of detail it is drawn
// at. The lamps' light is added to their colour in the scene shaders (u_lights: head, tail,
// reverse), as a multiple of the lamp's own colour.

#include "assets/car_body_mesh.h"
#include "render/render_settings.h"
#include "sim/vehicle/vehicle_state.h"

namespace redline {

struct CarLightLevels {
  float head = 0;     ///< The headlights' daytime running lights.
  float tail = 0;     ///< Tail lights: the running light, and the stop light over it when braking.
  float reverse = 0;  ///< On in reverse gear.
};

/// The running tail light's share of the stop light's: in the R8 (as in most cars) one lamp
/// does both, dim as a tail light, about five times as bright as a stop light (ECE R7: 4 to 12 cd
/// against 60 to 185 cd; 1/5 ≈ 12/60).
inline constexpr float kTailRunningShare = 0.2f;
/// Pedal travel below which the stop lights stay off (the switch's free play).
inline constexpr double kBrakeLightPedal = 0.05;

/// The stop lights come on above kBrakeLightPedal (they do not grow with the pedal: a switch);
/// the reverse lights in reverse gear (gear −1); the running lights always.
CarLightLevels carLightLevels(const VehicleState& car);

/// The body's level of detail (assets/car_body_mesh.h: 0 finest) for a car `distance_m` from the
/// eye: the preset's finest (ultra and high 0, medium 1, low 2) near, one coarser past 20 m and the
/// coarsest past 50 m, where a car is under a tenth of the screen's height at a 60° view.
int carDetailLevel(QualityPreset preset, double distance_m);

/// The level every car is drawn at in the sun's shadow maps, at every preset: the coarsest. A map
/// holds only the body's outline seen from the sun, which the levels draw alike at the maps'
/// texels (high's 90 m / 2048 = 4.4 cm; low's car square 7.8 mm, where low draws the coarsest
/// anyway). High's two cascades drew the finest body and wheels, 2 × 41,996 triangles a frame
/// (`render --quality high --json`'s car_triangles_shadow_median), for that outline; now 2 × 5,328.
constexpr int carShadowLevel() { return kCarLevels - 1; }

}  // namespace redline
