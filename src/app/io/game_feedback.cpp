#include "app/io/game_feedback.h"

#include "input/sdl/sdl_haptic_output.h"
#include "input/sdl/sdl_rumble_output.h"

namespace redline {
namespace {

bool isWheel(SDL_Haptic* haptic) { return haptic != nullptr && (SDL_HapticQuery(haptic) & SDL_HAPTIC_CONSTANT) != 0; }

}  // namespace

GameFeedback::GameFeedback(const FeedbackSettings& settings, FeedbackDevice wanted)
    : model_(settings), wanted_(wanted) {}

GameFeedback::~GameFeedback() { release(); }

void GameFeedback::release() {
  if (output_) output_->stop();
  output_.reset();
  chosen_.reset();
  stopped_ = true;
}

void GameFeedback::choose(const SdlControllers& pads, const SdlJoysticks& sticks) {
  release();
  candidates_.clear();
  handles_.clear();
  using Kind = FeedbackCandidate::Kind;
  for (const SdlJoysticks::Stick& s : sticks.sticks()) {
    if (isWheel(s.haptic)) {
      candidates_.push_back({Kind::Haptic, s.name});
      handles_.push_back(s.haptic);
    }
  }
  for (const SdlControllers::Pad& p : pads.pads()) {
    if (isWheel(p.haptic)) {
      candidates_.push_back({Kind::Haptic, p.name});
      handles_.push_back(p.haptic);
    } else if (SDL_GameControllerHasRumble(p.controller) == SDL_TRUE) {
      candidates_.push_back({Kind::Rumble, p.name});
      handles_.push_back(p.controller);
    }
  }
  chosen_ = chooseFeedbackDevice(wanted_, candidates_);
  if (!chosen_) return;
  void* handle = handles_[*chosen_];
  if (candidates_[*chosen_].kind == Kind::Haptic) {
    output_ = std::make_unique<SdlHapticOutput>(static_cast<SDL_Haptic*>(handle));
  } else {
    output_ = std::make_unique<SdlRumbleOutput>(static_cast<SDL_GameController*>(handle));
  }
}

void GameFeedback::setSettings(const FeedbackSettings& settings, FeedbackDevice wanted) {
  model_.setSettings(settings);
  wanted_ = wanted;
}

void GameFeedback::tick(const VehicleState& state, bool in_contact, double dt_s) { model_.update(state, in_contact, dt_s); }

void GameFeedback::frame(bool driving) {
  if (!output_) return;
  if (driving) {
    output_->apply(model_.forces());
    stopped_ = false;
  } else if (!stopped_) {
    output_->stop();
    stopped_ = true;
  }
}

std::string GameFeedback::deviceName() const {
  if (!chosen_) return "none";
  const FeedbackCandidate& c = candidates_[*chosen_];
  return std::string(c.kind == FeedbackCandidate::Kind::Haptic ? "wheel: " : "rumble: ") + c.name;
}

}  // namespace redline
