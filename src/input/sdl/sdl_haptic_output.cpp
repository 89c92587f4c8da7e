#include "input/sdl/sdl_haptic_output.h"

#include <algorithm>
#include <cmath>

namespace redline {
namespace {

constexpr Sint16 kMaxLevel = 32767;
constexpr Uint16 kRumbleHalfPeriodMs = 15;  ///< ~33 Hz, in the band wheels render.
constexpr double kSpringCoefficient = 0.1;  ///< Of the device's maximum: felt, never fighting.

// SDL's constant effect in a cartesian direction along X: positive level pushes +X (right).
SDL_HapticEffect constantEffect(double level) {
  SDL_HapticEffect e{};
  e.type = SDL_HAPTIC_CONSTANT;
  e.constant.direction.type = SDL_HAPTIC_CARTESIAN;
  e.constant.direction.dir[0] = 1;
  e.constant.length = SDL_HAPTIC_INFINITY;
  e.constant.level = static_cast<Sint16>(std::lround(std::clamp(level, -1.0, 1.0) * kMaxLevel));
  return e;
}

// A centring spring on the wheel's axis: force ∝ offset from the centre, both ways.
SDL_HapticEffect springEffect() {
  SDL_HapticEffect e{};
  e.type = SDL_HAPTIC_SPRING;
  e.condition.length = SDL_HAPTIC_INFINITY;
  const auto coeff = static_cast<Sint16>(std::lround(kSpringCoefficient * kMaxLevel));
  e.condition.right_sat[0] = e.condition.left_sat[0] = 0xFFFF;
  e.condition.right_coeff[0] = e.condition.left_coeff[0] = coeff;
  return e;
}

SDL_HapticEffect periodicEffect(double magnitude) {
  SDL_HapticEffect e{};
  e.type = SDL_HAPTIC_SINE;
  e.periodic.direction.type = SDL_HAPTIC_CARTESIAN;
  e.periodic.direction.dir[0] = 1;
  e.periodic.length = SDL_HAPTIC_INFINITY;
  e.periodic.period = 2 * kRumbleHalfPeriodMs;
  e.periodic.magnitude = static_cast<Sint16>(std::lround(std::clamp(magnitude, 0.0, 1.0) * kMaxLevel));
  return e;
}

}  // namespace

SdlHapticOutput::SdlHapticOutput(SDL_Haptic* haptic) : haptic_(haptic) {
  if (haptic_ == nullptr) return;
  const unsigned features = SDL_HapticQuery(haptic_);
  if ((features & SDL_HAPTIC_CONSTANT) != 0) {
    SDL_HapticEffect e = constantEffect(0);
    constant_ = SDL_HapticNewEffect(haptic_, &e);
  }
  if ((features & SDL_HAPTIC_SPRING) != 0) {
    SDL_HapticEffect e = springEffect();
    spring_ = SDL_HapticNewEffect(haptic_, &e);
  }
  if ((features & SDL_HAPTIC_SINE) != 0) {
    SDL_HapticEffect e = periodicEffect(0);
    periodic_ = SDL_HapticNewEffect(haptic_, &e);
  }
}

SdlHapticOutput::~SdlHapticOutput() {
  stop();
  if (haptic_ == nullptr) return;
  if (constant_ >= 0) SDL_HapticDestroyEffect(haptic_, constant_);
  if (spring_ >= 0) SDL_HapticDestroyEffect(haptic_, spring_);
  if (periodic_ >= 0) SDL_HapticDestroyEffect(haptic_, periodic_);
}

void SdlHapticOutput::apply(const FeedbackForces& forces) {
  if (haptic_ == nullptr) return;
  if (!running_) {
    if ((SDL_HapticQuery(haptic_) & SDL_HAPTIC_AUTOCENTER) != 0) SDL_HapticSetAutocenter(haptic_, 0);
    if (constant_ >= 0) SDL_HapticRunEffect(haptic_, constant_, SDL_HAPTIC_INFINITY);
    if (spring_ >= 0) SDL_HapticRunEffect(haptic_, spring_, SDL_HAPTIC_INFINITY);
    if (periodic_ >= 0) SDL_HapticRunEffect(haptic_, periodic_, SDL_HAPTIC_INFINITY);
    running_ = true;
  }
  if (constant_ >= 0) {
    SDL_HapticEffect e = constantEffect(forces.steer);
    SDL_HapticUpdateEffect(haptic_, constant_, &e);
  }
  if (periodic_ >= 0) {
    SDL_HapticEffect e = periodicEffect(std::abs(forces.road) + std::abs(forces.collision_steer));
    SDL_HapticUpdateEffect(haptic_, periodic_, &e);
  }
}

void SdlHapticOutput::stop() {
  if (haptic_ == nullptr || !running_) return;
  SDL_HapticStopAll(haptic_);
  // Give the wheel back its own centring for menus.
  if ((SDL_HapticQuery(haptic_) & SDL_HAPTIC_AUTOCENTER) != 0) SDL_HapticSetAutocenter(haptic_, 100);
  running_ = false;
}

}  // namespace redline
