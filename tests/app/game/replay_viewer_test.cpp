// The game's replays: a session saved as a replay re-simulates in the headless race exactly (so
// `redline replay` accepts it), and the viewer reaches the recorded state whether it plays
// straight through, at any speed, or seeks back and forth.

#include "app/game/replay_viewer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "app/game/main_menu.h"
#include "app/game/opponents.h"
#include "app/game/session_replay.h"
#include "assets/records/replay_file.h"
#include "assets/track_builder.h"
#include "assets/track_spec.h"
#include "sim/race/field_names.h"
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

TEST(ReplayViewer, AReplayWhosePlayerIsNotInItsFieldIsRefusedNamingTheFile) {
  Replay replay;
  replay.cars = 3;
  replay.player = 3;
  const std::optional<Error> e = ReplayViewer::unviewable(replay, "race.rlr");
  ASSERT_TRUE(e);
  EXPECT_EQ(e->file, "race.rlr");
  EXPECT_EQ(e->key, "player");
  replay.player = 2;
  EXPECT_FALSE(ReplayViewer::unviewable(replay, "race.rlr"));
  EXPECT_FALSE(ReplayViewer::unviewable(Replay{}, "one.rlr"));
}

// A race with opponents under race control, as the game plays it: the player on pole goes
// before the lights (a jump start), the autopilot drives it from lights out, the opponents at
// amateur, each a little apart; the window runs on for a second after race control is Done.
struct PlayedRace {
  Replay replay;
  RaceClassification classification;
};
PlayedRace playedRace() {
  SessionField field;
  field.opponents = 3;
  field.difficulty = Difficulty::Amateur;
  field.ai = opponentAis(field.difficulty, field.opponents);
  field.names = opponentNames(field.opponents);
  field.player_slot = 0;
  RaceControlSettings rules;
  rules.laps = 1;
  rules.seed = 7;
  rules.cooldown_s = 2;
  field.race = rules;
  GameSession session(shortLoop(), test::shippedR8(), VehicleModel::Sim, field, "Me");
  DriverInput flat_out;
  flat_out.throttle = 1;
  while (!session.race()->mayDrive()) session.tick(&flat_out);
  for (int t = 0; t < 240 * 120 && !session.raceDone(); ++t) session.tick(nullptr);
  EXPECT_TRUE(session.raceDone());
  const RaceClassification at_done = session.race()->classification();
  for (int t = 0; t < 240; ++t) session.tick(nullptr);
  return {sessionReplay(session, SessionSource{"short", 0, "audi_r8", "", "sim", 0}), at_done};
}

TEST(SessionReplay, ARaceWithOpponentsIsSavedAndReSimulatesBitExactlyThroughTheFile) {
  const PlayedRace played = playedRace();
  const Replay& recorded = played.replay;
  EXPECT_EQ(recorded.cars, 4);
  EXPECT_EQ(recorded.player, 0);
  EXPECT_EQ(recorded.ending, ReplayEnding::RaceOver);
  ASSERT_TRUE(recorded.race_control);
  EXPECT_EQ(recorded.race_control->cooldown_s, 2.0);
  EXPECT_EQ(recorded.names, (std::vector<std::string>{"Me", fieldName(0), fieldName(1), fieldName(2)}));
  EXPECT_EQ(recorded.driven_by_person, (std::vector<bool>{true, false, false, false}));
  ASSERT_EQ(recorded.car_ai.size(), 4u);
  EXPECT_EQ(recorded.car_ai[0], ReplayAi{});  // The player's car keeps the default AI.
  EXPECT_EQ(recorded.car_ai[2], (ReplayAi{Difficulty::Amateur, opponentAi(Difficulty::Amateur, 1).grip_margin}));
  EXPECT_EQ(played.classification.jump_starts, 1);

  const Result<Replay> back = decodeReplay(encodeReplay(recorded), "race.rlr");
  ASSERT_TRUE(back.ok()) << back.error().message();
  const Replay& replay = back.value();
  const RaceResult r = runRace(shortLoop(), test::shippedR8(), replayedRaceOptions(replay, VehicleModel::Sim));
  EXPECT_FALSE(headerMismatch(replay, r, "race.rlr"));
  EXPECT_EQ(r.state_hash, recorded.state_hash);
  ASSERT_EQ(r.cars.size(), 4u);
  for (std::size_t i = 0; i < r.cars.size(); ++i) {
    ASSERT_EQ(r.cars[i].laps.size(), recorded.lap_times_s[i].size()) << i;
    for (std::size_t k = 0; k < r.cars[i].laps.size(); ++k) EXPECT_EQ(r.cars[i].laps[k].time_s, recorded.lap_times_s[i][k]);
  }
  // The same result: the order, the names, the times and the jump start's penalty.
  ASSERT_TRUE(r.race);
  EXPECT_TRUE(r.race->finished);
  EXPECT_EQ(r.race->jump_starts, 1);
  ASSERT_EQ(r.race->cars.size(), played.classification.cars.size());
  for (std::size_t p = 0; p < r.race->cars.size(); ++p) {
    EXPECT_EQ(r.race->cars[p].name, played.classification.cars[p].name) << "P" << p + 1;
    EXPECT_EQ(r.race->cars[p].time_s, played.classification.cars[p].time_s) << "P" << p + 1;
    EXPECT_EQ(r.race->cars[p].penalty_s, played.classification.cars[p].penalty_s) << "P" << p + 1;
  }

  // The viewer plays the whole field to the same state, race control and all.
  const ReplayScene scene = sceneOf(replay);
  ReplayViewer viewer(scene);
  viewer.seekS(viewer.durationS());
  EXPECT_EQ(viewer.session().cars(), 4u);
  EXPECT_EQ(viewer.session().playerIndex(), 0u);
  EXPECT_EQ(viewer.session().stateHash(), recorded.state_hash);
  ASSERT_NE(viewer.session().race(), nullptr);
  EXPECT_EQ(viewer.session().race()->phase(), RacePhase::Done);
  EXPECT_EQ(viewer.session().race()->jumpStarts(), 1);
  EXPECT_EQ(viewer.session().carName(0), "Me");
}

TEST(SessionReplay, ARaceReplayWithoutRaceControlsRulesIsAnotherRace) {
  // What format 3 could hold of the same race: lap 1 would be timed from the grid, not from
  // lights out, and nothing would judge the start or end the race.
  Replay replay = playedRace().replay;
  replay.race_control.reset();
  const RaceResult r = runRace(shortLoop(), test::shippedR8(), replayedRaceOptions(replay, VehicleModel::Sim));
  const bool same_laps = !r.cars[0].laps.empty() && !replay.lap_times_s[0].empty() &&
                         r.cars[0].laps[0].time_s == replay.lap_times_s[0][0];
  EXPECT_TRUE(headerMismatch(replay, r, "race.rlr") || !same_laps);
}

TEST(SessionReplay, ARaceReplayWhoseHeaderWasEditedIsRefused) {
  const Replay recorded = playedRace().replay;
  // More laps than were raced: written again with a good checksum, as a hostile user would.
  Replay more = recorded;
  more.laps = 2;
  const Result<Replay> more_back = decodeReplay(encodeReplay(more), "laps.rlr");
  ASSERT_TRUE(more_back.ok()) << more_back.error().message();
  const RaceResult r = runRace(shortLoop(), test::shippedR8(), replayedRaceOptions(more_back.value(), VehicleModel::Sim));
  const std::optional<Error> laps = headerMismatch(more_back.value(), r, "laps.rlr");
  ASSERT_TRUE(laps);
  EXPECT_EQ(laps->key, "laps");
  // Fewer cars than the field had: its names (and inputs) say otherwise.
  Replay fewer = recorded;
  fewer.cars = 3;
  const Result<Replay> fewer_back = decodeReplay(encodeReplay(fewer), "cars.rlr");
  ASSERT_FALSE(fewer_back.ok());
  EXPECT_EQ(fewer_back.error().key, "names");
}

// The main menu's Replays list says what each file holds as a player reads it: the track by its
// name, who drove, what, how long and the best lap; no file names or ids.
TEST(ReplayList, SaysTheTrackWhoDroveWhatAndForHowLong) {
  const Replay race = playedRace().replay;
  ASSERT_FALSE(race.lap_times_s[0].empty());
  const double best = *std::min_element(race.lap_times_s[0].begin(), race.lap_times_s[0].end());
  const double length_s = static_cast<double>(race.ticks()) / 240;
  char text[96];
  std::snprintf(text, sizeof text, "short - Me - race, 4 cars, 1 lap - %d:%04.1f, best %d:%05.2f",
                static_cast<int>(length_s / 60), length_s - 60 * static_cast<int>(length_s / 60),
                static_cast<int>(best / 60), best - 60 * static_cast<int>(best / 60));
  EXPECT_EQ(replaySummary(race), text);
  Replay alone = recordedSession(8);
  alone.track = "/some/where/short_loop.toml";  // No longer there: by its file's name.
  EXPECT_EQ(replaySummary(alone), "short_loop - alone - 0:08.0, stopped");
  // A session started with no --track records none: the default track, by its name (played
  // under Xvfb, the list read ": race, 6 cars ...", then "greeble_city: ...").
  alone.track = "";
  EXPECT_EQ(replaySummary(alone), "Greeble City - alone - 0:08.0, stopped");
  alone.track = "proving_ground";
  EXPECT_EQ(replaySummary(alone), "Proving Ground - alone - 0:08.0, stopped");
}

// When it was recorded, from the name the results screen's "Save replay" gives the file.
TEST(ReplayList, ReadsTheDateFromTheFilesName) {
  EXPECT_EQ(replayDateLabel("/x/replays/session-2026-12-21T09-12-33Z.rlr"), "21 Dec 2026 09:12 UTC");
  EXPECT_EQ(replayDateLabel("session-2027-01-02T23-05-00Z.rlr"), "2 Jan 2027 23:05 UTC");
  EXPECT_EQ(replayDateLabel("my_race.rlr"), "");
  EXPECT_EQ(replayDateLabel("session-2026-13-21T09-12-33Z.rlr"), "");
}

TEST(SessionReplay, AHeadlessRaceUnderRaceControlRoundTripsThroughTheFile) {
  // As `drive --standing-start --record` saves it: every car the AI's, at novice, one apart.
  RaceOptions race;
  race.cars = 4;
  race.laps = 1;
  race.rolling_start = false;
  race.ai = aiSettingsFor(Difficulty::Novice);
  RaceControlSettings rules;
  rules.seed = 3;
  race.race_control = rules;
  Replay replay;
  replay.cars = race.cars;
  replay.laps = race.laps;
  replay.rolling_start = false;
  replay.race_control = rules;
  replay.names = fieldNames(race.cars);
  replay.field_ai = ReplayAi{Difficulty::Novice, race.ai.grip_margin};
  race.on_inputs = [&replay](std::int64_t, const std::vector<DriverInput>& in) {
    replay.inputs.insert(replay.inputs.end(), in.begin(), in.end());
  };
  const RaceResult recorded = runRace(shortLoop(), test::shippedR8(), race);
  ASSERT_TRUE(recorded.race && recorded.race->finished);
  replay.state_hash = recorded.state_hash;
  for (const CarRaceResult& c : recorded.cars) {
    std::vector<double>& times = replay.lap_times_s.emplace_back();
    for (const LapRecord& lap : c.laps) times.push_back(lap.time_s);
  }
  const Result<Replay> back = decodeReplay(encodeReplay(replay), "drive.rlr");
  ASSERT_TRUE(back.ok()) << back.error().message();
  const RaceResult again = runRace(shortLoop(), test::shippedR8(), replayedRaceOptions(back.value(), VehicleModel::Sim));
  EXPECT_FALSE(headerMismatch(back.value(), again, "drive.rlr"));
  EXPECT_EQ(again.state_hash, recorded.state_hash);
  ASSERT_TRUE(again.race);
  EXPECT_EQ(again.race->lights_out_s, recorded.race->lights_out_s);
  ASSERT_EQ(again.race->cars.size(), recorded.race->cars.size());
  for (std::size_t p = 0; p < again.race->cars.size(); ++p) {
    EXPECT_EQ(again.race->cars[p].car, recorded.race->cars[p].car);
    EXPECT_EQ(again.race->cars[p].time_s, recorded.race->cars[p].time_s);
  }
}

}  // namespace
}  // namespace redline

namespace redline {
namespace {

// A player who quits mid-race is a DNF in the game (GameSession::retirePlayer); the replay must
// say so as data, or `redline replay` re-simulates the player "running" to the end of the
// inputs. `run_on_s`: how long the game goes on after the player quit (0: it stopped at once).
void expectAQuitterIsRetiredInTheReplay(double run_on_s) {
  SessionField field;
  field.opponents = 2;
  field.difficulty = Difficulty::Amateur;
  field.ai = opponentAis(field.difficulty, field.opponents);
  field.names = opponentNames(field.opponents);
  RaceControlSettings rules;
  rules.laps = 3;
  rules.seed = 11;
  field.race = rules;
  GameSession session(shortLoop(), test::shippedR8(), VehicleModel::Sim, field, "Me");
  while (!session.race()->mayDrive()) session.tick(nullptr);
  for (int t = 0; t < 240 * 8; ++t) session.tick(nullptr);
  const std::size_t me = session.playerIndex();
  const std::int64_t quit_at = session.ticks();
  session.retirePlayer();
  ASSERT_EQ(session.race()->standing(static_cast<int>(me)).status, CarRaceStatus::Retired);
  for (int t = 0; t < static_cast<int>(run_on_s * 240); ++t) session.tick(nullptr);
  const Replay recorded = sessionReplay(session, SessionSource{"short", 0, "audi_r8", "", "sim", 0});
  EXPECT_EQ(recorded.ending, ReplayEnding::Stopped);
  ASSERT_EQ(recorded.retire_tick.size(), 3u);
  EXPECT_EQ(recorded.retire_tick[me], quit_at);
  for (std::size_t i = 0; i < 3; ++i) {
    if (i != me) {
      EXPECT_EQ(recorded.retire_tick[i], -1) << i;
    }
  }

  const Result<Replay> back = decodeReplay(encodeReplay(recorded), "quit.rlr");
  ASSERT_TRUE(back.ok()) << back.error().message();
  EXPECT_EQ(back.value().retire_tick, recorded.retire_tick);
  const RaceResult r = runRace(shortLoop(), test::shippedR8(), replayedRaceOptions(back.value(), VehicleModel::Sim));
  EXPECT_FALSE(headerMismatch(back.value(), r, "quit.rlr"));
  EXPECT_EQ(r.state_hash, recorded.state_hash);
  ASSERT_TRUE(r.race);
  const RaceClassification game = session.race()->classification();
  ASSERT_EQ(r.race->cars.size(), game.cars.size());
  for (std::size_t p = 0; p < game.cars.size(); ++p) {
    EXPECT_EQ(r.race->cars[p].name, game.cars[p].name) << "P" << p + 1;
    EXPECT_EQ(r.race->cars[p].status, game.cars[p].status) << "P" << p + 1;
  }
  const auto mine = std::find_if(r.race->cars.begin(), r.race->cars.end(), [](const ClassifiedCar& c) { return c.name == "Me"; });
  ASSERT_NE(mine, r.race->cars.end());
  EXPECT_EQ(mine->status, CarRaceStatus::Retired);

  // The viewer's field, played to the end, has the player out too.
  const ReplayScene scene = sceneOf(back.value());
  ReplayViewer viewer(scene);
  viewer.seekS(viewer.durationS());
  EXPECT_EQ(viewer.session().race()->standing(static_cast<int>(me)).status, CarRaceStatus::Retired);
}

TEST(SessionReplay, APlayerWhoQuitsMidRaceIsRetiredInTheReplayAsInTheGame) {
  expectAQuitterIsRetiredInTheReplay(0);
}

TEST(SessionReplay, APlayerWhoQuitsIsRetiredWhereTheyQuitWhileTheRaceRunsOn) {
  expectAQuitterIsRetiredInTheReplay(2);
}

}  // namespace
}  // namespace redline
