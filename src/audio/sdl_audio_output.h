#pragma once
// Plays a SoundSynth through an SDL audio device. SDL calls back on its own thread for each
// buffer; the game sets the synth's inputs from its thread, so both go through one mutex.

#include <SDL.h>

#include <mutex>
#include <string>

#include "audio/sound_synth.h"

namespace redline {

class SdlAudioOutput {
 public:
  /// Opens the default output device (mono float at 48 kHz, or what SDL gives) and starts it.
  /// Needs SDL_INIT_AUDIO; error() says why when it could not open.
  explicit SdlAudioOutput(SoundSettings settings = {});
  ~SdlAudioOutput();
  SdlAudioOutput(const SdlAudioOutput&) = delete;
  SdlAudioOutput& operator=(const SdlAudioOutput&) = delete;

  [[nodiscard]] bool open() const { return device_ != 0; }
  [[nodiscard]] const std::string& error() const { return error_; }
  [[nodiscard]] int sampleRateHz() const { return rate_; }
  void setInputs(const SoundInputs& inputs);
  void setSettings(const SoundSettings& settings);
  void shift();                    ///< SoundSynth::shift under the callback's mutex.
  void impact(double strength);    ///< SoundSynth::impact likewise.
  /// Buffers SDL has asked for so far.
  [[nodiscard]] long long callbacks() const;

 private:
  static void callback(void* self, Uint8* stream, int bytes);

  SDL_AudioDeviceID device_ = 0;
  int rate_ = 48000;
  std::string error_;
  mutable std::mutex mutex_;
  SoundSynth synth_{48000};
  long long callbacks_ = 0;
};

}  // namespace redline
