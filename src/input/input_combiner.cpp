#include "input/input_combiner.h"

#include <cmath>

namespace redline {
namespace {

float furthest(float current, float candidate) {
  return std::abs(candidate) > std::abs(current) ? candidate : current;
}

}  // namespace

DriverInput combineInputs(std::span<const DriverInput> devices) {
  DriverInput out;
  for (const DriverInput& raw : devices) {
    const DriverInput d = sanitized(raw);
    out.steer = furthest(out.steer, d.steer);
    out.throttle = furthest(out.throttle, d.throttle);
    out.brake = furthest(out.brake, d.brake);
    out.clutch = furthest(out.clutch, d.clutch);
    out.handbrake = out.handbrake || d.handbrake;
    if (out.gear == GearRequest::None) out.gear = d.gear;
  }
  return out;
}

}  // namespace redline
