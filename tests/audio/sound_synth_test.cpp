#include "audio/sound_synth.h"

#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

namespace redline {
namespace {

constexpr int kRate = 48000;

std::vector<float> render(const SoundInputs& in, SoundSettings s = {}, int samples = kRate / 4) {
  SoundSynth synth(kRate, s);
  synth.setInputs(in);
  std::vector<float> warm(kRate / 10), out(static_cast<std::size_t>(samples));
  synth.generate(warm);  // Let the noise filters settle.
  synth.generate(out);
  return out;
}

// Power at one frequency (Goertzel).
double power(const std::vector<float>& x, double hz) {
  const double w = 2 * std::numbers::pi * hz / kRate, c = 2 * std::cos(w);
  double s1 = 0, s2 = 0;
  for (float v : x) {
    const double s0 = v + c * s1 - s2;
    s2 = s1;
    s1 = s0;
  }
  return s1 * s1 + s2 * s2 - c * s1 * s2;
}

double dominantHz(const std::vector<float>& x) {
  double best = 0, best_hz = 0;
  for (double hz = 20; hz <= 1500; hz += 2) {
    if (const double p = power(x, hz); p > best) {
      best = p;
      best_hz = hz;
    }
  }
  return best_hz;
}

double rms(const std::vector<float>& x) {
  double sum = 0;
  for (float v : x) sum += static_cast<double>(v) * v;
  return std::sqrt(sum / static_cast<double>(x.size()));
}

SoundSettings engineOnly() {
  SoundSettings s;
  s.tires = s.wind = 0;
  return s;
}

TEST(SoundSynth, AV8FiresFourTimesARevolution) {
  SoundSynth synth(kRate);
  synth.setInputs({3000, 0, 0, 0});
  EXPECT_DOUBLE_EQ(synth.firingHz(), 200.0);
}

TEST(SoundSynth, TheEnginesDominantFrequencyFollowsRpm) {
  for (const double rpm : {1200.0, 3000.0, 4500.0, 7200.0}) {
    const double f0 = rpm / 15.0;
    EXPECT_NEAR(dominantHz(render({rpm, 0.5, 0, 0}, engineOnly())), f0, 4.0) << rpm << " rpm";
  }
}

TEST(SoundSynth, LoadAddsCombustionNoiseBetweenTheHarmonics) {
  // Between the 1st and 2nd harmonics of 200 Hz there is only noise. 0.25 s holds whole
  // periods of every harmonic, so bins on multiples of 4 Hz see none of the tone's leakage.
  auto band = [](const std::vector<float>& x) {
    double sum = 0;
    for (double hz = 260; hz <= 340; hz += 4) sum += power(x, hz);
    return sum;
  };
  const double light = band(render({3000, 0.0, 0, 0}, engineOnly()));
  const double full = band(render({3000, 1.0, 0, 0}, engineOnly()));
  EXPECT_GT(full, 4 * light);
}

TEST(SoundSynth, TiresSquealOnlyPastTheOnsetSlipAtTheirPitch) {
  SoundSettings s;
  s.engine = s.wind = 0;
  EXPECT_LT(rms(render({3000, 0, 0.05, 0}, s)), 1e-6);
  const std::vector<float> sliding = render({3000, 0, 0.3, 0}, s);
  EXPECT_GT(rms(sliding), 0.1);
  EXPECT_NEAR(dominantHz(sliding), s.squeal_hz, 4.0);
}

TEST(SoundSynth, WindGrowsWithSpeed) {
  SoundSettings s;
  s.engine = s.tires = 0;
  const double slow = rms(render({0, 0, 0, 10}, s)), fast = rms(render({0, 0, 0, 50}, s));
  EXPECT_GT(fast, 10 * slow);
  EXPECT_LT(rms(render({0, 0, 0, 0}, s)), 1e-9);
}

TEST(SoundSynth, OutputStaysInRangeAndVolumesScaleIt) {
  SoundSettings loud;
  loud.master = 1;
  for (float v : render({9000, 1, 1, 90}, loud)) ASSERT_LE(std::abs(v), 1.0f);
  SoundSettings muted;
  muted.master = 0;
  EXPECT_EQ(rms(render({3000, 1, 1, 50}, muted)), 0.0);
}

// RMS of x[from_s, to_s).
double rmsBetween(const std::vector<float>& x, double from_s, double to_s) {
  const auto a = static_cast<std::size_t>(from_s * kRate), b = static_cast<std::size_t>(to_s * kRate);
  return rms(std::vector<float>(x.begin() + static_cast<std::ptrdiff_t>(a), x.begin() + static_cast<std::ptrdiff_t>(b)));
}

// `samples` after an event fired by `fire` on a settled synth.
template <class Fire>
std::vector<float> afterEvent(const SoundInputs& in, const SoundSettings& s, Fire fire, int samples = kRate) {
  SoundSynth synth(kRate, s);
  synth.setInputs(in);
  std::vector<float> warm(kRate / 10), out(static_cast<std::size_t>(samples));
  synth.generate(warm);
  fire(synth);
  synth.generate(out);
  return out;
}

TEST(SoundSynth, ShiftEnvelopeDipsTheEngineForTheCutOnly) {
  EXPECT_DOUBLE_EQ(SoundSynth::shiftEngineGain(0), 1.0);
  EXPECT_NEAR(SoundSynth::shiftEngineGain(SoundSynth::kShiftS / 2), 0.35, 1e-12);
  EXPECT_DOUBLE_EQ(SoundSynth::shiftEngineGain(SoundSynth::kShiftS), 1.0);
  EXPECT_DOUBLE_EQ(SoundSynth::shiftEngineGain(-0.01), 1.0);
  EXPECT_LT(SoundSynth::shiftEngineGain(0.03), SoundSynth::shiftEngineGain(0.01));
}

TEST(SoundSynth, AShiftCutsTheEngineThenItComesBack) {
  SoundSettings s = engineOnly();
  s.effects = 0;
  const SoundInputs in{5000, 1.0, 0, 0};
  const std::vector<float> steady = afterEvent(in, s, [](SoundSynth&) {});
  const std::vector<float> shifted = afterEvent(in, s, [](SoundSynth& x) { x.shift(); });
  EXPECT_LT(rmsBetween(shifted, 0.03, 0.06), 0.6 * rmsBetween(steady, 0.03, 0.06));
  EXPECT_NEAR(rmsBetween(shifted, 0.2, 0.4), rmsBetween(steady, 0.2, 0.4), 1e-9);
}

TEST(SoundSynth, AShiftClunksBrieflyOnTheEffectsVolume) {
  SoundSettings s;
  s.engine = s.tires = s.wind = 0;
  const SoundInputs in{5000, 1.0, 0, 0};
  EXPECT_EQ(rms(afterEvent(in, s, [](SoundSynth&) {})), 0.0);
  const std::vector<float> clunk = afterEvent(in, s, [](SoundSynth& x) { x.shift(); });
  EXPECT_GT(rmsBetween(clunk, 0, 0.01), 0.02);
  EXPECT_EQ(rmsBetween(clunk, 0.1, 0.5), 0.0);
  s.effects = 0;
  EXPECT_EQ(rms(afterEvent(in, s, [](SoundSynth& x) { x.shift(); })), 0.0);
}

TEST(SoundSynth, ACollisionCrunchesAtItsStrengthAndDecays) {
  EXPECT_DOUBLE_EQ(SoundSynth::impactLevel(0.5, 0), 0.5);
  EXPECT_NEAR(SoundSynth::impactLevel(1.0, SoundSynth::kImpactS), std::exp(-1.0), 1e-12);
  EXPECT_DOUBLE_EQ(SoundSynth::impactLevel(3.0, 0), 1.0);  // Clamped.
  SoundSettings s;
  s.engine = s.tires = s.wind = 0;
  const SoundInputs in{0, 0, 0, 0};
  const std::vector<float> hard = afterEvent(in, s, [](SoundSynth& x) { x.impact(1.0); });
  const std::vector<float> soft = afterEvent(in, s, [](SoundSynth& x) { x.impact(0.2); });
  EXPECT_GT(rmsBetween(hard, 0, 0.05), 0.1);
  EXPECT_GT(rmsBetween(hard, 0, 0.05), 3 * rmsBetween(soft, 0, 0.05));
  EXPECT_LT(rmsBetween(hard, 0.6, 0.7), 0.02 * rmsBetween(hard, 0, 0.05));
  EXPECT_EQ(rms(afterEvent(in, s, [](SoundSynth& x) { x.impact(0.0); })), 0.0);
}

TEST(SoundSynth, ASofterCollisionDoesNotCutAHarderOneShort) {
  SoundSettings s;
  s.engine = s.tires = s.wind = 0;
  const SoundInputs in{0, 0, 0, 0};
  const std::vector<float> one = afterEvent(in, s, [](SoundSynth& x) { x.impact(1.0); });
  const std::vector<float> two = afterEvent(in, s, [](SoundSynth& x) {
    x.impact(1.0);
    x.impact(0.1);
  });
  EXPECT_EQ(one, two);
}

}  // namespace
}  // namespace redline
