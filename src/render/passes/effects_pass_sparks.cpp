// EffectsPass::drawSparks: the sparks of effects_sparks.h as streaks of added light.

#include <algorithm>
#include <cmath>

#include "render/passes/effects_pass.h"

namespace redline {

namespace {

// A spark's light, linear: white-yellow at its hottest (about 1,900 K: iron's sparks), a dull
// orange-red as it cools. Several times the sun-lit road's white, so that the tone map clips it
// to a glow on the per-fragment presets.
constexpr float kHotLinear[3] = {7.0f, 4.6f, 2.2f};
constexpr float kCoolLinear[3] = {1.6f, 0.35f, 0.04f};
// The same on low's 8-bit target, which clips at 1.
constexpr float kHotLow[3] = {1.0f, 0.9f, 0.6f};
constexpr float kCoolLow[3] = {0.85f, 0.3f, 0.05f};

// A streak is never thinner than 3 cm across, nor than about two pixels at 1280×720 with the
// chase camera's 60° (1.8 mm a metre of distance, each side): a far spark still shows as a fleck.
// (At 1 cm and 1.2 mm the chase camera's sparks, 6 m away, were a pixel wide and faint.)
constexpr float kHalfWidthM = 0.015f;
constexpr float kHalfWidthPerM = 0.0018f;
constexpr float kMinLengthM = 0.04f;

Vec3f toF(const Vec3& v) { return {static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z)}; }

}  // namespace

Aabb sparksBox(const SparkPool& sparks, double streak_s) {
  Aabb box;
  for (const Spark& s : sparks.sparks()) {
    if (!s.alive()) continue;
    const Vec3f head = toF(s.position);
    const Vec3f tail = head - toF(s.velocity) * static_cast<float>(streak_s);
    const Vec3f r{kMinLengthM, kMinLengthM, kMinLengthM};
    box.add(head - r);
    box.add(head + r);
    box.add(tail - r);
    box.add(tail + r);
  }
  return box;
}

int EffectsPass::drawSparks(const EffectsState& fx, Vec3f eye, const Mat4& view_projection, bool linear) {
  const float streak_s = static_cast<float>(fx.settings().sparks.streak_s);
  const float* hot = linear ? kHotLinear : kHotLow;
  const float* cool = linear ? kCoolLinear : kCoolLow;
  for (const Spark& s : fx.sparks().sparks()) {
    if (!s.alive()) continue;
    const float heat = static_cast<float>(s.heat());
    const Vec3f head = toF(s.position);
    Vec3f run = toF(s.velocity) * streak_s;
    float length = std::sqrt(dot(run, run));
    if (length < kMinLengthM) {
      // A spark nearly at rest (at the top of its arc): a short fleck along whatever way it goes.
      run = length > 1e-6f ? run * (kMinLengthM / length) : Vec3f{0, 0, kMinLengthM};
      length = kMinLengthM;
    }
    const Vec3f tail = head - run;
    const Vec3f centre = (head + tail) * 0.5f;
    // Across the streak and square to the eye's line, so that it is seen at its full width.
    const Vec3f to_eye = eye - centre;
    Vec3f across = cross(run, to_eye);
    const float across_len = std::sqrt(dot(across, across));
    if (across_len < 1e-9f) continue;  // Seen end on: a point.
    const float distance = std::sqrt(dot(to_eye, to_eye));
    const float half_width = std::max(kHalfWidthM, kHalfWidthPerM * distance);
    across = across * (half_width / across_len);
    const float colour[4] = {cool[0] + (hot[0] - cool[0]) * heat, cool[1] + (hot[1] - cool[1]) * heat,
                             cool[2] + (hot[2] - cool[2]) * heat, std::pow(heat, 0.35f)};
    quad(centre, across, run * 0.5f, colour);
  }
  // Added light: tested against the scene's depth (a wall hides the sparks behind it), never
  // writing it, in any order.
  return flushOverScene(view_projection, 3, linear, GL_ONE);
}

}  // namespace redline
