#include "app/records/lap_recorder.h"

#include <chrono>
#include <ctime>

namespace redline {

void LapRecorder::onLap(int car, const LapRecord& lap, const CarRaceResult& so_far) {
  if (car != 0) return;
  const bool reset_during_lap = so_far.resets != resets_before_;
  const int wall_hits = so_far.wall_hits - wall_hits_before_;
  resets_before_ = so_far.resets;
  wall_hits_before_ = so_far.wall_hits;
  if (reset_during_lap || error_) return;
  const StoredLap stored = storedLap(run_, lap, wall_hits);
  const Result<std::int64_t> id = store_->insert(stored);
  if (!id) {
    error_ = id.error();
    return;
  }
  ++committed_;
  if (on_committed) on_committed(stored, id.value());
}

std::string utcNowIso8601() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text;
}

StoredLap storedLap(const RunIdentity& run, const LapRecord& lap, int wall_hits) {
  StoredLap stored;
  stored.driver = run.driver;
  stored.car = run.car;
  stored.model = run.model;
  stored.setup_hash = run.setup_hash;
  stored.modified = run.modified;
  stored.track = run.track;
  stored.lap = lap.lap;
  stored.lap_s = lap.time_s;
  stored.sectors_s = lap.sector_times_s;
  stored.wall_hits = wall_hits;
  stored.date = utcNowIso8601();
  return stored;
}

}  // namespace redline
