// The physics pinned. The other determinism tests run something twice and compare the two runs,
// which every change to the physics passes. These compare each canonical run's final 64-bit
// state hash (Simulation::stateHash: the tick count, and every car's chassis body, wheels,
// gearbox, driveline and assists) with a number written here, as Box2D's determinism test
// pins its own: the proving-ground scenarios of `redline test` and the races of `redline drive`,
// on both vehicle models, with the shipped Audi R8.
//
// The numbers are the same in every build the project makes (RelWithDebInfo, and Debug with
// ASan + UBSan): -ffp-contract=off and no -ffast-math or -march=native (CMakeLists.txt) keep
// the compiler from changing the arithmetic, and nothing in the sim reads a clock or a random
// source it was not given.
//
// UPDATING THEM. A change that moves the physics (a tire, the engine, the gearbox, the AI, the
// track builder, the car file, Bullet, a compiler flag) changes some of these. Then:
//   1. check that the change is meant: `redline test all` and the scenario, race and vehicle
//      tests still hold their bands;
//   2. run build/tests/sim_golden_tests; each failure prints the new hash ("which is
//      0x...") beside the pinned one; copy the new ones here;
//   3. commit them in the same commit as the change, and say in its message why the physics
//      changed and which of these moved.
// A hash that moves in a commit that did not mean to change the physics is a bug to find, not a
// number to update. A hash that differs between two builds of the same commit is a determinism
// bug (docs/design.md, "Determinism").

#include <gtest/gtest.h>

#include <cinttypes>
#include <cstdint>
#include <cstdio>
#include <string>

#include "assets/track_builder.h"
#include "assets/track_spec.h"
#include "sim/race/race.h"
#include "sim/scenarios/accel.h"
#include "sim/scenarios/brake.h"
#include "sim/scenarios/in_gear.h"
#include "sim/scenarios/skidpad.h"
#include "test_car.h"

namespace redline {
namespace {

// `redline drive`'s default track.
const Track& greebleCity() {
  static const Track track =
      buildTrack(loadTrackSpec(std::string(REDLINE_DATA_DIR) + "/tracks/greeble_city.toml").value()).value();
  return track;
}

std::string hex(std::uint64_t hash) {
  char text[19];
  std::snprintf(text, sizeof text, "0x%016" PRIx64, hash);
  return text;
}

constexpr ScenarioOptions kSim{.model = VehicleModel::Sim};
constexpr ScenarioOptions kClassic{.model = VehicleModel::Classic};

RaceOptions race(VehicleModel model, int cars) {
  RaceOptions options;  // `redline drive`'s: a rolling start, the AI driving every car.
  options.model = model;
  options.laps = 1;
  options.cars = cars;
  return options;
}

}  // namespace

// `redline test accel|brake|skidpad [--model classic] --json`'s state_hash.
TEST(GoldenHash, AccelSim) { EXPECT_EQ(hex(runAccel(test::shippedR8(), kSim).state_hash), "0xe9b21625fd5bbb4a"); }
TEST(GoldenHash, AccelClassic) {
  EXPECT_EQ(hex(runAccel(test::shippedR8(), kClassic).state_hash), "0xd93e90ed9dbff951");
}
TEST(GoldenHash, BrakeSim) { EXPECT_EQ(hex(runBrake(test::shippedR8(), kSim).state_hash), "0x9e6d74965f10a619"); }
TEST(GoldenHash, BrakeClassic) {
  EXPECT_EQ(hex(runBrake(test::shippedR8(), kClassic).state_hash), "0xf8e49aaf2e3050b9");
}
TEST(GoldenHash, SkidpadSim) {
  EXPECT_EQ(hex(runSkidpad(test::shippedR8(), kSim).state_hash), "0x43b46a118128be2c");
}
TEST(GoldenHash, SkidpadClassic) {
  EXPECT_EQ(hex(runSkidpad(test::shippedR8(), kClassic).state_hash), "0xf4a755b7de520cb1");
}
// `redline test ingear [--model classic] --json`'s state_hash: both in-gear runs.
TEST(GoldenHash, InGearSim) {
  EXPECT_EQ(hex(runInGearTests(test::shippedR8(), kSim).state_hash), "0xe0861708d82c98f4");
}
TEST(GoldenHash, InGearClassic) {
  EXPECT_EQ(hex(runInGearTests(test::shippedR8(), kClassic).state_hash), "0x8740e9c5b44fea0a");
}

// `redline drive --laps 1 [--model classic] --json`'s state_hash, on Greeble City.
TEST(GoldenHash, OneLapRaceSim) {
  EXPECT_EQ(hex(runRace(greebleCity(), test::shippedR8(), race(VehicleModel::Sim, 1)).state_hash),
            "0x3aafdc836436c7f0");
}
TEST(GoldenHash, OneLapRaceClassic) {
  EXPECT_EQ(hex(runRace(greebleCity(), test::shippedR8(), race(VehicleModel::Classic, 1)).state_hash),
            "0xc4f7bd8b04b0837b");
}

// The first 30 s of `redline drive --laps 1 --cars 24 [--model classic]`: the rolling start,
// the pack merging onto one line, the first corners and passes, 24 cars x 7200 ticks. Cut
// short so that the sanitizer build runs it in seconds; the whole race is below.
TEST(GoldenHash, TwentyFourCarRaceFirst30sSim) {
  RaceOptions options = race(VehicleModel::Sim, 24);
  options.max_ticks = 30 * options.tick_hz;
  EXPECT_EQ(hex(runRace(greebleCity(), test::shippedR8(), options).state_hash), "0x79906551ee466d3a");
}
// The classic's two 24-car hashes moved with its wall-only tire colliders (issue 16, design.md
// "The classic's bowl rollovers"): in a pack some car's tire meets a wall. Every classic run
// without a wall contact (accel, brake, skidpad, in-gear, the one-lap race) kept its hash.
TEST(GoldenHash, TwentyFourCarRaceFirst30sClassic) {
  RaceOptions options = race(VehicleModel::Classic, 24);
  options.max_ticks = 30 * options.tick_hz;
  EXPECT_EQ(hex(runRace(greebleCity(), test::shippedR8(), options).state_hash), "0xab300a581222adde");
}

// The whole race, `redline drive --laps 1 --cars 24 [--model classic] --json`'s state_hash:
// 9 s of CPU each in the normal build, but about 90 s under ASan, which took 9 minutes on a
// loaded two-core machine against ctest's 10-minute timeout, so the sanitizer build leaves it
// to the 30 s above. (It gives these same numbers there; checked when they were pinned.)
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif

TEST(GoldenHash, TwentyFourCarRaceSim) {
  if (kSanitized) GTEST_SKIP() << "the whole 24-car race is left to the unsanitized build";
  EXPECT_EQ(hex(runRace(greebleCity(), test::shippedR8(), race(VehicleModel::Sim, 24)).state_hash),
            "0xc109d80d56fd330e");
}
TEST(GoldenHash, TwentyFourCarRaceClassic) {
  if (kSanitized) GTEST_SKIP() << "the whole 24-car race is left to the unsanitized build";
  EXPECT_EQ(hex(runRace(greebleCity(), test::shippedR8(), race(VehicleModel::Classic, 24)).state_hash),
            "0x01ebc650c07f62e9");
}

}  // namespace redline
