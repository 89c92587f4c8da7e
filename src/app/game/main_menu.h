#pragma once
// The main menu (`redline` with no arguments): Race, Time trial, Practice, Replays, Settings,
// Quit, with the track, car, laps, opponents and difficulty chosen beside them. Dear ImGui with
// mouse, keyboard and pad navigation (the window is focused and its first button picked when it
// opens, so arrows or the pad's d-pad and A work at once). Needs a current ImGui frame.

#include <filesystem>
#include <string>
#include <vector>

#include "app/game/game_mode.h"
#include "assets/records/replay.h"

namespace redline {

enum class MainMenuAction { None, Start, WatchReplay, Settings, Quit };

class MainMenu {
 public:
  /// `tracks`, `cars`: the names offered (track ids as the CLI's --track takes them); `track`,
  /// `car`: those picked at first. Each track is shown by its spec's name (trackMenuLabel).
  MainMenu(std::vector<std::string> tracks, std::vector<std::string> cars, int track, int car, RaceSetup setup);

  /// Draws the menu; what the player chose this frame.
  MainMenuAction draw();

  [[nodiscard]] const RaceSetup& setup() const { return setup_; }
  [[nodiscard]] const std::string& track() const { return tracks_[static_cast<std::size_t>(track_)]; }
  [[nodiscard]] const std::string& car() const { return cars_[static_cast<std::size_t>(car_)]; }
  /// The replay picked (WatchReplay).
  [[nodiscard]] const std::filesystem::path& replay() const { return replay_; }
  /// The menu opens again on its first screen (back from a session).
  void reopen() { focus_ = true; replays_open_ = false; }

 private:
  MainMenuAction drawReplays();

  std::vector<std::string> tracks_, cars_;
  std::vector<std::string> track_labels_;  ///< tracks_ as the list shows them.
  std::vector<std::string> car_labels_;    ///< cars_ as the list shows them (carMenuLabel).
  int track_ = 0, car_ = 0;
  RaceSetup setup_;
  bool focus_ = true;
  bool replays_open_ = false;
  std::vector<std::filesystem::path> replay_files_;
  std::vector<std::string> replay_labels_;  ///< Each file's name and replaySummary().
  std::filesystem::path replay_;
};

/// The saved replays (the results screen's "Save replay"), newest first.
std::vector<std::filesystem::path> savedReplays();
/// A replay as the Replays list describes it: its track by name, the player, what was driven,
/// for how long and the player's best lap ("Greeble City - Anna - race, 6 cars, 2 laps - 3:30.2,
/// best 1:41.07, stopped"). Played under Xvfb, the list first showed only session-<date>.rlr
/// names, then began each line with them and the track's id.
std::string replaySummary(const Replay& replay);
/// When a saved replay was recorded, from its file's name (session-2026-12-21T09-12-33Z.rlr,
/// UTC): "21 Dec 2026 09:12 UTC"; empty for a name of another form.
std::string replayDateLabel(const std::filesystem::path& file);
/// A track as the menu's list shows it: its spec's name ("Greeble City"), or its id where the
/// spec cannot be read or names none. The id stays what the session and the CLI are given.
std::string trackMenuLabel(const std::string& track_id);
/// A car as the menu lists it: its file's `[car] name` ("Audi R8 4.2 FSI quattro (2008)"), or
/// its id where the file cannot be read.
std::string carMenuLabel(const std::string& car_id);

}  // namespace redline
