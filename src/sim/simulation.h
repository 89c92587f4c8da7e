#pragma once
// The simulation: a physics world, the cars in it, and the fixed tick. Each step() takes one
// DriverInput per car, applies queued settings changes, and advances exactly one tick.
// Nothing here reads a clock, a device or a file.

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "core/fixed_tick.h"
#include "sim/driver_input.h"
#include "sim/tick_phase_timer.h"
#include "sim/vehicle/vehicle.h"
#include "sim/vehicle/vehicle_model.h"
#include "sim/world/physics_world.h"

namespace redline {

/// Default tick rate (Hz). The tire and driveline may substep inside a tick.
inline constexpr int kDefaultTickHz = 240;

class Simulation {
 public:
  explicit Simulation(int tick_hz = kDefaultTickHz);
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  [[nodiscard]] PhysicsWorld& world() { return *world_; }

  /// Adds a car; returns its index.
  int addVehicle(VehicleModel model, const CarSettings& settings, const Pose& pose);

  /// One tick; `inputs` holds one entry per car, in index order. `phases`, where set, hears
  /// when the cars' models run and when Bullet's step does.
  void step(std::span<const DriverInput> inputs, TickPhaseTimer* phases = nullptr);
  /// One tick of a one-car simulation.
  void step(const DriverInput& input) { step(std::span<const DriverInput>(&input, 1)); }

  /// Settings reach the car at the start of the next tick (the tuning panel's path).
  void queueSettings(int car, const CarSettings& settings);

  [[nodiscard]] int vehicleCount() const { return static_cast<int>(vehicles_.size()); }
  [[nodiscard]] Vehicle& vehicle(int car) { return *vehicles_[static_cast<std::size_t>(car)]; }
  [[nodiscard]] const Vehicle& vehicle(int car) const {
    return *vehicles_[static_cast<std::size_t>(car)];
  }
  [[nodiscard]] const FixedTick& clock() const { return clock_; }

  /// 64-bit hash of the tick count and every car's full state.
  [[nodiscard]] std::uint64_t stateHash() const;

 private:
  FixedTick clock_;
  std::unique_ptr<PhysicsWorld> world_;
  std::vector<std::unique_ptr<Vehicle>> vehicles_;
  std::vector<std::optional<CarSettings>> queued_;
};

}  // namespace redline
