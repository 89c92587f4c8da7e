#include "app/io/game_feedback.h"

#include <iostream>

#include "input/falcon/falcon_firmware.h"
#include "input/falcon/libftdi_port.h"
#include "input/sdl/sdl_haptic_output.h"
#include "input/sdl/sdl_rumble_output.h"

namespace redline {
namespace {

bool isWheel(SDL_Haptic* haptic) { return haptic != nullptr && (SDL_HapticQuery(haptic) & SDL_HAPTIC_CONSTANT) != 0; }

bool isFalcon(FeedbackCandidate::Kind k) { return k == FeedbackCandidate::Kind::Falcon || k == FeedbackCandidate::Kind::FalconSim; }

}  // namespace

GameFeedback::GameFeedback(const FeedbackSettings& settings, FeedbackDevice wanted)
    : model_(settings), wanted_(wanted) {}

GameFeedback::~GameFeedback() {
  release();
  closeFalcon();
}

void GameFeedback::release() {
  // The SDL outputs only: a Falcon is not an SDL device and is kept (re-opening it homes again).
  if (output_) output_->stop();
  output_.reset();
  if (!falcon_kind_) chosen_.reset();
  stopped_ = true;
}

void GameFeedback::closeFalcon() {
  falcon_controls_.reset();  // It refers to the driver: gone first.
  falcon_driver_.reset();    // Joins its thread after a last zero-torque packet.
  falcon_rig_.reset();
  falcon_kind_.reset();
}

falcon::FalconDriver* GameFeedback::falconDriver() const {
  if (falcon_driver_) return falcon_driver_.get();
  if (falcon_rig_) return &falcon_rig_->driver();
  return nullptr;
}

FeedbackOutput* GameFeedback::active() const { return falcon_controls_ ? falcon_controls_.get() : output_.get(); }

void GameFeedback::openFalcon(FeedbackCandidate::Kind kind) {
  if (falcon_kind_ == kind) return;
  closeFalcon();
  falcon::FalconDriverSettings ds;
  ds.max_force_N = falcon_mapping_.max_force_N;
  if (kind == FeedbackCandidate::Kind::FalconSim) {
    falcon_rig_ = std::make_unique<falcon::SimFalconRig>(ds);
    falcon_rig_->start();
  } else {
    std::string why;
    std::unique_ptr<falcon::LibftdiPort> port = falcon::LibftdiPort::open(0, why);
    if (!port) {
      std::cerr << "redline: " << why << "; no Falcon force feedback\n";
      return;
    }
    if (!falcon_firmware_.empty()) {
      const Result<std::vector<std::uint8_t>> image = falcon::readFirmwareFile(falcon_firmware_);
      if (!image) {
        std::cerr << "redline: " << image.error().message() << '\n';
        return;
      }
      if (const std::optional<std::string> e = falcon::loadFirmware(*port, image.value())) {
        std::cerr << "redline: the Falcon's firmware did not load: " << *e << '\n';
        return;
      }
    } else if (!falcon::setNormalMode(*port)) {
      std::cerr << "redline: the Falcon's FTDI chip refused its settings; no Falcon force feedback\n";
      return;
    }
    falcon_driver_ = std::make_unique<falcon::FalconDriver>(std::move(port), ds);
    falcon_driver_->start();
  }
  falcon_kind_ = kind;
  falcon_controls_ = std::make_unique<Haptic3Controls>(*falconDriver(), falcon_mapping_);
}

void GameFeedback::choose(const SdlControllers& pads, const SdlJoysticks& sticks) {
  release();
  candidates_.clear();
  handles_.clear();
  chosen_.reset();
  using Kind = FeedbackCandidate::Kind;
  if (wanted_ == FeedbackDevice::FalconSim) {
    candidates_.push_back({Kind::FalconSim, "simulated Falcon"});
    handles_.push_back(nullptr);
  }
  if (wanted_ == FeedbackDevice::Auto || wanted_ == FeedbackDevice::Falcon) {
    if (falcon_kind_ == Kind::Falcon || falcon::LibftdiPort::count() > 0) {
      candidates_.push_back({Kind::Falcon, "Novint Falcon"});
      handles_.push_back(nullptr);
    }
  }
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
  if (chosen_ && isFalcon(candidates_[*chosen_].kind)) {
    openFalcon(candidates_[*chosen_].kind);
    if (falcon_kind_) return;
    // It did not open (said why on stderr): the next choice without it (auto's wheel or pad).
    candidates_.erase(candidates_.begin() + static_cast<std::ptrdiff_t>(*chosen_));
    handles_.erase(handles_.begin() + static_cast<std::ptrdiff_t>(*chosen_));
    chosen_ = chooseFeedbackDevice(wanted_, candidates_);
  }
  closeFalcon();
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

void GameFeedback::setFalcon(const Haptic3Settings& mapping, const std::string& firmware_path) {
  falcon_mapping_ = mapping;
  falcon_firmware_ = firmware_path;
  if (falcon_controls_) falcon_controls_->setSettings(mapping);
}

std::optional<Haptic3Input> GameFeedback::readFalcon() {
  if (!falcon_controls_) return std::nullopt;
  return falcon_controls_->read();
}

std::optional<Haptic3Settings> GameFeedback::calibrateFalcon() {
  if (!falcon_controls_) return std::nullopt;
  falcon_mapping_ = falcon_controls_->calibrateCentre();
  return falcon_mapping_;
}

std::string GameFeedback::falconJson() const {
  const falcon::FalconDriver* d = falconDriver();
  if (d == nullptr) return "";
  return std::string("\"falcon_homed\":") + (d->homed() ? "true" : "false") + ",\"falcon_cycles\":" + std::to_string(d->cycles());
}

void GameFeedback::tick(const VehicleState& state, bool in_contact, double dt_s) {
  model_.update(state, in_contact, dt_s);
  // The Falcon's thread runs at 1 kHz: each tick hands it the latest target (240 Hz rather than
  // the frame rate). Ticks run only while driving; a stopped Falcon waits for the frame's go.
  if (falcon_controls_ && !stopped_) falcon_controls_->apply(model_.forces());
}

void GameFeedback::frame(bool driving) {
  if (falcon::FalconDriver* d = falconDriver(); d != nullptr && d->unplugged()) {
    std::cerr << "redline: the Falcon stopped answering (unplugged?); its force feedback and controls are off\n";
    closeFalcon();
    chosen_.reset();
    return;
  }
  FeedbackOutput* out = active();
  if (out == nullptr) return;
  if (driving) {
    out->apply(model_.forces());
    stopped_ = false;
  } else if (!stopped_) {
    if (falcon::FalconDriver* d = falconDriver()) {
      d->stop();  // Returns once the zero-torque packet is out.
    } else {
      out->stop();
    }
    stopped_ = true;
  }
}

std::string GameFeedback::deviceName() const {
  if (!chosen_) return "none";
  const FeedbackCandidate& c = candidates_[*chosen_];
  switch (c.kind) {
    case FeedbackCandidate::Kind::Haptic: return "wheel: " + c.name;
    case FeedbackCandidate::Kind::Rumble: return "rumble: " + c.name;
    case FeedbackCandidate::Kind::Falcon: return "falcon: " + c.name;
    case FeedbackCandidate::Kind::FalconSim: return "falcon-sim: " + c.name;
  }
  return "none";
}

}  // namespace redline
