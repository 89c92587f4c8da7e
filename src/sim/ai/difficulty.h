#pragma once
// How hard the AI drives: the share of the tires' grip it plans its speeds with, and how much of
// the road its racing line uses. The same driver at every level (no rubber-banding: its pace
// never depends on where the other cars are); a lower level is a driver who leaves a margin.

#include <optional>
#include <string>
#include <string_view>

#include "sim/ai/ai_driver.h"

namespace redline {

enum class Difficulty { Novice, Amateur, Pro, Alien };

/// "novice", "amateur", "pro", "alien".
const char* difficultyName(Difficulty d);
/// The level named (as difficultyName writes it); empty for anything else.
std::optional<Difficulty> difficultyFromName(std::string_view name);
/// The names difficultyFromName takes, for a refusal's "expected": "novice, amateur, pro or alien".
std::string difficultyNamesExpected();

/// The AI's settings at this level. Pro is AiDriverSettings{} itself, the driver every race so far
/// has used (and the golden hashes pin); the others change only the grip share, the line's
/// margin to the walls and how early it brakes.
AiDriverSettings aiSettingsFor(Difficulty d);

}  // namespace redline
