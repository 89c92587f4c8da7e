#include "input/falcon/sim_falcon_rig.h"

#include <cmath>

namespace redline::falcon {

SimFalconSettings SimFalconRig::loaded() {
  SimFalconSettings s;
  s.firmware_loaded = true;  // There is no image to load into a simulation: it starts with one.
  return s;
}

SimFalconRig::SimFalconRig(FalconDriverSettings driver)
    : sim_(loaded()), driver_(std::make_unique<SimFalconPort>(sim_), driver) {}

void SimFalconRig::run(double dt_s) {
  t_s_ += dt_s;
  // Whole device cycles to the time reached: 1000 per second whatever dt is.
  const auto due = static_cast<long>(std::floor(t_s_ * 1000 + 1e-9));
  for (; cycles_ < due; ++cycles_) {
    sim_.setHand(homingHandPath(static_cast<double>(cycles_) / 1000));
    if (!driver_.cycle()) return;
  }
}

void SimFalconRig::start() {
  sim_.holdHandOnHomingPath();
  driver_.start();
}

Vec3 SimFalconRig::motorForce() const {
  const Vec3 f = sim_.motorForce();
  return {f.x, f.y, -f.z};
}

}  // namespace redline::falcon
