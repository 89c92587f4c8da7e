#pragma once
// Force feedback in the game window: the feedback model run every sim tick on the player's car,
// and its forces sent once a frame to the device the player chose (feedback_choice.h): an SDL
// haptic wheel (a game controller or a raw joystick whose haptic side has a constant effect)
// through SdlHapticOutput, or a pad's rumble motors through SdlRumbleOutput, or none. With no
// such device nothing is sent and the game runs the same.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/io/feedback_choice.h"
#include "input/feedback/feedback_model.h"
#include "input/feedback/feedback_output.h"
#include "input/sdl/sdl_controllers.h"
#include "input/sdl/sdl_joysticks.h"

namespace redline {

class GameFeedback {
 public:
  GameFeedback(const FeedbackSettings& settings, FeedbackDevice wanted);
  ~GameFeedback();
  GameFeedback(const GameFeedback&) = delete;
  GameFeedback& operator=(const GameFeedback&) = delete;

  /// Drops the output: call before a device closes (hot-plug), then choose() again.
  void release();
  /// Picks the device among those open now and opens its output.
  void choose(const SdlControllers& pads, const SdlJoysticks& sticks);
  void setSettings(const FeedbackSettings& settings, FeedbackDevice wanted);

  /// One sim tick of the player's car.
  void tick(const VehicleState& state, bool in_contact, double dt_s);
  /// Once a frame: the latest forces while driving, nothing (stop) otherwise.
  void frame(bool driving);
  /// The model's latest forces (collision terms for the sound too).
  [[nodiscard]] const FeedbackForces& forces() const { return model_.forces(); }

  [[nodiscard]] const std::vector<FeedbackCandidate>& candidates() const { return candidates_; }
  /// The device being driven, "none" when none.
  [[nodiscard]] std::string deviceName() const;

 private:
  FeedbackModel model_;
  FeedbackDevice wanted_;
  std::vector<FeedbackCandidate> candidates_;
  std::vector<void*> handles_;  ///< Per candidate: its SDL_Haptic* or SDL_GameController*.
  std::optional<std::size_t> chosen_;
  std::unique_ptr<FeedbackOutput> output_;
  bool stopped_ = true;
};

}  // namespace redline
