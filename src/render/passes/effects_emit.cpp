#include "render/passes/effects_emit.h"

#include <algorithm>
#include <cmath>

namespace redline {

namespace {

Vec3 add(const Vec3& a, const Vec3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
Vec3 scale(const Vec3& a, double s) { return {a.x * s, a.y * s, a.z * s}; }
double distance(const Vec3& a, const Vec3& b) { return std::hypot(a.x - b.x, a.y - b.y, a.z - b.z); }

// A fixed sequence in [-1, 1) (a Weyl sequence on the golden ratio): the puffs' spread, the same
// in every run, so that `redline render` draws the same frame twice.
double spread(std::size_t& seed) {
  ++seed;
  const double f = static_cast<double>(seed) * 0.6180339887498949;
  return 2.0 * (f - std::floor(f)) - 1.0;
}

}  // namespace

double contactSlipSpeedMps(const WheelState& wheel, const VehicleState& car) {
  if (!wheel.in_contact) return 0;
  const double v = groundSpeedMps(car);
  const double tan_alpha = std::tan(std::clamp(wheel.slip_angle_rad, -1.4, 1.4));
  const double slip = v * std::sqrt(wheel.slip_ratio * wheel.slip_ratio + tan_alpha * tan_alpha);
  // The classic model reports neither κ nor α, only that the friction slides.
  if (slip == 0 && wheel.sliding) return std::abs(car.lateral_speed_mps);
  return slip;
}

Vec3 contactPoint(const WheelState& wheel) {
  return {wheel.visual_centre.x, wheel.visual_centre.y, wheel.visual_centre.z - wheel.visual_radius_m};
}

double SmokePuff::alpha() const {
  if (!alive()) return 0;
  const double t = age_s / life_s;
  // Thin as it spreads: its volume grows with the size cubed, so its density falls; (1 − t)² reads
  // as smoke thinning out rather than a card fading.
  return strength * (1 - t) * (1 - t);
}

SmokePool::SmokePool(std::size_t capacity) : puffs_(std::max<std::size_t>(capacity, 1)) {}

void SmokePool::emit(const SmokePuff& puff) {
  auto slot = std::find_if(puffs_.begin(), puffs_.end(), [](const SmokePuff& p) { return !p.alive(); });
  if (slot == puffs_.end()) {
    slot = std::max_element(puffs_.begin(), puffs_.end(),
                            [](const SmokePuff& a, const SmokePuff& b) { return a.age_s / a.life_s < b.age_s / b.life_s; });
  }
  *slot = puff;
}

void SmokePool::step(double dt_s) {
  // Drag to still air with a 0.6 s time constant (a light puff loses the wheel's speed in a car
  // length or two), a 0.6 m/s rise (warm smoke), and growth to about 4× its first size.
  const double keep = std::exp(-dt_s / 0.6);
  for (SmokePuff& p : puffs_) {
    if (!p.alive()) continue;
    p.age_s += dt_s;
    p.velocity = scale(p.velocity, keep);
    p.velocity.z += (0.6 - p.velocity.z) * (1 - keep);
    p.position = add(p.position, scale(p.velocity, dt_s));
    p.size_m += 0.9 * dt_s;
  }
}

std::size_t SmokePool::alive() const {
  return static_cast<std::size_t>(std::count_if(puffs_.begin(), puffs_.end(), [](const SmokePuff& p) { return p.alive(); }));
}

double SkidSegment::alpha(double life_s) const { return strength * std::max(0.0, 1.0 - age_s / life_s); }

SkidRing::SkidRing(std::size_t capacity) : ring_(std::max<std::size_t>(capacity, 1)) {}

void SkidRing::add(const SkidSegment& s) {
  ring_[head_] = s;
  head_ = (head_ + 1) % ring_.size();
  count_ = std::min(count_ + 1, ring_.size());
}

void SkidRing::step(double dt_s) {
  for (std::size_t i = 0; i < count_; ++i) ring_[(head_ + ring_.size() - count_ + i) % ring_.size()].age_s += dt_s;
}

const SkidSegment& SkidRing::at(std::size_t i) const { return ring_[(head_ + ring_.size() - count_ + i) % ring_.size()]; }

EffectsState::EffectsState(EffectsSettings settings, std::size_t puffs, std::size_t segments, std::size_t sparks)
    : settings_(settings), smoke_(puffs), marks_(segments), sparks_(sparks) {}

void EffectsState::clear() {
  smoke_ = SmokePool(smoke_.puffs().size());
  marks_ = SkidRing(marks_.capacity());
  trails_.clear();
  sparks_ = SparkPool(sparks_.capacity());
  scrapes_.clear();
}

void EffectsState::step(double dt_s, const std::vector<const VehicleState*>& cars) {
  if (dt_s <= 0) return;
  smoke_.step(dt_s);
  marks_.step(dt_s);
  sparks_.step(dt_s, settings_.sparks);
  if (scrapes_.size() < cars.size()) scrapes_.resize(cars.size());
  for (std::size_t c = 0; c < cars.size(); ++c) emitSparksOf(c, *cars[c], dt_s);
  // Old marks go: the ring's oldest are dropped by overwriting, the faded ones simply draw nothing.
  if (trails_.size() < cars.size()) trails_.resize(cars.size());
  const EffectsSettings& k = settings_;
  for (std::size_t c = 0; c < cars.size(); ++c) {
    const VehicleState& car = *cars[c];
    for (std::size_t w = 0; w < 4; ++w) {
      const WheelState& wheel = car.wheels[w];
      WheelTrail& trail = trails_[c][w];
      const double slip = contactSlipSpeedMps(wheel, car);
      const Vec3 at = contactPoint(wheel);
      // Skid marks: a quad from the last point each mark_segment_m the wheel travels while sliding;
      // a jump further than twice what the car's speed covers in the frame (a reset, a seek in a
      // replay) starts a new trail.
      const double reach_m = 2 * groundSpeedMps(car) * dt_s + 8 * k.mark_segment_m;
      const bool jumped = distance(at, trail.previous) > reach_m;
      if (slip >= k.mark_slip_mps) {
        const double moved = distance(at, trail.last);
        if (!trail.laying || jumped) {
          trail.laying = true;
          trail.last = at;
        } else if (moved >= k.mark_segment_m) {
          // Darker the faster it slides, full at three times the threshold.
          const double strength = std::clamp(slip / (3 * k.mark_slip_mps), 0.25, 1.0);
          marks_.add(SkidSegment{trail.last, at, 0, strength, k.mark_width_m});
          trail.last = at;
        }
      } else {
        trail.laying = false;
      }
      // Smoke: puffs at a rate that grows with the sliding speed over the threshold.
      if (slip >= k.smoke_slip_mps) {
        trail.smoke_debt += k.smoke_rate_per_mps * (slip - k.smoke_slip_mps) * dt_s;
        const double strength = std::clamp((slip - k.smoke_slip_mps) / (2 * k.smoke_slip_mps), 0.2, 0.6);
        const double owed = std::floor(trail.smoke_debt);
        const Vec3 from = jumped ? at : trail.previous;
        for (double n = 1; n <= owed; ++n) {
          trail.smoke_debt -= 1;
          SmokePuff p;
          // Spread along the way the wheel came this frame, each as old as the time since it passed
          // there, so that a slow frame still leaves a trail, not a clump. Off the tread's back, with
          // a quarter of the car's speed and a little spread.
          const double share = n / owed;
          const Vec3 on = add(from, scale(add(at, scale(from, -1)), share));
          p.position = {on.x + 0.15 * spread(seed_), on.y + 0.15 * spread(seed_), on.z + 0.15};
          p.age_s = (1 - share) * dt_s;
          p.velocity = {car.velocity.x * 0.25 + 0.8 * spread(seed_), car.velocity.y * 0.25 + 0.8 * spread(seed_), 0.3};
          p.life_s = k.smoke_life_s * (0.8 + 0.2 * spread(seed_));
          p.size_m = 0.45 + 0.9 * p.age_s;
          p.strength = strength;
          smoke_.emit(p);
        }
      } else {
        trail.smoke_debt = 0;
      }
      trail.previous = at;
    }
  }
}

void EffectsState::emitSparksOf(std::size_t c, const VehicleState& car, double dt_s) {
  const BodyContact& contact = car.body_contact;
  Scrape& scrape = scrapes_[c];
  const double rate = sparkRatePerS(contact, settings_.sparks);
  if (rate <= 0) {
    scrape = Scrape{};
    return;
  }
  scrape.debt += rate * dt_s;
  const int count = static_cast<int>(std::floor(scrape.debt));
  scrape.debt -= count;
  // From where it touched at the last step, unless that is further than the car could have gone
  // (a reset, a seek): then all from here.
  const double reach_m = 2 * groundSpeedMps(car) * dt_s + 0.5;
  const Vec3 from = scrape.touching && distance(scrape.last, contact.point) <= reach_m ? scrape.last : contact.point;
  // The road under it: the wheels on the ground's contact height; a body on the ground (its
  // normal up) is on the road itself; a car in the air, half a metre under the contact.
  double floor_z = 0;
  int on = 0;
  for (const WheelState& w : car.wheels) {
    if (!w.in_contact) continue;
    floor_z += contactPoint(w).z;
    ++on;
  }
  floor_z = on > 0 ? floor_z / on : contact.normal.z > 0.7 ? contact.point.z : contact.point.z - 0.5;
  emitSparks(sparks_, contact, from, count, dt_s, floor_z, settings_.sparks, seed_);
  scrape.touching = true;
  scrape.last = contact.point;
}

}  // namespace redline
