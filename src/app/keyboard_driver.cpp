#include "app/keyboard_driver.h"

#include <algorithm>

namespace redline {

namespace {

constexpr double kSteerInS = 0.35;    // Centre to full lock (s).
constexpr double kSteerOutS = 0.2;    // Full lock back to the centre (s).
constexpr double kPedalS = 0.15;      // Pedal off to fully pressed (s).

/// Moves `value` towards `target` by at most `rate`·dt.
double approach(double value, double target, double rate, double dt) {
  const double step = rate * dt;
  return value < target ? std::min(value + step, target) : std::max(value - step, target);
}

}  // namespace

DriverInput KeyboardDriver::tick(const Uint8* keys, double dt) {
  const bool left = keys[SDL_SCANCODE_LEFT] || keys[SDL_SCANCODE_A];
  const bool right = keys[SDL_SCANCODE_RIGHT] || keys[SDL_SCANCODE_D];
  const bool up = keys[SDL_SCANCODE_UP] || keys[SDL_SCANCODE_W];
  const bool down = keys[SDL_SCANCODE_DOWN] || keys[SDL_SCANCODE_S];
  const double target = (right ? 1.0 : 0.0) - (left ? 1.0 : 0.0);
  // Towards the centre (or across it) the hands are quicker than away from it.
  const bool returning = target == 0 || target * steer_ < 0;
  steer_ = approach(steer_, target, 1.0 / (returning ? kSteerOutS : kSteerInS), dt);
  throttle_ = approach(throttle_, up ? 1.0 : 0.0, 1.0 / kPedalS, dt);
  brake_ = approach(brake_, down ? 1.0 : 0.0, 1.0 / kPedalS, dt);
  DriverInput in;
  in.steer = static_cast<float>(steer_);
  in.throttle = static_cast<float>(throttle_);
  in.brake = static_cast<float>(brake_);
  in.handbrake = keys[SDL_SCANCODE_SPACE] != 0;
  in.gear = gear_;
  gear_ = GearRequest::None;
  return in;
}

}  // namespace redline
