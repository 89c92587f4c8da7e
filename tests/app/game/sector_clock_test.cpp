// Sector times as driven, marked against the session's bests: purple for the best of anyone,
// green for the driver's own best, yellow otherwise; the AI's laps on the short loop give the
// times, checked against the lap's own sector times from TrackProgress.

#include <gtest/gtest.h>

#include <map>
#include <utility>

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

// Two cars racing two laps of the short loop: each sector, as it is driven, is purple where it is
// the best of anyone so far, green where it is the driver's own best, yellow otherwise, checked
// against the times of every sector driven before it. (This test once asked the alien on pole to
// set the purples and the pro behind it the greens; but the pro got by the alien within 10 s of
// the start, on main too, and the test passed only while the pro's second lap had one sector
// slower than its first: 2026-12-21, found when the closed-throttle clutch made all three faster.)
TEST(SectorClock, EachSectorIsPurpleGreenOrYellowAgainstTheBestsBeforeIt) {
  SessionField field;
  field.opponents = 1;
  field.player_slot = 1;
  field.ai = {opponentAi(Difficulty::Alien, 0)};
  field.names = {"Fast"};
  field.player_is_person = false;  // The autopilot drives the player's car (tick(nullptr)).
  GameSession session(test::shortLoop(), test::shippedR8(), VehicleModel::Sim, field, "Me");
  std::map<std::size_t, double> session_best;                     // By sector.
  std::map<std::pair<std::size_t, std::size_t>, double> own_best;  // By car and sector.
  std::size_t shown[2] = {0, 0};
  int player_laps = 0, sectors = 0;
  std::map<SectorMark, int> marks;
  for (int t = 0; t < 240 * 120 && player_laps < 2; ++t) {
    if (session.tick(nullptr)) ++player_laps;
    for (std::size_t car = 0; car < 2; ++car) {
      const std::vector<HudSector>& m = session.sectors().marked(car);
      if (m.size() == shown[car]) continue;
      shown[car] = m.size();
      if (m.empty()) continue;
      const std::size_t k = m.size() - 1;  // The sector just driven.
      const double time_s = m.back().time_s;
      const bool best_of_all = !session_best.count(k) || time_s <= session_best[k];
      const bool own = !own_best.count({car, k}) || time_s <= own_best[{car, k}];
      const SectorMark expected =
          best_of_all ? SectorMark::SessionBest : (own ? SectorMark::PersonalBest : SectorMark::Slower);
      EXPECT_EQ(m.back().mark, expected) << "car " << car << ", sector " << k + 1 << ", " << time_s << " s";
      session_best[k] = best_of_all ? time_s : session_best[k];
      own_best[{car, k}] = own ? time_s : own_best[{car, k}];
      ++sectors;
      ++marks[m.back().mark];
    }
  }
  ASSERT_EQ(player_laps, 2);
  // Both cars' sectors of two laps (the alien's second may still be under way), and the second
  // car over each of lap 1's lines was not the best of anyone there.
  EXPECT_GE(sectors, 10);
  EXPECT_GT(marks[SectorMark::SessionBest], 0);
  EXPECT_GT(marks[SectorMark::PersonalBest] + marks[SectorMark::Slower], 0);
}

}  // namespace
}  // namespace redline
