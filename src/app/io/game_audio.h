#pragma once
// The car's sound in the game window: SDL's audio subsystem and device opened if they can be
// (no sound card, SDL_AUDIODRIVER=dummy or a failure: the game runs silent, with one warning),
// the synth's inputs set once a frame from the player's car, shifts and collisions passed on
// as they happen, silence while paused.

#include <memory>
#include <string>

#include "app/io/car_sound.h"
#include "audio/sdl_audio_output.h"

namespace redline {

class GameAudio {
 public:
  explicit GameAudio(const SoundSettings& settings);
  ~GameAudio();
  GameAudio(const GameAudio&) = delete;
  GameAudio& operator=(const GameAudio&) = delete;

  [[nodiscard]] bool playing() const { return output_ != nullptr; }
  /// Why there is no sound; empty when there is.
  [[nodiscard]] const std::string& why() const { return why_; }
  void setSettings(const SoundSettings& settings);
  /// One sim tick: starts the shift and collision sounds.
  void tick(const VehicleState& before, const VehicleState& after, bool in_contact);
  /// Once a frame: the car as it is, or silence when not driving.
  void frame(const VehicleState& state, double throttle, bool driving);

 private:
  std::unique_ptr<SdlAudioOutput> output_;
  std::string why_;
  SoundEventDetector events_;
  bool subsystem_ = false;
};

}  // namespace redline
