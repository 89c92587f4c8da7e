#pragma once
// What the effects pass draws, worked out from the cars' snapshots with no GL: tyre smoke from
// wheels whose contact patch slides fast, skid marks laid where it slides at all. Fed the
// interpolated states the frame draws (the game, the replay viewer, `redline render`), it never
// touches the sim. Pure functions and two fixed pools, so that tests can drive them.
//
// The contact patch's sliding speed is the measure of both: the tyre's slip ratio κ and slip angle
// α (WheelState, sim model) give the patch's velocity over the road as
//   v_slip = |v| · √(κ² + tan²α)
// (longitudinally κ·v, laterally v·tan α). Rubber is scrubbed off and heated in proportion to it:
// a mark once the patch slides at walking pace, smoke once it slides at a run. The classic model's
// wheels have no κ or α, only a sliding state: for them the car's sideways speed stands in.
// Sparks come from the body's contact report instead (effects_sparks.h).

#include <array>
#include <cstddef>
#include <vector>

#include "core/vec3.h"
#include "render/passes/effects_sparks.h"
#include "sim/vehicle/vehicle_state.h"

namespace redline {

struct EffectsSettings {
  /// A skid mark is laid while the patch slides at least this fast (m/s; a walk's 1.5 m/s).
  double mark_slip_mps = 1.5;
  /// Smoke while the patch slides at least this fast (m/s): a locked wheel from 20 km/h, a
  /// spin-up or a drift's rear wheels; not the few per cent of slip every tyre carries to grip.
  double smoke_slip_mps = 4.0;
  /// Smoke puffs a second per m/s of sliding over smoke_slip_mps, per wheel.
  double smoke_rate_per_mps = 6.0;
  double smoke_life_s = 2.5;     ///< A puff's life, growing and thinning to nothing.
  double mark_life_s = 40.0;     ///< A skid mark's life, fading over it.
  double mark_segment_m = 0.3;   ///< A new quad each time the wheel has moved this far.
  double mark_width_m = 0.24;    ///< The tread's width.
  SparkSettings sparks;          ///< Sparks from the body's scrapes (effects_sparks.h).
};

/// The contact patch's speed over the road (m/s): see the file's comment.
double contactSlipSpeedMps(const WheelState& wheel, const VehicleState& car);
/// Where the tyre touches the road: the drawn centre less the radius straight down (the car's
/// wheels are drawn at contact + normal × radius; the road's normal is near enough world up).
Vec3 contactPoint(const WheelState& wheel);

struct SmokePuff {
  Vec3 position, velocity;  ///< m, m/s.
  double age_s = 0, life_s = 0;
  double size_m = 0;        ///< Half the side of its camera-facing square (m).
  double strength = 0;      ///< 0..1: how dense it was made (how fast the patch slid).
  [[nodiscard]] bool alive() const { return age_s < life_s; }
  /// Opacity now: full at birth, to nothing at its life's end.
  [[nodiscard]] double alpha() const;
};

/// A fixed pool of puffs: a new one takes a dead slot, or the oldest.
class SmokePool {
 public:
  explicit SmokePool(std::size_t capacity = 256);
  void emit(const SmokePuff& puff);
  /// Ages, drifts (drag towards still air, a slow rise) and grows every live puff.
  void step(double dt_s);
  [[nodiscard]] const std::vector<SmokePuff>& puffs() const { return puffs_; }
  [[nodiscard]] std::size_t alive() const;

 private:
  std::vector<SmokePuff> puffs_;
};

struct SkidSegment {
  Vec3 from, to;           ///< The mark's centre line (m).
  double age_s = 0;
  double strength = 0;     ///< 0..1: how dark (how fast the patch slid).
  double width_m = 0;
  /// Opacity now: fades linearly over its life.
  [[nodiscard]] double alpha(double life_s) const;
};

/// A ring of skid segments: when full the oldest is overwritten.
class SkidRing {
 public:
  explicit SkidRing(std::size_t capacity = 1024);
  void add(const SkidSegment& s);
  void step(double dt_s);
  [[nodiscard]] std::size_t size() const { return count_; }
  [[nodiscard]] std::size_t capacity() const { return ring_.size(); }
  /// The i-th oldest kept segment.
  [[nodiscard]] const SkidSegment& at(std::size_t i) const;

 private:
  std::vector<SkidSegment> ring_;
  std::size_t head_ = 0, count_ = 0;
};

/// Both pools and each car's wheels' last mark point, stepped once a frame.
class EffectsState {
 public:
  explicit EffectsState(EffectsSettings settings = {}, std::size_t puffs = 512, std::size_t segments = 2048,
                        std::size_t sparks = 384);
  /// Advances `dt_s` and emits from `cars` (the player first, then the field's others).
  void step(double dt_s, const std::vector<const VehicleState*>& cars);
  void clear();
  [[nodiscard]] const SmokePool& smoke() const { return smoke_; }
  [[nodiscard]] const SkidRing& marks() const { return marks_; }
  [[nodiscard]] const SparkPool& sparks() const { return sparks_; }
  [[nodiscard]] const EffectsSettings& settings() const { return settings_; }

 private:
  struct WheelTrail {
    bool laying = false;
    Vec3 last;      ///< The mark's last point.
    Vec3 previous;  ///< The contact point at the last step.
    double smoke_debt = 0;  ///< Puffs owed, carried between frames.
  };
  EffectsSettings settings_;
  SmokePool smoke_;
  SkidRing marks_;
  std::vector<std::array<WheelTrail, 4>> trails_;
  struct Scrape {
    bool touching = false;  ///< The body touched at the last step.
    Vec3 last;              ///< Its contact point then.
    double debt = 0;        ///< Sparks owed, carried between frames.
  };
  SparkPool sparks_;
  std::vector<Scrape> scrapes_;
  void emitSparksOf(std::size_t car, const VehicleState& state, double dt_s);
  std::size_t seed_ = 0;  ///< For the puffs' spread: a fixed sequence, so a run repeats.
};

}  // namespace redline
