#pragma once
// Which device gets the force-feedback signal: the player's choice ([feedback] device) against
// what is plugged in. Pure, so the choice is tested without devices; game_feedback.h opens it.
//   auto:   the first wheel (an SDL haptic device with a constant effect), else the first pad
//           with rumble motors, else none;
//   wheel:  the first wheel, else none (a pad's rumble is not what was asked for);
//   rumble: the first pad with rumble, else none;
//   none:   none.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace redline {

enum class FeedbackDevice { Auto, Wheel, Rumble, None };

/// "auto", "wheel", "rumble", "none" and back.
std::string_view feedbackDeviceName(FeedbackDevice device);
std::optional<FeedbackDevice> feedbackDeviceFromName(std::string_view name);

struct FeedbackCandidate {
  enum class Kind { Haptic, Rumble } kind = Kind::Haptic;
  std::string name;  ///< The device's name, for the settings menu.
};

/// Index into `candidates` of the device to drive, or nullopt for none.
std::optional<std::size_t> chooseFeedbackDevice(FeedbackDevice wanted, const std::vector<FeedbackCandidate>& candidates);

}  // namespace redline
