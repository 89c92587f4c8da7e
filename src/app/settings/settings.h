#pragma once
// The player's settings (settings.toml, settings_file.h): display, controls, force feedback,
// audio, units and the driver's name. Settings only: what the player chose, never game state.

#include <string>
#include <vector>

#include "input/axis_curve.h"
#include "input/binding.h"
#include "input/feedback/feedback_settings.h"
#include "input/keyboard_ramp.h"

namespace redline {

struct DisplaySettings {
  int width_px = 1280;
  int height_px = 720;
  bool fullscreen = false;
  bool vsync = true;
  int frame_cap_hz = 0;  ///< 0: no cap beyond vsync.
};

struct ControlSettings {
  AxisSettings steer_axis{0.02, 1.0, 1.0, false};
  AxisSettings throttle_axis{0.03, 0.98, 1.0, false};
  AxisSettings brake_axis{0.03, 0.98, 1.0, false};
  AxisSettings clutch_axis{0.05, 0.95, 1.0, false};
  KeyboardRampSettings keyboard;
  std::vector<ControlBindings> bindings = defaultBindings();
};

struct AudioSettings {  ///< Volumes, 0 silent .. 1 full.
  double master = 0.8;
  double engine = 1.0;
  double tires = 0.8;
  double wind = 0.5;
};

enum class SpeedUnits { Kmh, Mph };

struct Settings {
  DisplaySettings display;
  ControlSettings controls;
  FeedbackSettings feedback;  ///< The gain and strengths are the player's; the rest are the model's.
  AudioSettings audio;
  SpeedUnits units = SpeedUnits::Kmh;
  std::string driver_name = "Player";
};

}  // namespace redline
