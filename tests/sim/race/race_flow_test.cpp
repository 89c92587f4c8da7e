// The race flow with the real AI and physics: a standing start under the lights on the short
// test loop, the field held on the brake until lights out, and every car classified at the end.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <utility>

#include "assets/track_builder.h"
#include "assets/track_spec.h"
#include "sim/ai/difficulty.h"
#include "sim/race/race.h"
#include "test_car.h"
#include "test_track.h"

namespace redline {
namespace {

RaceOptions standingStart(int cars, int laps) {
  RaceOptions o;
  o.cars = cars;
  o.laps = laps;
  o.rolling_start = false;
  RaceControlSettings rules;
  rules.seed = 3;
  o.race_control = rules;
  return o;
}

}  // namespace

TEST(RaceFlow, AShortAiRaceClassifiesEveryCar) {
  const RaceOptions options = standingStart(6, 2);
  const RaceResult r = runRace(test::shortLoop(), test::shippedR8(), options);
  ASSERT_TRUE(r.race);
  const RaceClassification& race = *r.race;
  EXPECT_TRUE(race.finished);
  EXPECT_FALSE(r.inputs_ran_out);
  // Held on the brake under the lights: nobody jumped the start.
  EXPECT_EQ(race.jump_starts, 0);
  ASSERT_TRUE(race.lights_out_s);
  EXPECT_GE(*race.lights_out_s, 2.0 + 4.0 + 0.2);
  EXPECT_LT(*race.lights_out_s, 2.0 + 4.0 + 3.0);
  ASSERT_EQ(race.cars.size(), 6u);
  std::vector<bool> seen(6, false);
  for (std::size_t p = 0; p < race.cars.size(); ++p) {
    const ClassifiedCar& c = race.cars[p];
    SCOPED_TRACE(c.name);
    EXPECT_EQ(c.position, static_cast<int>(p) + 1);
    EXPECT_EQ(c.status, CarRaceStatus::Finished);
    EXPECT_TRUE(c.classified);
    EXPECT_EQ(c.laps, 2);  // Nobody lapped in two laps of six cars.
    ASSERT_TRUE(c.time_s);
    ASSERT_TRUE(c.best_lap_s);
    ASSERT_TRUE(c.gap_s);
    seen[static_cast<std::size_t>(c.car)] = true;
    if (p > 0) {
      EXPECT_GE(*c.time_s, *race.cars[p - 1].time_s);
      EXPECT_NEAR(*c.gap_s, *c.time_s - *race.cars[0].time_s, 1e-9);
    }
    // The race time is its two laps from lights out, lap 1 timed from there too. Not to the
    // tick: TrackProgress times a crossing on the tick its nearest centre-line point becomes
    // the line's, half a point spacing (0.35 m here) before the line, about 0.012 s at the
    // speed the cars cross it; race control times it at the line.
    const CarRaceResult& laps = r.cars[static_cast<std::size_t>(c.car)];
    if (laps.laps.size() == 2 && laps.off_road_resets == 0) {
      EXPECT_NEAR(*c.time_s, laps.laps[0].time_s + laps.laps[1].time_s, 0.03);
    }
  }
  EXPECT_TRUE(std::all_of(seen.begin(), seen.end(), [](bool b) { return b; }));
  ASSERT_TRUE(race.fastest_lap);
  double best = 1e9;
  for (const ClassifiedCar& c : race.cars) best = std::min(best, *c.best_lap_s);
  EXPECT_EQ(race.fastest_lap->time_s, best);
}

// Under the lights the AI holds its car on the brake; at lights out it goes.
TEST(RaceFlow, TheFieldStandsStillUntilLightsOut) {
  RaceOptions options = standingStart(3, 1);
  const double lights_out_s = RaceControl::lightsOutAtS(*options.race_control, 0);
  double fastest_before_mps = 0, fastest_after_mps = 0;
  options.on_first_car = [&](double t_s, const VehicleState& s, bool) {
    double& fastest = t_s < lights_out_s ? fastest_before_mps : fastest_after_mps;
    fastest = std::max(fastest, groundSpeedMps(s));
  };
  const RaceResult r = runRace(test::shortLoop(), test::shippedR8(), options);
  ASSERT_TRUE(r.race);
  EXPECT_TRUE(r.race->finished);
  EXPECT_LT(fastest_before_mps, 0.1);  // Settling on its springs, no more.
  EXPECT_GT(fastest_after_mps, 20.0);
}

// Slow off the line after lights out: the car a person drives stays on the grid however long
// they wait (the lap they are on still counts), the AI's is put back on the road after 4 s.
TEST(RaceFlow, APersonsCarWaitingOnTheGridIsNotPutBack) {
  RaceOptions options = standingStart(2, 1);
  options.driven_by_person = {true, false};
  options.max_ticks = 240 * 20;  // Lights out by 9 s; 11 s or more standing after that.
  options.input_source = [](std::int64_t, std::vector<DriverInput>& inputs) {
    inputs.assign(2, DriverInput{});
    return true;
  };
  const RaceResult r = runRace(test::shortLoop(), test::shippedR8(), options);
  ASSERT_EQ(r.cars.size(), 2u);
  EXPECT_EQ(r.cars[0].resets, 0);
  EXPECT_GE(r.cars[1].resets, 1);
}

// Under the lights on Hill Circuit's sloped grid, a person who has not touched a pedal stands on
// the brakes (RaceControl::personOnGrid): left in neutral the car rolled back 2 km/h before the
// start and showed Wrong Way soon after it. Their throttle is still theirs: a jump start.
TEST(RaceFlow, APersonsCarStandsOnTheGridUntilTheThrottle) {
  static const Track hill =
      buildTrack(loadTrackSpec(std::string(REDLINE_DATA_DIR) + "/tracks/hill_circuit.toml").value()).value();
  auto run = [](float throttle) {
    RaceOptions options = standingStart(2, 1);
    options.driven_by_person = {true, false};
    options.max_ticks = 240 * 9;
    options.input_source = [throttle](std::int64_t, std::vector<DriverInput>& inputs) {
      inputs.assign(2, DriverInput{});
      inputs[0].throttle = throttle;
      return true;
    };
    auto seen = std::make_shared<std::vector<std::pair<double, Vec3>>>();
    options.on_first_car = [seen](double t_s, const VehicleState& s, bool) { seen->emplace_back(t_s, s.position); };
    const RaceResult r = runRace(hill, test::shippedR8(), options);
    double moved_m = 0;  // The farthest along the ground from where it stood, before lights out.
    const double out_s = r.race && r.race->lights_out_s ? *r.race->lights_out_s : 1e9;
    for (const auto& [t_s, at] : *seen) {
      const Vec3& from = seen->front().second;  // z is up: settling on the springs is not rolling.
      if (t_s <= out_s) moved_m = std::max(moved_m, std::hypot(at.x - from.x, at.y - from.y));
    }
    EXPECT_LT(out_s, 9.0) << "the lights went out within the run";
    return std::make_pair(moved_m, r.race ? r.race->cars[0].jump_start : false);
  };
  const auto [held_m, held_jump] = run(0.0f);
  EXPECT_LT(held_m, 0.10) << "the car rolled on the grid";
  EXPECT_FALSE(held_jump);
  const auto [driven_m, driven_jump] = run(0.3f);
  EXPECT_GT(driven_m, 1.0);
  EXPECT_TRUE(driven_jump);
}

// Difficulty scales the grip the AI plans with: a novice laps slower than a pro, with the same
// driver and no rubber-banding (one car, nobody to band to).
TEST(RaceFlow, ANoviceLapsSlowerThanAPro) {
  auto bestLap = [](Difficulty d) {
    RaceOptions o;
    o.laps = 2;
    o.ai = aiSettingsFor(d);
    const RaceResult r = runRace(test::shortLoop(), test::shippedR8(), o);
    EXPECT_TRUE(r.cars[0].finished) << difficultyName(d);
    EXPECT_EQ(r.cars[0].wall_hits, 0) << difficultyName(d);
    return r.cars[0].best_lap_s.value_or(0);
  };
  const double novice = bestLap(Difficulty::Novice), pro = bestLap(Difficulty::Pro);
  EXPECT_GT(novice, pro * 1.03);
}

TEST(Difficulty, ProIsTheDefaultDriverAndTheLevelsRiseInGrip) {
  const AiDriverSettings pro = aiSettingsFor(Difficulty::Pro), plain;
  EXPECT_EQ(pro.grip_margin, plain.grip_margin);
  EXPECT_EQ(pro.edge_margin_m, plain.edge_margin_m);
  EXPECT_EQ(pro.anticipation_s, plain.anticipation_s);
  EXPECT_LT(aiSettingsFor(Difficulty::Novice).grip_margin, aiSettingsFor(Difficulty::Amateur).grip_margin);
  EXPECT_LT(aiSettingsFor(Difficulty::Amateur).grip_margin, pro.grip_margin);
  EXPECT_LT(pro.grip_margin, aiSettingsFor(Difficulty::Alien).grip_margin);
  // Alien drives at the limit: all the grip the plan knows the tires give (car_limits.h), no more.
  EXPECT_LE(aiSettingsFor(Difficulty::Alien).grip_margin, 1.0);
  for (Difficulty d : {Difficulty::Novice, Difficulty::Amateur, Difficulty::Pro, Difficulty::Alien}) {
    EXPECT_EQ(difficultyFromName(difficultyName(d)), d);
  }
  EXPECT_FALSE(difficultyFromName("hard"));
  EXPECT_FALSE(difficultyFromName("Pro"));
}

}  // namespace redline
