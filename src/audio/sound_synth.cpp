#include "audio/sound_synth.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace redline {
namespace {

constexpr int kHarmonics = 6;
constexpr double kCombustionCutoffHz = 1500;  ///< The rumble of the exhaust, not hiss.
constexpr double kWindCutoffHz = 400;         ///< Wind roar is low.

// One-pole low-pass coefficient for a cutoff (Hz) at a sample rate: α = 1 − e^(−2π fc / fs).
double onePole(double cutoff_hz, int rate_hz) { return 1.0 - std::exp(-2 * std::numbers::pi * cutoff_hz / rate_hz); }

}  // namespace

double SoundSynth::firingHz() const {
  return std::max(in_.rpm, 0.0) / 60.0 * s_.cylinders / 2.0;
}

double SoundSynth::noise() {
  lcg_ = lcg_ * 1664525u + 1013904223u;  // Numerical Recipes' LCG: deterministic noise.
  return static_cast<double>(lcg_) / 2147483648.0 - 1.0;
}

void SoundSynth::generate(std::span<float> out) {
  const double two_pi = 2 * std::numbers::pi;
  const double f0 = firingHz();
  const double load = std::clamp(in_.load, 0.0, 1.0);
  const double squeal = std::clamp((in_.slip - s_.squeal_onset_slip) / (s_.squeal_full_slip - s_.squeal_onset_slip), 0.0, 1.0);
  const double wind_level = std::min(1.0, std::pow(std::max(in_.speed_mps, 0.0) / s_.wind_full_mps, 2));
  const double a_comb = onePole(kCombustionCutoffHz, rate_), a_wind = onePole(kWindCutoffHz, rate_);
  double norm = 0;
  for (int k = 1; k <= kHarmonics; ++k) norm += 1.0 / k;
  for (float& sample : out) {
    engine_phase_ = std::fmod(engine_phase_ + f0 / rate_, 1.0);
    squeal_phase_ = std::fmod(squeal_phase_ + s_.squeal_hz / rate_, 1.0);
    double tone = 0;
    for (int k = 1; k <= kHarmonics; ++k) tone += std::sin(two_pi * k * engine_phase_) / k;
    combustion_lp_ += a_comb * (noise() - combustion_lp_);
    wind_lp_ += a_wind * (noise() - wind_lp_);
    // Engine: the tone, with combustion noise growing under load (0.05 idle .. 0.3 flat out).
    const double engine = f0 > 0 ? 0.7 * tone / norm + (0.05 + 0.25 * load) * combustion_lp_ : 0.0;
    const double tires = squeal * std::sin(two_pi * squeal_phase_);
    const double wind = wind_level * wind_lp_ * 2.0;  // The low-pass takes most of the level.
    const double mix = s_.master * (s_.engine * engine + s_.tires * 0.5 * tires + s_.wind * 0.5 * wind);
    sample = static_cast<float>(std::tanh(mix));  // Soft clip: no wrap-around when loud.
  }
}

}  // namespace redline
