#pragma once
// `redline play --replay F`: a replay in the game window, with pause, seek, speed and camera.
// Returns nullopt where no window can be opened (why_no_window says why), else the exit code.

#include <optional>
#include <string>

#include "app/cli/common_options.h"
#include "app/game/game_window.h"

namespace redline {

std::optional<int> runReplayWindow(const std::string& path, const GameWindowOptions& game,
                                   const CommonOptions& options, std::string& why_no_window);

}  // namespace redline
