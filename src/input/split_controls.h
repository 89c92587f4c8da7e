#pragma once
// Split screen's controls (app/game/split_window.h): 2 to 4 people on one machine, each with a
// ControlMapper of their own. Players 1 and 2 each have a half of the keyboard (player 1 the
// left, WASD; player 2 the right, the arrows; settings.toml's [split.player1] and
// [split.player2]); every player also drives one pad or wheel, given out in the order the
// devices were connected (the first to player 1, the second to player 2, ...). Each player's
// mapper sees every key (their half binds only their own) and only their own device, through
// the pad and wheel sources of [controls.bindings] with no device named in them, so two pads
// of one make (one GUID) are still two players'. Pure: the SDL side reads the devices.

#include <vector>

#include "input/brake_to_reverse.h"
#include "input/control_mapper.h"

namespace redline {

constexpr int kMaxSplitPlayers = 4;

/// The default keyboard half of player `player` (1 or 2), every control in Control's order
/// (pause with no key: Escape is the window's); none for players 3 and 4 (a pad each).
std::vector<ControlBindings> keyboardHalf(int player);

/// Player k's bindings: their keyboard half's keys, and the pad and wheel sources (buttons and
/// axes) of `shared`, the one-player bindings, which then take the player's own device.
std::vector<ControlBindings> splitPlayerBindings(const std::vector<ControlBindings>& half,
                                                 const std::vector<ControlBindings>& shared);

/// What player `player` (0-based) sees of `raw`: every key, and the device connected
/// `player`-th (none where fewer are connected).
RawInputs splitPlayerInputs(const RawInputs& raw, int player);

class SplitControls {
 public:
  /// `base`: settings.toml's controls (curves, ramps, the pad and wheel bindings); `halves`:
  /// players 1 and 2's keyboard halves (fewer: the defaults).
  SplitControls(int players, const ControlMapperSettings& base, const std::vector<std::vector<ControlBindings>>& halves);

  /// One frame of every device: each player's controls mapped over `dt_s`.
  void update(const RawInputs& raw, double dt_s);
  [[nodiscard]] int players() const { return static_cast<int>(players_.size()); }
  /// Player k's presses and driving this frame.
  [[nodiscard]] const MappedInput& mapped(int k) const { return players_[static_cast<std::size_t>(k)].mapped; }
  /// Player k's input for the next tick: the frame's driving, a gear request once, and
  /// brake-to-reverse on their own car.
  DriverInput tickInput(int k);
  /// Player k's car after a tick (brake-to-reverse, speed-sensitive steering).
  void observeCar(int k, int gear, double forward_speed_mps, double dt_s);
  [[nodiscard]] const ControlMapperSettings& settings(int k) const {
    return players_[static_cast<std::size_t>(k)].mapper.settings();
  }

 private:
  struct Player {
    ControlMapper mapper;
    MappedInput mapped;
    BrakeToReverse reverse;
    GearRequest pending_gear = GearRequest::None;
    int gear = 1;
    double forward_speed_mps = 0;
    double tick_s = 0;
  };
  std::vector<Player> players_;
};

}  // namespace redline
