#include "sim/ai/difficulty.h"

#include <iterator>

namespace redline {

const char* difficultyName(Difficulty d) {
  switch (d) {
    case Difficulty::Novice: return "novice";
    case Difficulty::Amateur: return "amateur";
    case Difficulty::Pro: return "pro";
    case Difficulty::Alien: return "alien";
  }
  return "pro";
}

namespace {
constexpr Difficulty kLevels[] = {Difficulty::Novice, Difficulty::Amateur, Difficulty::Pro, Difficulty::Alien};
}  // namespace

std::optional<Difficulty> difficultyFromName(std::string_view name) {
  for (Difficulty d : kLevels) {
    if (name == difficultyName(d)) return d;
  }
  return std::nullopt;
}

std::string difficultyNamesExpected() {
  std::string text;
  const std::size_t n = std::size(kLevels);
  for (std::size_t i = 0; i < n; ++i) {
    if (i > 0) text += i + 1 == n ? " or " : ", ";
    text += difficultyName(kLevels[i]);
  }
  return text;
}

AiDriverSettings aiSettingsFor(Difficulty d) {
  AiDriverSettings s;  // Pro: 97 % of the tires' grip (car_limits.h), 2.4 m from the walls.
  switch (d) {
    case Difficulty::Novice:
      // Cornering speed goes as √(μ): 80 % of the grip is √0.80/√0.97 ≈ 91 % of pro's speed
      // in every bend, about what separates a club driver from a racing one. Its line keeps a
      // metre more from the walls (a tighter path, slower again) and it brakes earlier.
      s.grip_margin = 0.80;
      s.edge_margin_m = 3.4;
      s.anticipation_s = 0.45;
      break;
    case Difficulty::Amateur:
      // 90 %: ≈ 96 % of pro's cornering speed; half a metre more room.
      s.grip_margin = 0.90;
      s.edge_margin_m = 2.9;
      s.anticipation_s = 0.38;
      break;
    case Difficulty::Pro:
      break;
    case Difficulty::Alien:
      // The limit: all the grip the plan knows the tires give (car_limits.h), on pro's line.
      // Measured (redline drive --laps 3 --difficulty alien): no wall touched on Greeble City,
      // Hill Circuit or Proving Ground; at 0.88 of the peak and no load sensitivity in the plan,
      // 91 % had touched Hill Circuit's walls 31 times in two laps.
      s.grip_margin = 1.0;
      break;
  }
  return s;
}

}  // namespace redline
