// The game's replays: a session saved as a replay re-simulates in the headless race exactly (so
// `redline replay` accepts it), and the viewer reaches the recorded state whether it plays
// straight through, at any speed, or seeks back and forth.

#include "app/game/replay_viewer.h"

#include <gtest/gtest.h>

#include "app/game/session_replay.h"
#include "assets/track_builder.h"
#include "assets/track_spec.h"
#include "sim/race/race.h"
#include "test_car.h"
#include "test_track.h"

namespace redline {
namespace {

using test::shortLoop;

ReplayScene sceneOf(Replay replay) {
  return ReplayScene{std::move(replay), test::shippedR8(), VehicleModel::Sim, shortLoop()};
}

/// A session the AI drives for `seconds`, saved as the game saves it.
Replay recordedSession(double seconds) {
  GameSession session(shortLoop(), test::shippedR8(), VehicleModel::Sim, false);
  for (int t = 0; t < static_cast<int>(seconds * 240); ++t) session.tick(nullptr);
  return sessionReplay(session, SessionSource{"short", 0, "audi_r8", "", "sim", 0});
}

TEST(SessionReplay, ReSimulatesInTheHeadlessRaceExactly) {
  const Replay replay = recordedSession(40);  // Past the first lap (under 30 s).
  ASSERT_EQ(replay.lap_times_s.size(), 1u);
  ASSERT_GE(replay.lap_times_s[0].size(), 1u);
  EXPECT_EQ(replay.cars, 1);
  EXPECT_FALSE(replay.rolling_start);
  RaceOptions race;
  race.laps = replay.laps;
  race.rolling_start = replay.rolling_start;
  race.tick_hz = replay.tick_hz;
  // As `redline replay` does: who drove decides the stuck rule and the AI's own gearbox.
  race.driven_by_person = replay.driven_by_person;
  race.input_source = [&replay](std::int64_t tick, std::vector<DriverInput>& in) {
    if (tick >= replay.ticks()) return false;
    in.assign(1, replay.inputs[static_cast<std::size_t>(tick)]);
    return true;
  };
  const RaceResult r = runRace(shortLoop(), test::shippedR8(), race);
  EXPECT_EQ(r.state_hash, replay.state_hash);
  ASSERT_EQ(r.cars[0].laps.size(), replay.lap_times_s[0].size());
  EXPECT_EQ(r.cars[0].laps[0].time_s, replay.lap_times_s[0][0]);
}

// The player waits 10 s on the grid, then drives (the AI for them). The sim leaves a person's
// stopped car where it is (stuck_watch.h), so the replay must say a person drove: re-simulated
// as the AI's car it would have been put back on the road after 4 s, and the run differs.
TEST(SessionReplay, SaysAPersonDroveAndReSimulatesAWaitOnTheGrid) {
  GameSession session(shortLoop(), test::shippedR8(), VehicleModel::Sim, false);
  const DriverInput waiting{};
  for (int t = 0; t < 10 * 240; ++t) session.tick(&waiting);
  for (int t = 0; t < 30 * 240; ++t) session.tick(nullptr);
  const Replay replay = sessionReplay(session, SessionSource{"short", 0, "audi_r8", "", "sim", 0});
  ASSERT_EQ(replay.driven_by_person, std::vector<bool>{true});
  ASSERT_EQ(session.resets(), 0);
  const auto resimulate = [&replay](std::vector<bool> person) {
    RaceOptions race;
    race.laps = replay.laps;
    race.rolling_start = replay.rolling_start;
    race.tick_hz = replay.tick_hz;
    race.driven_by_person = std::move(person);
    race.input_source = [&replay](std::int64_t tick, std::vector<DriverInput>& in) {
      if (tick >= replay.ticks()) return false;
      in.assign(1, replay.inputs[static_cast<std::size_t>(tick)]);
      return true;
    };
    return runRace(shortLoop(), test::shippedR8(), race);
  };
  const RaceResult as_recorded = resimulate(replay.driven_by_person);
  EXPECT_EQ(as_recorded.state_hash, replay.state_hash);
  EXPECT_EQ(as_recorded.cars[0].resets, 0);
  const RaceResult as_ai = resimulate({});
  EXPECT_NE(as_ai.state_hash, replay.state_hash);
  EXPECT_GE(as_ai.cars[0].resets, 1);
}

TEST(SessionReplay, TuningOrAResetByHandMakesASessionUnreplayable) {
  GameSession tuned(shortLoop(), test::shippedR8(), VehicleModel::Sim, false);
  EXPECT_TRUE(tuned.replayable());
  tuned.applySettings(test::shippedR8());
  EXPECT_FALSE(tuned.replayable());
  GameSession reset(shortLoop(), test::shippedR8(), VehicleModel::Sim, false);
  reset.resetCar();
  EXPECT_FALSE(reset.replayable());
}

TEST(ReplayViewer, PlaysToTheRecordedStateAtAnySpeed) {
  const ReplayScene scene = sceneOf(recordedSession(8));
  for (const double speed : {0.25, 1.0, 4.0}) {
    ReplayViewer viewer(scene);
    viewer.setSpeed(speed);
    EXPECT_EQ(viewer.speed(), speed);
    while (!viewer.atEnd()) viewer.advance(1.0 / 60);
    EXPECT_EQ(viewer.session().stateHash(), scene.replay.state_hash) << "at " << speed << "x";
    EXPECT_NEAR(viewer.timeS(), viewer.durationS(), 1e-9);
  }
  ReplayViewer clamp(scene);
  clamp.setSpeed(100);
  EXPECT_EQ(clamp.speed(), ReplayViewer::kMaxSpeed);
  clamp.setSpeed(0);
  EXPECT_EQ(clamp.speed(), ReplayViewer::kMinSpeed);
}

TEST(ReplayViewer, PausedItStandsStill) {
  const ReplayScene scene = sceneOf(recordedSession(2));
  ReplayViewer viewer(scene);
  viewer.advance(0.5);
  const double t = viewer.timeS();
  EXPECT_NEAR(t, 0.5, 1.0 / 240);
  viewer.setPaused(true);
  viewer.advance(1.0);
  EXPECT_EQ(viewer.timeS(), t);
}

TEST(ReplayViewer, SeekingBackReSimulatesToTheSameState) {
  const ReplayScene scene = sceneOf(recordedSession(6));
  ReplayViewer straight(scene);
  straight.seekS(2.5);
  const std::uint64_t at_2_5 = straight.session().stateHash();
  EXPECT_EQ(straight.resimulatedTicks(), 0);

  ReplayViewer seeking(scene);
  seeking.seekS(5.0);
  EXPECT_NE(seeking.session().stateHash(), at_2_5);
  seeking.seekS(2.5);  // Back: from the start again.
  EXPECT_EQ(seeking.session().stateHash(), at_2_5);
  EXPECT_EQ(seeking.resimulatedTicks(), 600);
  EXPECT_NEAR(seeking.timeS(), 2.5, 1e-9);
  seeking.seekS(1e9);  // Past the end: clamped to it.
  EXPECT_EQ(seeking.session().stateHash(), scene.replay.state_hash);
  seeking.seekS(-3);
  EXPECT_EQ(seeking.timeS(), 0);
}

TEST(ReplayViewer, ShowsADriveReplayWithItsRollingStart) {
  // What `redline drive --record` saves: the AI's race with a rolling start.
  Replay replay;
  replay.cars = 1;
  replay.rolling_start = true;
  RaceOptions race;
  race.laps = 1;
  race.on_inputs = [&replay](std::int64_t, const std::vector<DriverInput>& in) {
    replay.inputs.insert(replay.inputs.end(), in.begin(), in.end());
  };
  const RaceResult r = runRace(shortLoop(), test::shippedR8(), race);
  replay.state_hash = r.state_hash;
  const ReplayScene scene = sceneOf(replay);
  ReplayViewer viewer(scene);
  viewer.seekS(viewer.durationS());
  EXPECT_EQ(viewer.session().stateHash(), r.state_hash);
  EXPECT_EQ(viewer.session().progress().lapsCompleted(), 1);
}

TEST(ReplayViewer, AReplayOfSeveralCarsIsRefusedNamingTheFile) {
  Replay replay;
  replay.cars = 3;
  const std::optional<Error> e = ReplayViewer::unviewable(replay, "race.rlr");
  ASSERT_TRUE(e);
  EXPECT_EQ(e->file, "race.rlr");
  EXPECT_EQ(e->key, "cars");
  EXPECT_FALSE(ReplayViewer::unviewable(Replay{}, "one.rlr"));
}

}  // namespace
}  // namespace redline
