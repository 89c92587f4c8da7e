#include "sim/track/track_progress.h"

#include <algorithm>
#include <cmath>

#include "core/hypot_bound.h"

namespace redline {

TrackProgress::TrackProgress(const Centerline& centerline, const ProgressSettings& settings,
                             const Vec3& start_position, double start_time_s)
    : centerline_(&centerline), settings_(settings), lap_start_s_(start_time_s),
      sector_start_s_(start_time_s) {
  index_ = centerline.nearest(start_position);
  lap_distance_m_ = centerline.lapDistance(index_, start_position);
  next_sector_ = settings_.sectors > 1 ? 1 : 0;
  timing_ = !settings_.flying_start;
}

int TrackProgress::boundaryIndex(int k) const {
  return k * centerline_->size() / settings_.sectors;
}

std::optional<double> TrackProgress::bestLapS() const {
  if (laps_.empty()) return std::nullopt;
  double best = laps_.front().time_s;
  for (const LapRecord& lap : laps_) best = std::min(best, lap.time_s);
  return best;
}

void TrackProgress::crossForward(int boundary, double time_s) {
  if (!timing_) {
    if (boundary != 0) return;
    timing_ = true;  // The flying lap starts here.
    lap_void_ = false;
    lap_start_s_ = sector_start_s_ = time_s;
    next_sector_ = 1 % settings_.sectors;
    return;
  }
  if (boundary != next_sector_) return;  // Out of order: it does not count.
  sector_times_.push_back(time_s - sector_start_s_);
  sector_start_s_ = time_s;
  if (boundary == 0) {
    if (!lap_void_) laps_.push_back({static_cast<int>(laps_.size()) + 1, time_s - lap_start_s_, sector_times_});
    lap_void_ = false;
    sector_times_.clear();
    lap_start_s_ = time_s;
  }
  next_sector_ = (boundary + 1) % settings_.sectors;
}

std::optional<LapRecord> TrackProgress::update(const Vec3& position, const Vec3& velocity,
                                               double time_s, double dt_s) {
  const Centerline& line = *centerline_;
  const std::size_t laps_before = laps_.size();
  odometer_m_ += std::sqrt(velocity.x * velocity.x + velocity.y * velocity.y + velocity.z * velocity.z) * dt_s;

  int next = line.nearestNear(position, index_, settings_.search_window);
  const CenterlinePoint& near = line[next];
  const double dx = position.x - near.position.x, dy = position.y - near.position.y;
  // hypot only where the sum of squares cannot tell (core/hypot_bound.h): the same answer.
  const bool jumped = !withinBound(dx, dy, settings_.lost_distance_m) && std::hypot(dx, dy) > settings_.lost_distance_m;
  if (jumped) next = line.nearest(position);

  const double new_distance = line.lapDistance(next, position);
  const int step = line.delta(index_, next);
  if (!jumped && step != 0) {
    // Boundaries passed between the two points, by small steps only.
    for (int k = 0; k < settings_.sectors; ++k) {
      const int b = boundaryIndex(k);
      const int from_prev = line.delta(index_, b);  // Steps from the old point to the boundary.
      if (step > 0 && from_prev > 0 && from_prev <= step) {
        // Interpolate the crossing time from lap distance for the start line.
        double t = time_s;
        if (b == 0) {
          const double before = line.length() - lap_distance_m_;
          const double after = new_distance;
          if (before >= 0 && after >= 0 && before + after > 0 && before < line.length() / 2 &&
              after < line.length() / 2) {
            t = time_s - dt_s + dt_s * before / (before + after);
          }
        }
        crossForward(k, t);
      } else if (step < 0 && from_prev <= 0 && from_prev > step) {
        // Backwards over the boundary last crossed: that crossing no longer counts.
        const int last = (next_sector_ + settings_.sectors - 1) % settings_.sectors;
        if (k == last && k != 0) next_sector_ = last;
      }
    }
  }
  index_ = next;
  lap_distance_m_ = new_distance;

  // Wrong Way after going backwards for a while, not on a wiggle.
  const CenterlinePoint& here = line[index_];
  const double along = velocity.x * here.tangent.x + velocity.y * here.tangent.y;
  if (along < -settings_.wrong_way_min_speed_mps) {
    backwards_s_ += dt_s;
    forwards_s_ = 0;
  } else if (along > settings_.wrong_way_min_speed_mps) {
    forwards_s_ += dt_s;
    backwards_s_ = 0;
  }
  if (!wrong_way_ && backwards_s_ >= settings_.wrong_way_after_s) {
    wrong_way_ = true;
    ++wrong_way_events_;
  } else if (wrong_way_ && forwards_s_ >= settings_.right_way_after_s) {
    wrong_way_ = false;
  }

  if (laps_.size() > laps_before) return laps_.back();
  return std::nullopt;
}

}  // namespace redline
