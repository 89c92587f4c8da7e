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
//
// Two events, triggered by the game: a gear shift cuts the ignition for kShiftS (the engine's
// level dips as 1 − 0.65·sin(π t / kShiftS)) under a short clunk (low-passed noise decaying with
// 8 ms); a collision is a crunch of broadband noise at its strength s (0..1) decaying as
// s·e^(−t / 0.12 s). Both cost one extra filter and an exponential a sample.

#include <cstdint>
#include <span>

namespace redline {

struct SoundSettings {  ///< Volumes, 0..1 (the player's [audio] settings).
  double master = 0.8, engine = 1.0, tires = 0.8, wind = 0.5;
  double effects = 0.8;              ///< Gear-shift clunks and collisions.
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
  /// A gear change starts now: the ignition cut and the clunk.
  void shift();
  /// A contact starts now, of strength 0..1 (the velocity change over a full jolt); a harder
  /// one while another rings out takes over, a softer one is lost in it.
  void impact(double strength);
  /// Fills mono samples in -1..1.
  void generate(std::span<float> out);
  [[nodiscard]] double firingHz() const;

  static constexpr double kShiftS = 0.09;     ///< Ignition cut of a shift (s).
  static constexpr double kClunkS = 0.008;    ///< The shift clunk's time constant (s).
  static constexpr double kImpactS = 0.12;    ///< A collision's time constant (s).
  /// The engine's level t_s after a shift began (1 outside the cut).
  static double shiftEngineGain(double t_s);
  /// A collision's level t_s after it began.
  static double impactLevel(double strength, double t_s);

 private:
  double noise() { return noise(lcg_); }  ///< Uniform in -1..1.
  /// The events have a generator of their own, so that one leaves the engine's noise as it was.
  static double noise(std::uint32_t& lcg);

  int rate_;
  SoundSettings s_;
  SoundInputs in_;
  double engine_phase_ = 0, squeal_phase_ = 0;  ///< Cycles, wrapped to 0..1.
  std::uint32_t lcg_ = 12345, event_lcg_ = 67890;
  double combustion_lp_ = 0, wind_lp_ = 0;      ///< Low-passed noise.
  double clunk_lp_ = 0, crunch_lp_ = 0;
  double since_shift_s_ = 1e9, since_impact_s_ = 1e9;  ///< Time since the last event (s).
  double impact_strength_ = 0;
};

}  // namespace redline
