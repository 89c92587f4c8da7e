#pragma once
// The car's sound as plain PCM, generated rather than sampled: an engine (harmonics of the
// firing frequency plus load-dependent combustion noise), tire squeal from slip and wind from
// speed. Pure and deterministic (its noise is a fixed LCG), so its spectrum is unit-tested;
// sdl_audio_output.h plays it.
//
// A four-stroke engine fires each cylinder once per two revolutions, so a V8 fires
//   f0 = rpm / 60 · 8 / 2 = rpm / 15 Hz      (3000 rpm: 200 Hz)
// and the engine tone is Σ_k a_k sin(2π k φ), φ' = f0, with a_k = 1/k for k = 1..6 — a phase
// accumulator, so a change of rpm bends the pitch without a click.

#include <cstdint>
#include <span>

namespace redline {

struct SoundSettings {  ///< Volumes, 0..1 (the player's [audio] settings).
  double master = 0.8, engine = 1.0, tires = 0.8, wind = 0.5;
  int cylinders = 8;                 ///< Four-stroke.
  double squeal_hz = 850;            ///< Pitch of the tire squeal (Hz).
  double squeal_onset_slip = 0.08;   ///< Combined slip where squeal starts (-).
  double squeal_full_slip = 0.25;    ///< Combined slip of full squeal (-).
  double wind_full_mps = 70;         ///< Speed of full wind (m/s); the level grows as v².
};

/// What the car is doing, set once a frame.
struct SoundInputs {
  double rpm = 0;
  double load = 0;      ///< Throttle 0..1: more combustion noise under load.
  double slip = 0;      ///< The largest tire slip (|κ| or |tan α|), 0.. (-).
  double speed_mps = 0;
};

class SoundSynth {
 public:
  SoundSynth(int sample_rate_hz, SoundSettings settings = {}) : rate_(sample_rate_hz), s_(settings) {}
  void setInputs(const SoundInputs& inputs) { in_ = inputs; }
  void setSettings(const SoundSettings& settings) { s_ = settings; }
  /// Fills mono samples in -1..1.
  void generate(std::span<float> out);
  [[nodiscard]] double firingHz() const;

 private:
  double noise();  ///< Uniform in -1..1.

  int rate_;
  SoundSettings s_;
  SoundInputs in_;
  double engine_phase_ = 0, squeal_phase_ = 0;  ///< Cycles, wrapped to 0..1.
  std::uint32_t lcg_ = 12345;
  double combustion_lp_ = 0, wind_lp_ = 0;      ///< Low-passed noise.
};

}  // namespace redline
