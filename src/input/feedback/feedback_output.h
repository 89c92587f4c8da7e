#pragma once
// Where the force-feedback signal goes: an SDL haptic wheel, a pad's rumble motors, a 3-axis
// haptic device. The game loop calls apply() once per rendered frame with the model's latest
// forces and stop() when the car is not being driven (pause, menus), so no device is left
// pushing.

#include "input/feedback/feedback_model.h"

namespace redline {

class FeedbackOutput {
 public:
  virtual ~FeedbackOutput() = default;
  virtual void apply(const FeedbackForces& forces) = 0;
  virtual void stop() = 0;
};

}  // namespace redline
