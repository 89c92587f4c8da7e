#include "render/passes/effects_sparks.h"

#include <algorithm>
#include <cmath>

#include "core/units.h"

namespace redline {

namespace {

Vec3 add(const Vec3& a, const Vec3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
Vec3 scale(const Vec3& a, double s) { return {a.x * s, a.y * s, a.z * s}; }

// A fixed sequence in [0, 1) (a Weyl sequence on √2 − 1, apart from the smoke's golden ratio).
double unit(std::size_t& seed) {
  ++seed;
  const double f = static_cast<double>(seed) * 0.41421356237309515;
  return f - std::floor(f);
}
double spread(std::size_t& seed) { return 2.0 * unit(seed) - 1.0; }

}  // namespace

SparkPool::SparkPool(std::size_t capacity) : sparks_(std::max<std::size_t>(capacity, 1)) {}

void SparkPool::emit(const Spark& spark) {
  const std::size_t n = sparks_.size();
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = (next_ + k) % n;
    if (!sparks_[i].alive()) {
      sparks_[i] = spark;
      next_ = (i + 1) % n;
      return;
    }
  }
  // Full: the one nearest its end goes (it is the dimmest).
  auto oldest = std::max_element(sparks_.begin(), sparks_.end(),
                                 [](const Spark& a, const Spark& b) { return a.age_s / a.life_s < b.age_s / b.life_s; });
  *oldest = spark;
}

void SparkPool::step(double dt_s, const SparkSettings& k) {
  if (dt_s <= 0) return;
  // Linear drag, dv/dt = −v/τ − g ẑ, integrated exactly over the step for the drag:
  // v ← v·e^(−dt/τ) − g·τ·(1 − e^(−dt/τ)) ẑ (a slow frame does not overshoot still air).
  const double keep = std::exp(-dt_s / k.drag_time_s);
  const double fall = units::kGravity * k.drag_time_s * (1 - keep);
  for (Spark& s : sparks_) {
    if (!s.alive()) continue;
    s.age_s += dt_s;
    const Vec3 before = s.velocity;
    s.velocity = scale(s.velocity, keep);
    s.velocity.z -= fall;
    // The mean of the two ends' velocities over the step: near enough the exact path for
    // steps of a frame against a τ of a third of a second.
    s.position = add(s.position, scale(add(before, s.velocity), 0.5 * dt_s));
    if (s.position.z < s.floor_z_m && s.velocity.z < 0) {
      // Off the road: most of its fall lost to the bounce, a third of its run to the scuff.
      s.position.z = s.floor_z_m + (s.floor_z_m - s.position.z) * k.restitution;
      s.velocity.z = -s.velocity.z * k.restitution;
      s.velocity.x *= 0.65;
      s.velocity.y *= 0.65;
    }
  }
}

std::size_t SparkPool::alive() const {
  return static_cast<std::size_t>(std::count_if(sparks_.begin(), sparks_.end(), [](const Spark& s) { return s.alive(); }));
}

double sparkRatePerS(const BodyContact& c, const SparkSettings& k) {
  if (!c.touching || c.normal_impulse_Ns <= 0 || c.sliding_speed_mps <= k.min_slide_mps) return 0;
  const double share = std::clamp(c.normal_force_N / k.ref_force_N, k.min_force_share, k.max_force_share);
  return k.rate_per_mps * (c.sliding_speed_mps - k.min_slide_mps) * share;
}

void emitSparks(SparkPool& pool, const BodyContact& c, const Vec3& from, int count, double dt_s, double floor_z_m,
                const SparkSettings& k, std::size_t& seed) {
  if (count <= 0 || c.sliding_speed_mps <= 0) return;
  const Vec3 along = scale(c.sliding_velocity_mps, 1.0 / c.sliding_speed_mps);
  // Across the sliding direction in the wall's plane: up the wall, for a wall (n × along).
  const Vec3 n = c.normal;
  const Vec3 up_wall{n.y * along.z - n.z * along.y, n.z * along.x - n.x * along.z, n.x * along.y - n.y * along.x};
  const double side = up_wall.z < 0 ? -1.0 : 1.0;  // The half of it that points up.
  for (int i = 1; i <= count; ++i) {
    const double share = static_cast<double>(i) / count;
    Spark s;
    s.position = add(from, scale(add(c.point, scale(from, -1)), share));
    // Just off the surface, so that it is not drawn inside the wall.
    s.position = add(s.position, scale(n, 0.02));
    s.age_s = (1 - share) * dt_s;
    // A share of the sliding velocity (torn off the moving side: 30–90 %), a fan up the wall and
    // off it, and a little of everything so the spray has width.
    const double run = 0.3 + 0.6 * unit(seed);
    Vec3 v = scale(c.sliding_velocity_mps, run);
    v = add(v, scale(up_wall, side * c.sliding_speed_mps * 0.15 * unit(seed)));
    v = add(v, scale(n, 0.5 + 1.5 * unit(seed)));
    v = add(v, Vec3{0.8 * spread(seed), 0.8 * spread(seed), 0.6 + 1.6 * unit(seed)});
    // Nothing flies into the wall it came off: at least 0.3 m/s out of it.
    const double out = v.x * n.x + v.y * n.y + v.z * n.z;
    if (out < 0.3) v = add(v, scale(n, 0.3 - out));
    s.velocity = v;
    s.life_s = k.life_s * (0.5 + unit(seed));
    s.floor_z_m = floor_z_m;
    pool.emit(s);
  }
}

}  // namespace redline
