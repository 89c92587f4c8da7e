#pragma once
// A gamepad's rumble motors (SDL_GameControllerRumble): the low-frequency motor carries
// collisions and road roughness, the high-frequency one the steering load as a hint of how
// hard the front tires work, since a pad cannot push its stick.

#include <SDL.h>

#include "input/feedback/feedback_output.h"

namespace redline {

class SdlRumbleOutput final : public FeedbackOutput {
 public:
  explicit SdlRumbleOutput(SDL_GameController* pad) : pad_(pad) {}
  ~SdlRumbleOutput() override { stop(); }
  SdlRumbleOutput(const SdlRumbleOutput&) = delete;
  SdlRumbleOutput& operator=(const SdlRumbleOutput&) = delete;

  void apply(const FeedbackForces& forces) override;
  void stop() override;

 private:
  SDL_GameController* pad_;
};

}  // namespace redline
