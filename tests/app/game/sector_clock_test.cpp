// Sector times as driven, marked against the session's bests: purple for the best of anyone,
// green for the driver's own best, yellow otherwise; the AI's laps on the short loop give the
// times, checked against the lap's own sector times from TrackProgress.

#include <gtest/gtest.h>

#include "app/game/game_session.h"
#include "app/game/opponents.h"
#include "test_car.h"
#include "test_track.h"

namespace redline {
namespace {

TEST(SectorClock, EachSectorAppearsWhenCrossedAndMatchesTheLapsOwnTimes) {
  GameSession session(test::shortLoop(), test::shippedR8(), VehicleModel::Sim, false);
  std::size_t seen = 0;
  std::optional<LapRecord> lap;
  for (int t = 0; t < 240 * 40 && !lap; ++t) {
    lap = session.tick(nullptr);
    const std::vector<HudSector> s = session.sectors().marked(0);
    if (!lap) {
      ASSERT_GE(s.size(), seen);  // Sectors only appear, one at a time, until the lap is done.
      ASSERT_LE(s.size(), seen + 1);
      seen = s.size();
    }
  }
  ASSERT_TRUE(lap);
  const std::vector<HudSector> s = session.sectors().marked(0);
  ASSERT_EQ(s.size(), lap->sector_times_s.size());
  for (std::size_t k = 0; k < s.size(); ++k) {
    EXPECT_NEAR(s[k].time_s, lap->sector_times_s[k], 1.0 / 240 + 1e-9) << k;
    // Alone on the track, the first lap's sectors are the session's best.
    EXPECT_EQ(s[k].mark, SectorMark::SessionBest) << k;
  }
}

TEST(SectorClock, AFasterCarsSectorIsPurpleAndTheSlowerCarsOwnBestGreen) {
  SessionField field;
  field.opponents = 1;
  // The opponent an alien on pole, the player's car (the default AI, pro) driven by the
  // autopilot behind it. (With the pro on pole the alien, 1.5 % faster in a bend, √(1/0.97),
  // follows it and never passes: it is never held up by the 1.5 m/s the passing rule asks.)
  field.player_slot = 1;
  field.ai = {opponentAi(Difficulty::Alien, 0)};
  field.names = {"Fast"};
  GameSession session(test::shortLoop(), test::shippedR8(), VehicleModel::Sim, field, "Me");
  int player_laps = 0;
  bool player_not_purple = false, alien_purple_on_lap_2 = false;
  for (int t = 0; t < 240 * 120 && player_laps < 2; ++t) {
    if (session.tick(nullptr)) ++player_laps;
    const std::size_t me = session.playerIndex(), alien = 1 - me;
    for (const HudSector& s : session.sectors().marked(me)) {
      player_not_purple = player_not_purple || s.mark != SectorMark::SessionBest;
    }
    if (player_laps >= 1) {
      for (const HudSector& s : session.sectors().marked(alien)) {
        alien_purple_on_lap_2 = alien_purple_on_lap_2 || s.mark == SectorMark::SessionBest;
      }
    }
  }
  ASSERT_EQ(player_laps, 2);
  // Somewhere in two laps the player's car set a sector slower than the session's best (the
  // alien's, or its own earlier one), and the alien, on its second lap, set the session's best.
  EXPECT_TRUE(player_not_purple);
  EXPECT_TRUE(alien_purple_on_lap_2);
}

}  // namespace
}  // namespace redline
