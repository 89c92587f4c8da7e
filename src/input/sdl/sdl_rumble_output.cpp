#include "input/sdl/sdl_rumble_output.h"

#include <algorithm>
#include <cmath>

namespace redline {
namespace {

constexpr Uint32 kHoldMs = 100;  ///< Each call lasts this long, so a stalled game stops rumbling.

Uint16 motor(double level) { return static_cast<Uint16>(std::lround(std::clamp(level, 0.0, 1.0) * 0xFFFF)); }

}  // namespace

void SdlRumbleOutput::apply(const FeedbackForces& forces) {
  if (pad_ == nullptr) return;
  SDL_GameControllerRumble(pad_, motor(forces.rumble), motor(0.3 * std::abs(forces.steer)), kHoldMs);
}

void SdlRumbleOutput::stop() {
  if (pad_ != nullptr) SDL_GameControllerRumble(pad_, 0, 0, 0);
}

}  // namespace redline
