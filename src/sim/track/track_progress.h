#pragma once
// Where one car is on the lap, every tick (report 8.5): its nearest centerline point, searched
// near last tick's; whether it is going the wrong way; how much of the lap it has done; and its
// laps and sectors, so that a lap only counts when every sector boundary was crossed forward, in
// order. Reversing back over a boundary takes the crossing back, and a jump of the nearest point
// (a cut across the infield) crosses nothing.

#include <optional>
#include <vector>

#include "core/vec3.h"
#include "sim/track/centerline.h"

namespace redline {

struct ProgressSettings {
  int sectors = 3;                      ///< Sector boundaries, the start line included.
  int search_window = 25;               ///< Points searched either side of last tick's (-).
  double lost_distance_m = 30;          ///< Farther than this from the window: search the lap.
  double wrong_way_after_s = 1.0;       ///< Going backwards this long raises Wrong Way (s).
  double right_way_after_s = 0.5;       ///< Going forwards this long clears it (s).
  double wrong_way_min_speed_mps = 2.0; ///< Slower than this counts as neither way (m/s).
  /// Timing starts at the first crossing of the start line (a flying lap), not at the start.
  bool flying_start = false;
};

struct LapRecord {
  int lap = 0;                        ///< 1-based.
  double time_s = 0;
  std::vector<double> sector_times_s;
};

class TrackProgress {
 public:
  TrackProgress(const Centerline& centerline, const ProgressSettings& settings,
                const Vec3& start_position, double start_time_s);

  /// Advances with the car's state after a tick; returns the lap it completed, if it did.
  std::optional<LapRecord> update(const Vec3& position, const Vec3& velocity, double time_s,
                                  double dt_s);

  [[nodiscard]] int index() const { return index_; }
  [[nodiscard]] double lapDistanceM() const { return lap_distance_m_; }
  [[nodiscard]] double lapFraction() const { return lap_distance_m_ / centerline_->length(); }
  [[nodiscard]] int lapsCompleted() const { return static_cast<int>(laps_.size()); }
  [[nodiscard]] const std::vector<LapRecord>& laps() const { return laps_; }
  [[nodiscard]] std::optional<double> bestLapS() const;
  [[nodiscard]] double currentLapTimeS(double time_s) const {
    return timing_ ? time_s - lap_start_s_ : 0.0;
  }
  [[nodiscard]] bool wrongWay() const { return wrong_way_; }
  [[nodiscard]] int wrongWayEvents() const { return wrong_way_events_; }
  [[nodiscard]] double distanceTravelledM() const { return odometer_m_; }
  [[nodiscard]] int nextSector() const { return next_sector_; }
  /// The lap in progress will not count: the car left the road (over a wall). Its next crossing
  /// of the line starts a new lap without recording this one.
  void voidLap() { lap_void_ = true; }
  [[nodiscard]] bool lapVoid() const { return lap_void_; }
  /// False until the first crossing of the line when the start is a flying one.
  [[nodiscard]] bool timing() const { return timing_; }

 private:
  void crossForward(int boundary, double time_s);
  [[nodiscard]] int boundaryIndex(int k) const;

  const Centerline* centerline_;
  ProgressSettings settings_;
  int index_ = 0;
  double lap_distance_m_ = 0;
  int next_sector_ = 1;       // The boundary to cross next: 1..sectors-1, then 0 (the line).
  bool timing_ = true;
  bool lap_void_ = false;
  double lap_start_s_ = 0;
  double sector_start_s_ = 0;
  std::vector<double> sector_times_;
  std::vector<LapRecord> laps_;
  bool wrong_way_ = false;
  double backwards_s_ = 0;
  double forwards_s_ = 0;
  int wrong_way_events_ = 0;
  double odometer_m_ = 0;
};

}  // namespace redline
