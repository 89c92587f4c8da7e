#pragma once
// Split screen (issue 20): 2 to 4 people race on one machine, each in a viewport of their own
// (split_layout.h) with their own camera (their camera key cycles it), HUD (position, lap, gaps,
// speed, their name) and controls (input/split_controls.h: keyboard halves, then pads and wheels
// one each in the order they were connected); the AI fills the rest of the grid. One race
// control classifies everyone; each player's laps go into the lap records under their own name.
// `redline play --players N` and the main menu's Race with Players > 1 open it.

#include <optional>
#include <string>
#include <vector>

#include "app/cli/common_options.h"
#include "app/game/game_window.h"

namespace redline {

/// The players' names: `first` (--name) or settings.toml's driver for player 1, then `given`
/// (--names, comma-separated) for each in order, else "Player k".
std::vector<std::string> splitPlayerNames(int players, const std::string& first, const std::string& given,
                                          const std::string& settings_name);

/// Runs a split-screen race of `game.race.players` players (game.race's laps, opponents and
/// difficulty); `names` from splitPlayerNames. Returns nullopt where no window can be opened,
/// else the exit code (2 for a bad name).
std::optional<int> runSplitWindow(const GameWindowOptions& game, const CommonOptions& options,
                                  const std::vector<std::string>& names, std::string& why_no_window);

}  // namespace redline
