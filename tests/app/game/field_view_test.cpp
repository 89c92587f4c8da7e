// app/game/field_view.h's paints: one colour per entrant, the same in every split-screen view.
// Each player's own car (ownPaint, what the renderer paints the car it follows) is the colour the
// other players' views give it (fieldCars), and no two of the field's cars share one.

#include "app/game/field_view.h"

#include <gtest/gtest.h>

#include <map>
#include <set>

#include "app/game/game_session.h"
#include "app/game/opponents.h"
#include "assets/car_body_mesh.h"
#include "test_car.h"
#include "test_track.h"

namespace redline {
namespace {

TEST(FieldView, EveryCarHasOneColourInEveryPlayersView) {
  SessionField field;
  field.opponents = 2;
  field.ai = opponentAis(Difficulty::Pro, 2);
  field.names = opponentNames(2);
  field.more_players = {"Bob", "Cy"};
  GameSession session(test::shortLoop(), test::shippedR8(), VehicleModel::Sim, field, "Ann");
  ASSERT_EQ(session.cars(), 5u);
  ASSERT_EQ(session.seats(), 3u);
  // Car → the paint each view draws it in: its own player's through ownPaint, the others'
  // through fieldCars (every car but the seated one's, in grid order).
  std::map<std::size_t, std::set<std::array<float, 3>>> seen;
  for (std::size_t k = 0; k < session.seats(); ++k) {
    session.seat(k);
    seen[session.playerIndex()].insert(ownPaint(session));
    std::vector<FieldCar> others;
    fieldCars(session, 1.0, others);
    ASSERT_EQ(others.size(), session.cars() - 1);
    std::size_t j = 0;
    for (std::size_t car = 0; car < session.cars(); ++car) {
      if (car == session.playerIndex()) continue;
      seen[car].insert(others[j++].paint);
    }
  }
  session.seat(0);
  std::set<std::array<float, 3>> colours;
  for (const auto& [car, paints] : seen) {
    EXPECT_EQ(paints.size(), 1u) << "car " << car << " is drawn in " << paints.size() << " colours";
    colours.insert(*paints.begin());
  }
  EXPECT_EQ(colours.size(), session.cars());  // One each.
  // One player: the player's car keeps the body's own red, as before split screen.
  SessionField alone;
  alone.opponents = 2;
  alone.ai = opponentAis(Difficulty::Pro, 2);
  alone.names = opponentNames(2);
  GameSession one(test::shortLoop(), test::shippedR8(), VehicleModel::Sim, alone, "Ann");
  EXPECT_EQ(ownPaint(one), (std::array<float, 3>{kCarPaint[0], kCarPaint[1], kCarPaint[2]}));
}

}  // namespace
}  // namespace redline
