#include "audio/sound_synth.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace redline {
namespace {

constexpr int kHarmonics = 6;
constexpr double kCombustionCutoffHz = 1500;  ///< The rumble of the exhaust, not hiss.
constexpr double kWindCutoffHz = 400;         ///< Wind roar is low.
constexpr double kClunkCutoffHz = 250;        ///< A shift is a dull knock.
constexpr double kCrunchCutoffHz = 3000;      ///< A collision is bright.

// One-pole low-pass coefficient for a cutoff (Hz) at a sample rate: α = 1 − e^(−2π fc / fs).
double onePole(double cutoff_hz, int rate_hz) { return 1.0 - std::exp(-2 * std::numbers::pi * cutoff_hz / rate_hz); }

}  // namespace

double SoundSynth::firingHz() const {
  return std::max(in_.rpm, 0.0) / 60.0 * s_.cylinders / 2.0;
}

double SoundSynth::shiftEngineGain(double t_s) {
  if (!(t_s >= 0) || t_s >= kShiftS) return 1.0;
  return 1.0 - 0.65 * std::sin(std::numbers::pi * t_s / kShiftS);
}

double SoundSynth::impactLevel(double strength, double t_s) {
  if (!(t_s >= 0) || !std::isfinite(strength)) return 0.0;
  return std::clamp(strength, 0.0, 1.0) * std::exp(-t_s / kImpactS);
}

void SoundSynth::shift() { since_shift_s_ = 0; }

void SoundSynth::impact(double strength) {
  if (!std::isfinite(strength) || strength <= 0) return;
  if (impactLevel(strength, 0) > impactLevel(impact_strength_, since_impact_s_)) {
    impact_strength_ = std::min(strength, 1.0);
    since_impact_s_ = 0;
  }
}

double SoundSynth::noise(std::uint32_t& lcg) {
  lcg = lcg * 1664525u + 1013904223u;  // Numerical Recipes' LCG: deterministic noise.
  return static_cast<double>(lcg) / 2147483648.0 - 1.0;
}

void SoundSynth::generate(std::span<float> out) {
  const double two_pi = 2 * std::numbers::pi;
  const double f0 = firingHz();
  const double load = std::clamp(in_.load, 0.0, 1.0);
  const double squeal = std::clamp((in_.slip - s_.squeal_onset_slip) / (s_.squeal_full_slip - s_.squeal_onset_slip), 0.0, 1.0);
  const double wind_level = std::min(1.0, std::pow(std::max(in_.speed_mps, 0.0) / s_.wind_full_mps, 2));
  const double a_comb = onePole(kCombustionCutoffHz, rate_), a_wind = onePole(kWindCutoffHz, rate_);
  const double a_clunk = onePole(kClunkCutoffHz, rate_), a_crunch = onePole(kCrunchCutoffHz, rate_);
  const double dt = 1.0 / rate_;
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
    const double engine = (f0 > 0 ? 0.7 * tone / norm + (0.05 + 0.25 * load) * combustion_lp_ : 0.0) *
                          shiftEngineGain(since_shift_s_);
    // Events: the clunk's noise through a low low-pass (the filter takes ~3/4 of the level).
    double events = 0;
    if (since_shift_s_ < 10 * kClunkS) {
      clunk_lp_ += a_clunk * (noise(event_lcg_) - clunk_lp_);
      events += 2.5 * std::exp(-since_shift_s_ / kClunkS) * clunk_lp_;
    }
    if (const double level = impactLevel(impact_strength_, since_impact_s_); level > 1e-4) {
      crunch_lp_ += a_crunch * (noise(event_lcg_) - crunch_lp_);
      events += 1.5 * level * crunch_lp_;
    }
    since_shift_s_ += dt;
    since_impact_s_ += dt;
    const double tires = squeal * std::sin(two_pi * squeal_phase_);
    const double wind = wind_level * wind_lp_ * 2.0;  // The low-pass takes most of the level.
    const double mix =
        s_.master * (s_.engine * engine + s_.tires * 0.5 * tires + s_.wind * 0.5 * wind + s_.effects * events);
    sample = static_cast<float>(std::tanh(mix));  // Soft clip: no wrap-around when loud.
  }
}

}  // namespace redline
