#pragma once
// The game windows' loop timings, one set for the one-player game (game_window.cpp) and split
// screen (split_window.cpp), so both stall, open their results and quit alike.

namespace redline {

/// A stall (a window drag, a breakpoint) runs at most this much sim time at once, so the
/// catch-up cannot spiral (docs/design.md, "Layers and the loop") (s).
inline constexpr double kMaxFrameS = 0.25;
/// A race's results open this long after the (last) person at the wheel takes the flag, while
/// the AI drives the cool-down lap (s).
inline constexpr double kResultsAfterFinishS = 3.0;
/// Race control's cool-down after the last car is in (s).
inline constexpr double kCoolDownS = 5.0;
/// Under --autopilot the results stay up this long once the race is over, then the game quits (s).
inline constexpr double kAutopilotResultsS = 2.0;

}  // namespace redline
