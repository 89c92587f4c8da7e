#pragma once
// The live lap delta: how far ahead or behind the best lap the car is at the same distance into
// the lap. The best lap is kept as samples of (distance into the lap, time into the lap); the
// time the best lap reached distance d is interpolated linearly between the two samples around
// d, and the delta is now − that time (negative: ahead of the best lap).

#include <optional>
#include <vector>

namespace redline {

struct DistanceTime {
  double distance_m = 0;  ///< Distance along the centerline since the lap started (m).
  double time_s = 0;      ///< Time since the lap started (s).
};

class LapDelta {
 public:
  LapDelta() = default;
  /// Samples in the order driven. Distance may stall or step back (the car waited on the grid,
  /// stopped or reversed): a sample not past the farthest distance so far moves that farthest
  /// sample's time on to its own, so each distance has one time, the last time the lap was there
  /// before it moved on. A standing start then counts from when the car left, not from the first
  /// tick it sat there.
  explicit LapDelta(const std::vector<DistanceTime>& samples);

  /// False with fewer than two usable samples.
  [[nodiscard]] bool valid() const { return samples_.size() >= 2; }
  /// When the reference lap reached `distance_m`; empty outside the distances it covers.
  [[nodiscard]] std::optional<double> timeAtS(double distance_m) const;
  /// `time_s` minus the reference lap's time at `distance_m` (s); empty where timeAtS is.
  [[nodiscard]] std::optional<double> deltaS(double distance_m, double time_s) const;

  [[nodiscard]] const std::vector<DistanceTime>& samples() const { return samples_; }

 private:
  std::vector<DistanceTime> samples_;  // Distance strictly increasing.
};

}  // namespace redline
