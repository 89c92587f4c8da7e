#include "app/net/put_back_watch.h"

#include <algorithm>
#include <cmath>

namespace redline::net {

std::optional<Pose> PutBackWatch::onSnapshot(std::uint32_t tick, RacePhase phase, const CarSnapshot& mine,
                                             int predicted_gear) {
  if (last_snapshot_ && tick > last_snapshot_->first) {
    const CarSnapshot& was = last_snapshot_->second;
    const double dt_s = static_cast<double>(tick - last_snapshot_->first) * tick_s_;
    const double moved_m = std::hypot(mine.x_m - was.x_m, mine.y_m - was.y_m);
    const double could_m = std::max(std::hypot(was.vx_mps, was.vy_mps), std::hypot(mine.vx_mps, mine.vy_mps)) * dt_s;
    if (moved_m > could_m + kSlackM) due_ = true;
  }
  last_snapshot_ = std::make_pair(tick, mine);
  const bool racing = phase != RacePhase::Grid && phase != RacePhase::Lights;
  if (mine.gear != 0) {
    awaiting_gear_ = false;
    awaiting_since_tick_.reset();
  } else if (!racing || predicted_gear == 0) {
    awaiting_since_tick_.reset();  // Our Up not sent yet.
  } else {
    if (awaiting_gear_) {
      // Our Up on its way; past kLostGearS it was lost, and is asked for again the same way.
      if (!awaiting_since_tick_) awaiting_since_tick_ = tick;
      if (static_cast<double>(tick - *awaiting_since_tick_) * tick_s_ < kLostGearS) return std::nullopt;
    }
    awaiting_gear_ = true;
    awaiting_since_tick_.reset();
    due_ = true;
    ++put_back_in_neutral_;
    const Vec3 p{mine.x_m, mine.y_m, mine.z_m};
    return track_->roadPose(track_->centerline.nearest(p));
  }
  return std::nullopt;
}

bool PutBackWatch::rejoinNow(const Vec3& predicted) {
  if (last_predicted_ && std::hypot(predicted.x - last_predicted_->x, predicted.y - last_predicted_->y) > kJumpM) due_ = true;
  last_predicted_ = predicted;
  if (!due_) return false;
  due_ = false;
  ++rejoins_;
  return true;
}

}  // namespace redline::net
