#include "app/io/game_audio.h"

namespace redline {

GameAudio::GameAudio(const SoundSettings& settings) {
  if (SDL_InitSubSystem(SDL_INIT_AUDIO) != 0) {
    why_ = std::string("no audio: ") + SDL_GetError();
    return;
  }
  subsystem_ = true;
  auto out = std::make_unique<SdlAudioOutput>(settings);
  if (!out->open()) {
    why_ = "no audio device: " + out->error();
    return;
  }
  output_ = std::move(out);
}

GameAudio::~GameAudio() {
  output_.reset();  // Closes the device before its subsystem.
  if (subsystem_) SDL_QuitSubSystem(SDL_INIT_AUDIO);
}

void GameAudio::setSettings(const SoundSettings& settings) {
  if (output_) output_->setSettings(settings);
}

void GameAudio::tick(const VehicleState& before, const VehicleState& after, bool in_contact) {
  const SoundEvents e = events_.tick(before, after, in_contact);
  if (!output_) return;
  if (e.shift) output_->shift();
  if (e.impact) output_->impact(*e.impact);
}

void GameAudio::frame(const VehicleState& state, double throttle, bool driving) {
  if (output_) output_->setInputs(driving ? soundInputs(state, throttle) : SoundInputs{});
}

}  // namespace redline
