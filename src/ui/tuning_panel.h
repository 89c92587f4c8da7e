#pragma once
// The tuning panel (report 7.2): sliders over a copy of the car's settings, the camera and the
// render effects, and a reset-car button. The caller hands changed settings to the sim, which
// applies them at the next tick. Sliders are bounded to what the car can take (the rest length
// to the report's 0.08–0.30 m). Needs a current ImGui frame.

#include <string>
#include <vector>

#include "render/camera.h"
#include "render/render_settings.h"
#include "sim/vehicle/car_settings.h"

namespace redline {

struct TuningPanelResult {
  bool settings_changed = false;  ///< `settings` was edited: queue it for the next tick.
  bool reset_car = false;         ///< Put the car back on the road, facing the right way.
  bool selection_changed = false;  ///< Another track or car was picked: start a new session.
};

/// The track and car dropdowns: the names on offer and the index of the one picked.
struct SessionChoice {
  std::vector<std::string> tracks, cars;
  int track = 0, car = 0;
};

TuningPanelResult drawTuningPanel(CarSettings& settings, RenderSettings& effects, CameraMode& camera,
                                  SessionChoice& choice);

}  // namespace redline
