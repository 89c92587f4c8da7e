// Split screen's viewports (app/game/split_layout.h) tile the window, every pixel in at most one
// and all of them covered but the spare quadrant of three; and a session with more than one
// person at the wheel (GameSession's seats): the players' cars at the back of the grid, each
// one driven only by its own player's input, each seat reading its own car.

#include <gtest/gtest.h>

#include <vector>

#include "app/game/game_session.h"
#include "app/game/opponents.h"
#include "app/game/split_layout.h"
#include "test_car.h"
#include "test_track.h"

namespace redline {
namespace {

// How many viewports cover each pixel.
std::vector<int> coverage(const std::vector<ViewportPx>& ports, int w, int h) {
  std::vector<int> n(static_cast<std::size_t>(w * h), 0);
  for (const ViewportPx& v : ports) {
    for (int y = v.y; y < v.y + v.h; ++y) {
      for (int x = v.x; x < v.x + v.w; ++x) ++n[static_cast<std::size_t>(y * w + x)];
    }
  }
  return n;
}

TEST(SplitLayout, TheViewportsTileTheWindow) {
  for (const auto& [w, h] : std::vector<std::pair<int, int>>{{1280, 720}, {641, 361}, {320, 240}}) {
    for (int players = 1; players <= 4; ++players) {
      const std::vector<ViewportPx> ports = splitViewports(players, w, h);
      ASSERT_EQ(ports.size(), static_cast<std::size_t>(players));
      std::vector<int> n = coverage(ports, w, h);
      ViewportPx spare;
      if (splitSpareQuadrant(players, w, h, spare)) n = [&] {
        std::vector<ViewportPx> all = ports;
        all.push_back(spare);
        return coverage(all, w, h);
      }();
      for (int v : n) ASSERT_EQ(v, 1) << players << " players at " << w << "x" << h;
    }
  }
  // Two: top and bottom, each the window's whole width.
  const std::vector<ViewportPx> two = splitViewports(2, 1280, 720);
  EXPECT_EQ(two[0].y, 0);
  EXPECT_EQ(two[0].w, 1280);
  EXPECT_EQ(two[1].y, 360);
  EXPECT_EQ(two[1].h, 360);
  // Four: quadrants, player 1 top left, player 4 bottom right.
  const std::vector<ViewportPx> four = splitViewports(4, 1280, 720);
  EXPECT_EQ(four[3].x, 640);
  EXPECT_EQ(four[3].y, 360);
  EXPECT_EQ(four[3].w, 640);
  ViewportPx none;
  EXPECT_FALSE(splitSpareQuadrant(4, 1280, 720, none));
}

TEST(SplitSession, EachPlayerDrivesOnlyTheirOwnCarAtTheBackOfTheGrid) {
  SessionField field;
  field.opponents = 2;
  field.ai = opponentAis(Difficulty::Pro, 2);
  field.names = opponentNames(2);
  field.more_players = {"Bob"};
  RaceControlSettings rules;
  rules.laps = 1;
  field.race = rules;
  GameSession session(test::shortLoop(), test::shippedR8(), VehicleModel::Sim, field, "Ann");
  ASSERT_EQ(session.cars(), 4u);
  ASSERT_EQ(session.seats(), 2u);
  EXPECT_EQ(session.seatCar(0), 2u);
  EXPECT_EQ(session.seatCar(1), 3u);
  EXPECT_EQ(session.carName(2), "Ann");
  EXPECT_EQ(session.carName(3), "Bob");
  EXPECT_TRUE(session.fieldOptions().driven_by_person[2]);
  EXPECT_TRUE(session.fieldOptions().driven_by_person[3]);
  EXPECT_FALSE(session.fieldOptions().driven_by_person[0]);
  while (!session.race()->mayDrive()) session.tick(std::span<const DriverInput* const>());
  const Vec3 bob_start = session.carCurrent(3).position;
  // Ann flat out, Bob on the brakes, for 3 s.
  DriverInput flat_out, stopped;
  flat_out.throttle = 1;
  stopped.brake = 1;
  const DriverInput* const both[] = {&flat_out, &stopped};
  for (int t = 0; t < 720; ++t) session.tick(std::span<const DriverInput* const>(both));
  EXPECT_GT(session.carCurrent(2).forward_speed_mps, 10.0);
  EXPECT_LT(std::abs(session.carCurrent(3).forward_speed_mps), 0.5);
  EXPECT_LT(std::hypot(session.carCurrent(3).position.x - bob_start.x, session.carCurrent(3).position.y - bob_start.y), 0.5);
  // Each seat reads its own car.
  session.seat(0);
  EXPECT_EQ(session.playerIndex(), 2u);
  EXPECT_GT(session.hud(60).speed_kmh, 36.0);
  EXPECT_EQ(session.lastInput().throttle, 1.0);
  session.seat(1);
  EXPECT_EQ(session.playerIndex(), 3u);
  EXPECT_LT(session.hud(60).speed_kmh, 2.0);
  EXPECT_EQ(session.lastInput().brake, 1.0);
  EXPECT_EQ(session.inputs().size(), session.fieldInputs().size() / session.cars());
}

}  // namespace
}  // namespace redline
