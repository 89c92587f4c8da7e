#include "sim/scenarios/proving_ground_rig.h"

#include "sim/world/proving_ground.h"

namespace redline {

ProvingGroundRig::ProvingGroundRig(const CarSettings& car, const ScenarioOptions& options,
                                   const Pose& pose)
    : sim_(options.tick_hz) {
  addProvingGround(sim_.world(), options.surface);
  sim_.addVehicle(options.model, car, pose);
}

void ProvingGroundRig::settle(double seconds) {
  const std::int64_t ticks = sim_.clock().ticksIn(seconds);
  DriverInput hold;
  hold.brake = 1.0f;
  for (std::int64_t i = 0; i < ticks; ++i) sim_.step(hold);
  start_s_ = sim_.clock().seconds();
}

}  // namespace redline
