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
  AiDriverSettings s;  // Pro: the tuned driver, 88 % of the grip, 2.4 m from the walls.
  switch (d) {
    case Difficulty::Novice:
      // Cornering speed goes as √(μ): 70 % of the grip is √0.70/√0.88 ≈ 89 % of pro's speed
      // in every bend, about what separates a club driver from a racing one. Its line keeps a
      // metre more from the walls (a tighter path, slower again) and it brakes earlier.
      s.grip_margin = 0.70;
      s.edge_margin_m = 3.4;
      s.anticipation_s = 0.45;
      break;
    case Difficulty::Amateur:
      // 80 %: ≈ 95 % of pro's cornering speed; half a metre more room.
      s.grip_margin = 0.80;
      s.edge_margin_m = 2.9;
      s.anticipation_s = 0.38;
      break;
    case Difficulty::Pro:
      break;
    case Difficulty::Alien:
      // 91 %: ≈ 102 % of pro's cornering speed, on pro's line. Pro's 88 % is where the AI's
      // tracking still keeps it off every wall; above it the car runs wide over Hill Circuit's
      // crests. Measured (drive --cars 12 --laps 2 --standing-start, Hill Circuit): 91 %, 31
      // wall touches, no car contact, no reset; 94 %, 35 touches, 21 contacts, 3 resets; pro
      // none. Nor nearer the walls: with the line 2.1–2.2 m from them one AI car alone hit the
      // walls of Hill Circuit 8–14 times in 2 laps (its error over the crests is more than the
      // metre left).
      s.grip_margin = 0.91;
      break;
  }
  return s;
}

}  // namespace redline
