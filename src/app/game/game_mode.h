#pragma once
// What a session in the game window is: a race against AI opponents under race control, a time
// trial alone against the ghost of the best lap, or practice alone with neither.

#include <optional>
#include <string>

#include "sim/ai/difficulty.h"

namespace redline {

enum class GameMode { Race, Trial, Practice };

/// "race", "trial", "practice"; none for anything else.
inline std::optional<GameMode> parseGameMode(const std::string& text) {
  if (text == "race") return GameMode::Race;
  if (text == "trial") return GameMode::Trial;
  if (text == "practice") return GameMode::Practice;
  return std::nullopt;
}

inline const char* gameModeName(GameMode m) {
  switch (m) {
    case GameMode::Race: return "race";
    case GameMode::Trial: return "trial";
    case GameMode::Practice: return "practice";
  }
  return "trial";
}

/// A race's make-up: what the main menu and `play --opponents --laps --difficulty` choose.
struct RaceSetup {
  GameMode mode = GameMode::Trial;
  int opponents = 11;  ///< 0..23 (kMaxOpponents).
  int laps = 3;
  Difficulty difficulty = Difficulty::Pro;
  /// The player's place on the grid, 1 (pole) to opponents + 1; 0: last, behind the field.
  int grid_slot = 0;
  /// People at the wheel, 1..4 (kMaxSplitPlayers): more than one races in split screen
  /// (split_window.h), the others' cars in the slots behind the first's.
  int players = 1;
};

}  // namespace redline
