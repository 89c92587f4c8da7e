#pragma once
// Force feedback on an SDL haptic device (a wheel): a constant effect carries the steering
// force, a light spring keeps the wheel from flopping where the model's force is near zero (the
// car standing, the fronts in the air), a periodic (sine) effect the rumble. The device's own autocentre is switched off while driving, as it would fight the
// model's aligning torque, and put back by stop().

#include <SDL.h>

#include "input/feedback/feedback_output.h"

namespace redline {

class SdlHapticOutput final : public FeedbackOutput {
 public:
  /// Takes an opened SDL_Haptic (SDL_HapticOpenFromJoystick); does not own it.
  explicit SdlHapticOutput(SDL_Haptic* haptic);
  ~SdlHapticOutput() override;
  SdlHapticOutput(const SdlHapticOutput&) = delete;
  SdlHapticOutput& operator=(const SdlHapticOutput&) = delete;

  /// False when the device has no constant effect: nothing will be felt.
  [[nodiscard]] bool usable() const { return constant_ >= 0; }
  void apply(const FeedbackForces& forces) override;
  void stop() override;

 private:
  SDL_Haptic* haptic_;
  int constant_ = -1, spring_ = -1, periodic_ = -1;
  bool running_ = false;
};

}  // namespace redline
