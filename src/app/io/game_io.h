#pragma once
// Everything between the player and the game window's loop: settings.toml loaded at start and
// applied (display, controls, feedback, audio, units), the controls of every device through
// one ControlMapper, force feedback and sound from the sim's state, and the Settings menu whose
// changes apply at once and are saved atomically. Audio and haptics fail soft: without a sound
// card or a feedback device the game runs the same, silent or without forces.
//
// The window's loop calls, in order:
//   GameIo io(flags);           settings loaded: io.display() says how to open the window
//   io.start(window);           devices, controller mappings, audio
//   per event  if (io.handleEvent(e)) skip it
//   per frame  io.frame(dt)     -> camera / reset / pause presses
//   per tick   io.tickInput(), then io.afterTick(before, after, contact, dt)
//   per frame  io.output(state, driving); io.decorateHud(hud); io.drawSettings()

#include <SDL.h>

#include <filesystem>
#include <memory>
#include <string>

#include "app/game/gl_window.h"
#include "app/io/display_choice.h"
#include "app/io/game_audio.h"
#include "app/io/game_controls.h"
#include "app/io/game_feedback.h"
#include "app/io/settings_menu.h"
#include "app/settings/settings.h"
#include "ui/hud.h"

namespace redline {

class GameIo {
 public:
  /// Loads settings.toml (warnings to stderr) and resolves the display against the flags.
  explicit GameIo(const DisplayFlags& flags);
  ~GameIo();
  GameIo(const GameIo&) = delete;
  GameIo& operator=(const GameIo&) = delete;

  [[nodiscard]] const DisplayChoice& display() const { return display_; }
  /// settings.toml's [assists] preset, for the player's car.
  [[nodiscard]] AssistPreset assistPreset() const { return settings_.assists; }
  /// With the window open: controller mappings, devices, feedback, audio.
  void start(GlWindow& window);

  /// Hot-plug, and the window's own keys: F11 fullscreen, V vsync (saved to the settings).
  /// True when the event is taken (a key pressed to bind it): the window must not act on it.
  bool handleEvent(const SDL_Event& event);
  MappedInput frame(double frame_s);
  DriverInput tickInput() { return controls_->tickInput(); }
  void afterTick(const VehicleState& before, const VehicleState& after, bool in_contact, double dt_s);
  /// Feedback and sound for the frame; `driving` false while paused or in a menu.
  void output(const VehicleState& state, bool driving);
  void decorateHud(HudData& hud);

  /// The settings as loaded and since changed in the menu (the controls overlay's bindings).
  [[nodiscard]] const Settings& settings() const { return settings_; }
  /// settings.toml; empty when neither XDG_CONFIG_HOME nor HOME gives one.
  [[nodiscard]] const std::filesystem::path& settingsPath() const { return path_; }
  void openSettings() { menu_open_ = true; }
  [[nodiscard]] bool settingsOpen() const { return menu_open_; }
  /// The Settings menu, when open (inside an ImGui frame).
  void drawSettings();

  void toggleVsync();
  void toggleFullscreen();
  [[nodiscard]] int frameCapHz() const { return display_.frame_cap_hz; }
  /// settings.toml's (or the menu's) quality preset name (render/quality_preset.h).
  [[nodiscard]] QualityPreset quality() const { return settings_.display.quality; }
  /// `"units":..,"speed_unit":..,"vsync":..,"frame_cap_hz":..,"width":..,"height":..,
  /// "feedback_device":..,"audio":..,"devices":..` for play's --json (no braces).
  [[nodiscard]] std::string jsonFields() const;
  /// Saves the settings if a change is not yet saved (a slider still held when the game stops).
  void saveIfChanged() {
    if (dirty_) save();
  }

 private:
  void applyDisplay();
  void save();
  [[nodiscard]] std::vector<std::string> deviceNames() const;

  Settings settings_;
  std::filesystem::path path_;
  DisplayChoice display_;
  GlWindow* window_ = nullptr;
  std::unique_ptr<GameControls> controls_;
  std::unique_ptr<GameFeedback> feedback_;
  std::unique_ptr<GameAudio> audio_;
  Uint32 subsystems_ = 0;
  double throttle_ = 0;
  bool menu_open_ = false, dirty_ = false;
  bool focused_ = true;  ///< The window has the input focus: no force is sent without it.
  SettingsMenuState menu_;
  std::string save_status_;
  HudSpeed last_speed_;
};

}  // namespace redline
