#include "app/game/session_replay.h"

#include <cmath>

namespace redline {

Replay sessionReplay(const GameSession& session, const SessionSource& source) {
  Replay r;
  r.track = source.track;
  r.track_hash = source.track_hash;
  r.car = source.car;
  r.car_toml = source.car_toml;
  r.model = source.model;
  // One lap more than were completed, so that the re-simulation runs every recorded tick rather
  // than stopping at the last completed lap (runRace ends a race once its laps are done).
  r.laps = session.progress().lapsCompleted() + 1;
  r.cars = 1;
  r.tick_hz = static_cast<int>(std::lround(1.0 / session.tickS()));
  r.rolling_start = false;
  r.ending = ReplayEnding::Stopped;  // Saved on quitting, wherever the car was.
  r.seed = source.seed;
  r.inputs = session.inputs();
  r.state_hash = session.stateHash();
  std::vector<double>& times = r.lap_times_s.emplace_back();
  for (const LapRecord& lap : session.progress().laps()) times.push_back(lap.time_s);
  return r;
}

}  // namespace redline
