#include "sim/simulation.h"

#include <btBulletDynamicsCommon.h>

#include <cassert>

#include "core/state_hash.h"
#include "sim/vehicle/vehicle_factory.h"
#include "sim/world/body_contacts.h"

namespace redline {

Simulation::Simulation(int tick_hz) : clock_(tick_hz), world_(std::make_unique<PhysicsWorld>()) {
  assert(tick_hz >= 240 && "Redline's tick is at least 240 Hz (docs/design.md, 'Layers and the loop')");
}

// Vehicles remove themselves from the world, so they go before it.
Simulation::~Simulation() { vehicles_.clear(); }

int Simulation::addVehicle(VehicleModel model, const CarSettings& settings, const Pose& pose) {
  vehicles_.push_back(makeVehicle(model, *world_, settings, pose));
  queued_.emplace_back();
  return static_cast<int>(vehicles_.size()) - 1;
}

void Simulation::queueSettings(int car, const CarSettings& settings) {
  queued_[static_cast<std::size_t>(car)] = settings;
}

void Simulation::step(std::span<const DriverInput> inputs, TickPhaseTimer* phases) {
  assert(inputs.size() == vehicles_.size() && "step() needs one DriverInput per car");
  const double dt = clock_.dt();
  if (phases) phases->enter(TickPhase::Vehicles);
  for (std::size_t i = 0; i < vehicles_.size(); ++i) {
    if (queued_[i]) {
      vehicles_[i]->setSettings(*queued_[i]);
      queued_[i].reset();
    }
    vehicles_[i]->beforeStep(inputs[i], dt);
  }
  if (phases) phases->enter(TickPhase::Bullet);
  world_->step(dt);
  if (phases) phases->enter(TickPhase::Vehicles);
  for (auto& vehicle : vehicles_) vehicle->afterStep(dt);
  // Each body's contacts as the step left them (read only: body_contacts.h).
  btDispatcher& dispatcher = *world_->dynamics().getDispatcher();
  for (auto& vehicle : vehicles_) vehicle->setBodyContact(bodyContactOf(dispatcher, vehicle->chassisBody(), dt));
  clock_.advance();
}

std::uint64_t Simulation::stateHash() const {
  StateHash h;
  h.add(clock_.count());
  for (const auto& vehicle : vehicles_) vehicle->hash(h);
  return h.value();
}

}  // namespace redline
