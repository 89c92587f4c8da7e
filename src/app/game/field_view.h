#pragma once
// The race's other cars as the game window shows them: each interpolated between its last two
// ticks in its own paint for the renderer, its driver's name over it (ImGui foreground text at
// the car's roof projected through the camera), and every car on the HUD's minimap.

#include <array>
#include <vector>

#include "app/game/game_session.h"
#include "render/camera.h"
#include "render/field_car.h"
#include "ui/hud.h"

namespace redline {

/// Car `car`'s paint, one per entrant and the same in every view whichever seat looks (split
/// screen): the first person's car the body's own red, the others the k-th of opponents.h in
/// grid order, that car skipped.
std::array<float, 3> carPaint(const GameSession& session, std::size_t car);
/// The seated player's own car's paint: what the renderer paints the car it follows
/// (Renderer::setCarPaint), so that it looks the same in its own view as in the others'.
std::array<float, 3> ownPaint(const GameSession& session);

/// Every car but the player's, `alpha` of the way from its previous tick to its current one.
void fieldCars(const GameSession& session, double alpha, std::vector<FieldCar>& out);

/// The names over the cars in `cars` (fieldCars' order) seen from `view`, nearest last, within
/// 150 m; needs a current ImGui frame.
/// `x0_px`, `y0_px`: the view's top-left corner in the window (split screen's viewports).
void drawNameTags(const GameSession& session, const std::vector<FieldCar>& cars, const CameraView& view,
                  int width_px, int height_px, float x0_px = 0, float y0_px = 0);

/// Every car's dot on the minimap.
void fillMap(const GameSession& session, HudData& hud);

}  // namespace redline
