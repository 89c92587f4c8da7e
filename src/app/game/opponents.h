#pragma once
// The AI opponents of a race in the game window: their difficulty (the share of the tires' grip
// the AI plans its speeds with, and how close to the walls its line runs), their names and the
// colour each car is painted.
// (Difficulty itself is sim/ai/difficulty.h; this adds the spread between the cars.) No rubber-banding: an opponent's pace is set before the start.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "sim/ai/ai_driver.h"
#include "sim/ai/difficulty.h"

namespace redline {

inline constexpr int kMaxOpponents = 23;

/// Opponent `k`'s (0-based) AI settings at difficulty `d`: each a little apart from the next,
/// so that the field spreads out rather than driving nose to tail on one line.
AiDriverSettings opponentAi(Difficulty d, int k);
/// The `count` opponents' AI settings.
std::vector<AiDriverSettings> opponentAis(Difficulty d, int count);

/// The `count` opponents' names (race control's field names).
std::vector<std::string> opponentNames(int count);

/// Car `k`'s paint in the field (RGB 0..1); the player's car keeps the body's own red.
std::array<float, 3> opponentPaint(int k);

}  // namespace redline
