#include "app/net/remote_cars.h"

#include <algorithm>

#include "app/net/dead_reckoning.h"
#include "render/interpolate.h"

namespace redline::net {
namespace {
// One snapshot's arrival moves the offset this share of its difference: a time constant of
// 20 snapshots (0.7 s), long against the jitter, short against a clock's drift.
constexpr double kOffsetGain = 0.05;
constexpr std::size_t kKept = 32;  // About a second of snapshots.
}  // namespace

void RemoteCars::add(const Snapshot& snapshot, double arrived_s) {
  if (!buffer_.empty() && snapshot.tick <= buffer_.back().tick) return;
  const double sample = arrived_s - static_cast<double>(snapshot.tick) * tick_s_;
  if (!have_offset_) {
    offset_s_ = sample;
    have_offset_ = true;
  } else {
    // A snapshot that came sooner than the estimate says is believed at once (the estimate was
    // from delayed ones); a later one only moves it a little.
    offset_s_ = sample < offset_s_ ? sample : offset_s_ + kOffsetGain * (sample - offset_s_);
  }
  buffer_.push_back(snapshot);
  while (buffer_.size() > kKept) buffer_.pop_front();
}

double RemoteCars::drawnTick(double now_s) const { return (now_s - offset_s_ - delay_s_) / tick_s_; }

std::vector<VehicleState> RemoteCars::at(double now_s) const {
  std::vector<VehicleState> out;
  if (buffer_.empty()) return out;
  const double tick = drawnTick(now_s);
  // The pair either side of `tick`; before the oldest or past the newest, that one held.
  const Snapshot* a = &buffer_.front();
  const Snapshot* b = a;
  if (tick >= static_cast<double>(buffer_.back().tick)) {
    a = b = &buffer_.back();
  } else {
    for (std::size_t k = 1; k < buffer_.size(); ++k) {
      if (static_cast<double>(buffer_[k].tick) >= tick) {
        a = &buffer_[k - 1];
        b = &buffer_[k];
        break;
      }
    }
  }
  const double span = static_cast<double>(b->tick) - static_cast<double>(a->tick);
  const double alpha = span > 0 ? std::clamp((tick - static_cast<double>(a->tick)) / span, 0.0, 1.0) : 1.0;
  const std::size_t n = std::min(a->cars.size(), b->cars.size());
  for (std::size_t i = 0; i < n; ++i) out.push_back(interpolate(predictState(a->cars[i], 0), predictState(b->cars[i], 0), alpha));
  return out;
}

}  // namespace redline::net
