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

}  // namespace
}  // namespace redline
