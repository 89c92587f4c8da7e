#include "app/game/opponents.h"

#include "sim/race/field_names.h"

namespace redline {

namespace {

// Spread between cars: 0, 0.0075 or 0.015 of the grip share below the level's, so that
// neighbours on the grid do not drive nose to tail on one line at one pace. Below only: the
// level's share is the most its tracking keeps off the walls (difficulty.cpp, alien).
constexpr double kSpreadGrip = 0.0075;

// Distinct at a glance from the chase camera, none the player's red.
constexpr std::array<std::array<float, 3>, kMaxOpponents> kPaints{{
    {0.05f, 0.25f, 0.75f}, {0.95f, 0.75f, 0.05f}, {0.05f, 0.55f, 0.20f}, {0.90f, 0.90f, 0.92f},
    {0.05f, 0.05f, 0.06f}, {0.95f, 0.45f, 0.05f}, {0.45f, 0.10f, 0.60f}, {0.05f, 0.65f, 0.70f},
    {0.55f, 0.55f, 0.58f}, {0.95f, 0.40f, 0.60f}, {0.40f, 0.75f, 0.10f}, {0.10f, 0.12f, 0.35f},
    {0.60f, 0.35f, 0.15f}, {0.30f, 0.60f, 0.95f}, {0.80f, 0.80f, 0.40f}, {0.20f, 0.35f, 0.25f},
    {0.70f, 0.20f, 0.30f}, {0.35f, 0.30f, 0.60f}, {0.85f, 0.60f, 0.40f}, {0.15f, 0.45f, 0.45f},
    {0.95f, 0.95f, 0.55f}, {0.50f, 0.05f, 0.10f}, {0.25f, 0.25f, 0.28f}}};

}  // namespace

AiDriverSettings opponentAi(Difficulty d, int k) {
  AiDriverSettings ai = aiSettingsFor(d);
  // 0, 1, 2, 0, … steps of the spread: neighbours on the grid differ.
  ai.grip_margin -= kSpreadGrip * (k % 3);
  return ai;
}

std::vector<AiDriverSettings> opponentAis(Difficulty d, int count) {
  std::vector<AiDriverSettings> out;
  for (int k = 0; k < count; ++k) out.push_back(opponentAi(d, k));
  return out;
}

std::vector<std::string> opponentNames(int count) {
  // Race control's names (field_names.h), in grid order.
  return fieldNames(count);
}

std::array<float, 3> opponentPaint(int k) { return kPaints[static_cast<std::size_t>(k) % kPaints.size()]; }

}  // namespace redline
