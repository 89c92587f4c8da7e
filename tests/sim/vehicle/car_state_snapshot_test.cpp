// A car's state saved and restored (sim/vehicle/car_state_snapshot.h): restored, then stepped
// with the same inputs, it reaches the hash it would have reached had it never been saved, in
// the same world or in a fresh one (the window client's prediction re-simulates that way).

#include "sim/vehicle/car_state_snapshot.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/state_hash.h"
#include "sim/simulation.h"
#include "sim/track/track.h"
#include "sim/world/proving_ground.h"
#include "test_car.h"
#include "test_track.h"

namespace redline {
namespace {

// Throttle, a lift, braking and a weave: the wheels slip, the gearbox shifts, the springs work.
DriverInput scripted(int t) {
  const double s = t / 240.0;
  DriverInput in;
  in.throttle = s < 5 ? 1.0f : (s < 6 ? 0.0f : 0.7f);
  in.brake = s >= 5 && s < 6 ? 0.8f : 0.0f;
  in.steer = static_cast<float>(0.25 * std::sin(1.7 * s));
  return in;
}

std::unique_ptr<Simulation> fieldOnTheLoop(int cars) {
  auto sim = std::make_unique<Simulation>();
  addTrackToWorld(sim->world(), test::shortLoop());
  for (int i = 0; i < cars; ++i) {
    sim->addVehicle(VehicleModel::Sim, test::shippedR8(), test::shortLoop().gridPose(i));
  }
  return sim;
}

void stepAll(Simulation& sim, int from_tick, int ticks) {
  std::vector<DriverInput> inputs(static_cast<std::size_t>(sim.vehicleCount()));
  for (int t = from_tick; t < from_tick + ticks; ++t) {
    for (DriverInput& in : inputs) in = scripted(t);
    sim.step(inputs);
  }
}

// Car 0's own state hash (the simulation's adds its tick count, which a restored car does not set).
std::uint64_t carHash(const Simulation& sim) {
  StateHash h;
  sim.vehicle(0).hash(h);
  return h.value();
}

constexpr int kSaveAt = 240 * 4;  // Mid-acceleration, in a gear above 1st.
constexpr int kOnward = 240 * 4;  // Through the lift, the braking and back on the throttle.

}  // namespace

TEST(CarStateSnapshot, RestoredAndSteppedGivesTheHashOfNeverSaved) {
  const std::unique_ptr<Simulation> never = fieldOnTheLoop(1);
  stepAll(*never, 0, kSaveAt + kOnward);

  const std::unique_ptr<Simulation> sim = fieldOnTheLoop(1);
  stepAll(*sim, 0, kSaveAt);
  const std::uint64_t at_save = carHash(*sim);
  const std::optional<CarStateSnapshot> saved = saveCarState(sim->vehicle(0));
  ASSERT_TRUE(saved.has_value());
  stepAll(*sim, kSaveAt, kOnward);
  EXPECT_EQ(carHash(*sim), carHash(*never));
  // Back to the saved state: the very hash it had then, and onward to the same end.
  ASSERT_TRUE(restoreCarState(sim->vehicle(0), *saved));
  EXPECT_EQ(carHash(*sim), at_save);
  stepAll(*sim, kSaveAt, kOnward);
  EXPECT_EQ(carHash(*sim), carHash(*never));
}

TEST(CarStateSnapshot, RestoredIntoAFreshWorldGivesTheSameHash) {
  const std::unique_ptr<Simulation> never = fieldOnTheLoop(1);
  stepAll(*never, 0, kSaveAt);
  const std::optional<CarStateSnapshot> saved = saveCarState(never->vehicle(0));
  ASSERT_TRUE(saved.has_value());
  stepAll(*never, kSaveAt, kOnward);

  const std::unique_ptr<Simulation> fresh = fieldOnTheLoop(1);  // Its car at rest on the grid.
  ASSERT_TRUE(restoreCarState(fresh->vehicle(0), *saved));
  stepAll(*fresh, kSaveAt, kOnward);
  EXPECT_EQ(carHash(*fresh), carHash(*never));
}

TEST(CarStateSnapshot, OneCarOfTwoRestoredLeavesTheOtherAlone) {
  const std::unique_ptr<Simulation> never = fieldOnTheLoop(2);
  stepAll(*never, 0, kSaveAt + kOnward);
  const std::unique_ptr<Simulation> sim = fieldOnTheLoop(2);
  stepAll(*sim, 0, kSaveAt);
  const std::optional<CarStateSnapshot> saved = saveCarState(sim->vehicle(1));
  ASSERT_TRUE(saved.has_value());
  stepAll(*sim, kSaveAt, kOnward);
  const VehicleState other_before = sim->vehicle(0).state();
  ASSERT_TRUE(restoreCarState(sim->vehicle(1), *saved));
  EXPECT_EQ(sim->vehicle(0).state().position.y, other_before.position.y);
  EXPECT_NE(sim->vehicle(1).state().position.y, never->vehicle(1).state().position.y);  // It went back.
  EXPECT_EQ(sim->vehicle(1).state().position.y, saved->sim->state.position.y);
}

TEST(CarStateSnapshot, ADifferentStateRestoredGivesADifferentHash) {
  const std::unique_ptr<Simulation> never = fieldOnTheLoop(1);
  stepAll(*never, 0, kSaveAt + kOnward);
  const std::unique_ptr<Simulation> sim = fieldOnTheLoop(1);
  stepAll(*sim, 0, kSaveAt);
  std::optional<CarStateSnapshot> saved = saveCarState(sim->vehicle(0));
  ASSERT_TRUE(saved.has_value());
  saved->sim->spin[2].omega_radps += 1.0;  // One rear wheel spinning 1 rad/s faster.
  ASSERT_TRUE(restoreCarState(sim->vehicle(0), *saved));
  stepAll(*sim, kSaveAt, kOnward);
  EXPECT_NE(carHash(*sim), carHash(*never));
}

TEST(CarStateSnapshot, ABodyFromAPoseReadsBackThatPose) {
  const std::unique_ptr<Simulation> sim = fieldOnTheLoop(1);
  stepAll(*sim, 0, 240);
  std::optional<CarStateSnapshot> s = saveCarState(sim->vehicle(0));
  ASSERT_TRUE(s.has_value());
  const double half = 0.3;  // A 0.6 rad heading about the z axis.
  s->body = bodyAt({10, 20, 1}, {0, 0, std::sin(half), std::cos(half)}, {1, 2, 0}, {0, 0, 0.5});
  ASSERT_TRUE(restoreCarState(sim->vehicle(0), *s));
  const CarStateSnapshot back = *saveCarState(sim->vehicle(0));
  EXPECT_NEAR(back.body.position.x, 10, 1e-5);
  EXPECT_NEAR(back.body.position.y, 20, 1e-5);
  EXPECT_NEAR(back.body.basis[0], std::cos(0.6), 1e-6);  // Row 0, column 0 of a z rotation.
  EXPECT_NEAR(back.body.velocity_mps.y, 2, 1e-6);
  EXPECT_NEAR(back.body.angular_velocity_radps.z, 0.5, 1e-6);
}

TEST(CarStateSnapshot, TheClassicModelSaysItCannot) {
  Simulation sim;
  addProvingGround(sim.world());
  sim.addVehicle(VehicleModel::Classic, test::shippedR8(), Pose{});
  EXPECT_FALSE(saveCarState(sim.vehicle(0)).has_value());
  CarStateSnapshot any;
  EXPECT_FALSE(restoreCarState(sim.vehicle(0), any));
}

}  // namespace redline
