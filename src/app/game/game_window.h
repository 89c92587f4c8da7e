#pragma once
// The game: a window, the main menu, the fixed 240 Hz tick driven by the player's devices
// (app/io/game_io.h) and the AI opponents' drivers, frames drawn between the last two ticks, the
// HUD, the pause menu and the results. Returns nullopt where no window can be opened
// (the caller then takes the headless fallback), else the exit code.

#include <optional>
#include <string>

#include "app/cli/common_options.h"
#include "app/game/game_competition.h"
#include "app/game/game_mode.h"
#include "app/scr/scr_race.h"

namespace redline {

struct GameWindowOptions {
  std::string camera = "chase";
  bool fullscreen = false;
  int fps_cap = 60;      ///< 30, 60 or 0 (uncapped),
  bool fps_cap_given = false;  ///< when given on the command line (else settings.toml's [display]).
  int max_frames = 0;    ///< Quit after this many frames (0: when the player quits).
  CompetitionOptions competition;  ///< --name, --db, --record.
  std::string quality;   ///< --quality (checked); empty: settings.toml's display.quality.
  std::string time_of_day;  ///< --time-of-day (checked); empty: settings.toml's display.time_of_day.
  /// --render-scale (checked); empty: settings.toml's display.render_scale, else the preset's.
  std::string render_scale;
  RaceSetup race;        ///< --mode, --opponents, --laps, --difficulty.
  /// --autopilot: the AI drives the player's car, the menus are skipped, and the game quits by
  /// itself once the race (or, out of a race, --frames) is over and its results have been shown.
  bool autopilot = false;
  bool menu = false;     ///< Open on the main menu (`redline` with no arguments).
  /// --driver scr: an SCR client drives the player's car in real time (app/scr/scr_realtime.h).
  std::optional<ScrServerOptions> scr;
};

/// A race the main menu started with Players > 1: the caller runs it in split screen
/// (split_window.h) on this track and car, then may open the menu again.
struct SplitChoice {
  RaceSetup race;
  std::string track, car;
};

/// `replay_chosen`: set where the player picked a replay to watch in the main menu (the caller
/// shows it and may open the menu again); `split_chosen`, where they started a split-screen race.
std::optional<int> runGameWindow(const GameWindowOptions& game, const CommonOptions& options,
                                 std::string& why_no_window, std::string* replay_chosen = nullptr,
                                 std::optional<SplitChoice>* split_chosen = nullptr);

}  // namespace redline
