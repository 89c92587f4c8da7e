#pragma once
// `redline play --connect HOST:PORT`: a LAN race in the game window (docs/design.md, "LAN
// races"). The lobby (the drivers in, who is ready; Enter or the button to say ready), then the
// race: the player's car predicted from the player's own inputs (own_car_prediction.h), the
// others interpolated between snapshots (remote_cars.h), the round trip in the HUD, and the
// server's classification at the end. Returns nullopt where no window can be opened.

#include <optional>
#include <string>

#include "app/cli/common_options.h"
#include "app/game/game_window.h"

namespace redline {

struct NetWindowOptions {
  std::string connect;  ///< HOST:PORT
  std::string name;     ///< The driver's name in the lobby.
};

std::optional<int> runNetWindow(const NetWindowOptions& net, const GameWindowOptions& game, const CommonOptions& options,
                                std::string& why_no_window);

}  // namespace redline
