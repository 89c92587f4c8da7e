#include "audio/sdl_audio_output.h"

#include <span>

namespace redline {

SdlAudioOutput::SdlAudioOutput(SoundSettings settings) {
  SDL_AudioSpec want{}, have{};
  want.freq = 48000;
  want.format = AUDIO_F32SYS;
  want.channels = 1;
  want.samples = 1024;  // ~21 ms: short enough that rpm changes are heard at once.
  want.callback = &SdlAudioOutput::callback;
  want.userdata = this;
  device_ = SDL_OpenAudioDevice(nullptr, 0, &want, &have, SDL_AUDIO_ALLOW_FREQUENCY_CHANGE);
  if (device_ == 0) {
    error_ = SDL_GetError();
    return;
  }
  rate_ = have.freq;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    synth_ = SoundSynth(rate_, settings);
  }
  SDL_PauseAudioDevice(device_, 0);
}

SdlAudioOutput::~SdlAudioOutput() {
  if (device_ != 0) SDL_CloseAudioDevice(device_);  // Waits for a running callback to finish.
}

void SdlAudioOutput::setInputs(const SoundInputs& inputs) {
  std::lock_guard<std::mutex> lock(mutex_);
  synth_.setInputs(inputs);
}

void SdlAudioOutput::setSettings(const SoundSettings& settings) {
  std::lock_guard<std::mutex> lock(mutex_);
  synth_.setSettings(settings);
}

void SdlAudioOutput::shift() {
  std::lock_guard<std::mutex> lock(mutex_);
  synth_.shift();
}

void SdlAudioOutput::impact(double strength) {
  std::lock_guard<std::mutex> lock(mutex_);
  synth_.impact(strength);
}

long long SdlAudioOutput::callbacks() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return callbacks_;
}

void SdlAudioOutput::callback(void* self, Uint8* stream, int bytes) {
  auto* out = static_cast<SdlAudioOutput*>(self);
  std::lock_guard<std::mutex> lock(out->mutex_);
  // Float mono was asked for without ALLOW_FORMAT_CHANGE, so SDL converts: the buffer is floats.
  out->synth_.generate(std::span<float>(reinterpret_cast<float*>(stream), static_cast<std::size_t>(bytes) / sizeof(float)));
  ++out->callbacks_;
}

}  // namespace redline
