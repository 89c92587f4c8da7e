#pragma once
// The player's settings (settings.toml, settings_file.h): display, controls, force feedback,
// audio, units and the driver's name. Settings only: what the player chose, never game state.

#include <string>
#include <vector>

#include "app/io/feedback_choice.h"
#include "audio/sound_synth.h"
#include "input/control_mapper.h"
#include "input/feedback/feedback_settings.h"
#include "input/feedback/haptic3_device.h"
#include "input/split_controls.h"
#include "sim/assists/assist_preset.h"
#include "render/render_settings.h"  // QualityPreset

namespace redline {

struct DisplaySettings {
  int width_px = 1280;
  int height_px = 720;
  bool fullscreen = false;
  bool vsync = true;
  int frame_cap_hz = 0;  ///< 0: no cap beyond vsync.
  /// The renderer's quality preset (render/quality_preset.h): auto, low, medium, high, ultra.
  QualityPreset quality = QualityPreset::Auto;
  /// Where the sun stands (render/time_of_day.h): morning, noon or evening.
  TimeOfDay time_of_day = TimeOfDay::Noon;
  /// The scene's fraction of the window's width and height (render/render_scale.h), 0.25 to 1;
  /// 0: the quality preset's.
  double render_scale = 0;
};

/// Bindings, axis shaping and keyboard ramps: exactly what the control mapper runs on.
using ControlSettings = ControlMapperSettings;


enum class SpeedUnits { Kmh, Mph };

/// Split screen's keyboard halves ([split.player1], [split.player2]; input/split_controls.h).
struct SplitSettings {
  std::vector<ControlBindings> player1 = keyboardHalf(1);
  std::vector<ControlBindings> player2 = keyboardHalf(2);
};

struct Settings {
  DisplaySettings display;
  ControlSettings controls;
  FeedbackSettings feedback;  ///< The gain and strengths are the player's; the rest are the model's.
  FeedbackDevice feedback_device = FeedbackDevice::Auto;  ///< [feedback] device.
  /// [feedback] falcon_firmware: Novint's firmware image, loaded into a Falcon at start (empty:
  /// none; a Falcon that already runs one still works).
  std::string falcon_firmware;
  Haptic3Settings falcon;     ///< [feedback.falcon]: the Novint Falcon's mapping.
  SoundSettings audio;        ///< The volumes are the player's; the rest are the synth's.
  SpeedUnits units = SpeedUnits::Kmh;
  std::string driver_name;    ///< Empty until the player gives one (the game then asks).
  /// The controls overlay was closed once: it no longer opens by itself at the start (F1 and
  /// the pause menu still open it).
  bool controls_help_seen = false;
  AssistPreset assists = AssistPreset::All;  ///< [assists] preset, for the player's car.
  SplitSettings split;
};

}  // namespace redline
