#pragma once
// Sparks where a car's body scrapes a wall (or another car, or the road under a bottomed body):
// the sim's body contact report (sim/vehicle/body_contact.h) turned into glowing particles, with
// no GL. Fed the frame's interpolated states through EffectsState (effects_emit.h).
//
// What a spark is: a fleck of metal or carbon torn off at the contact, burning as it flies. It
// leaves with part of the body's sliding velocity over the wall (it is torn off the moving side
// and drags on the still one), a little off the wall and upwards, then falls under gravity and
// slows in the air: for a fleck of a tenth of a millimetre the drag is large against its weight,
// a time constant of a few tenths of a second. It cools from white-yellow to a dull orange and
// goes out in a few tenths of a second, bouncing on the road if it gets there first.
//
// How many: metal sparks need speed (the fleck must be torn off hot: below a jog's 3 m/s a
// scrape grinds without light) and pressure (the material stripped grows with the normal force);
// the rate is proportional to both, k · (v − v₀) · F / F_ref, F clamped so that a glancing touch
// still shows a few and a hard hit does not flood the pool.

#include <cstddef>
#include <vector>

#include "core/vec3.h"
#include "sim/vehicle/body_contact.h"

namespace redline {

struct SparkSettings {
  double min_slide_mps = 3.0;          ///< No sparks below this sliding speed (m/s).
  double rate_per_mps = 30.0;          ///< Sparks a second per m/s over min_slide_mps at ref force.
  double ref_force_N = 5000.0;         ///< The normal force the rate is given at (N): a firm scrape.
  double min_force_share = 0.15;       ///< F / F_ref clamped to this below (a light touch)...
  double max_force_share = 2.5;        ///< ...and this above (a hard hit).
  double life_s = 0.45;                ///< A spark's mean life (s), each 0.5–1.5 × this.
  double drag_time_s = 0.35;           ///< Air drag's time constant (s) on a fleck's speed.
  double restitution = 0.35;           ///< Of its vertical speed kept on bouncing off the road (-).
  double streak_s = 0.025;             ///< A streak is the way it went over this long (s): the eye's blur.
};

struct Spark {
  Vec3 position, velocity;  ///< m, m/s.
  double age_s = 0, life_s = 0;
  double floor_z_m = -1e9;  ///< The road's height under where it was made (m): it bounces there.
  [[nodiscard]] bool alive() const { return age_s < life_s; }
  /// 1 at birth to 0 at its life's end: its glow (and colour: white-yellow hot, orange cooling).
  [[nodiscard]] double heat() const { return alive() ? 1.0 - age_s / life_s : 0.0; }
};

/// A fixed pool: a new spark takes a dead slot, or the oldest.
class SparkPool {
 public:
  explicit SparkPool(std::size_t capacity = 384);
  void emit(const Spark& spark);
  /// Gravity, drag to still air and the bounce on the floor, over `dt_s`.
  void step(double dt_s, const SparkSettings& settings);
  [[nodiscard]] const std::vector<Spark>& sparks() const { return sparks_; }
  [[nodiscard]] std::size_t alive() const;
  [[nodiscard]] std::size_t capacity() const { return sparks_.size(); }

 private:
  std::vector<Spark> sparks_;
  std::size_t next_ = 0;  ///< Where the search for a dead slot starts: the pool is used round.
};

/// Sparks a second from one body contact (see the file's comment); 0 when not touching.
double sparkRatePerS(const BodyContact& contact, const SparkSettings& settings);

/// Emits `count` sparks from the contact, spread along the way from `from` to the contact's
/// point (the way it came since the last frame, so a slow frame leaves a spray rather than a
/// clump), each aged by when it passed there within `dt_s`. `floor_z_m`: the road under it.
/// `seed` walks a fixed sequence, so a run repeats.
void emitSparks(SparkPool& pool, const BodyContact& contact, const Vec3& from, int count, double dt_s,
                double floor_z_m, const SparkSettings& settings, std::size_t& seed);

}  // namespace redline
