#include "app/game/session_replay.h"

#include <cmath>
#include <sstream>

#include <toml++/toml.h>

namespace redline {

namespace {

// The car file as the player drove it: the game sets the player's assists (the settings'
// preset) and the road-speed shift map over the car file's own, and a replay re-simulates from
// the car file's bytes alone, so those keys are written into it. Comments are lost; every value
// reads back the same (toml++ writes doubles in a form that round-trips).
std::string drivenCarToml(const std::string& car_toml, const CarSettings& driven) {
  toml::table root;
  try {
    root = toml::parse(car_toml);
  } catch (const toml::parse_error&) {
    return car_toml;  // Already read once by the game; left as it was if it somehow is not TOML.
  }
  toml::table* sim = root["sim"].as_table();
  if (sim == nullptr) sim = root.insert_or_assign("sim", toml::table{}).first->second.as_table();
  toml::table* assists = (*sim)["assists"].as_table();
  if (assists == nullptr) assists = sim->insert_or_assign("assists", toml::table{}).first->second.as_table();
  assists->insert_or_assign("abs", driven.sim.assists.abs);
  assists->insert_or_assign("traction_control", driven.sim.assists.traction_control);
  assists->insert_or_assign("stability_control", driven.sim.assists.stability_control);
  toml::table* gearbox = root["gearbox"].as_table();
  if (gearbox == nullptr) gearbox = root.insert_or_assign("gearbox", toml::table{}).first->second.as_table();
  gearbox->insert_or_assign("shift_map", driven.gearbox.shift_map);
  std::ostringstream out;
  out << root << '\n';
  return out.str();
}

}  // namespace

Replay sessionReplay(const GameSession& session, const SessionSource& source) {
  Replay r;
  r.track = source.track;
  r.track_hash = source.track_hash;
  r.car = source.car;
  r.car_toml = drivenCarToml(source.car_toml, session.settings());
  r.model = source.model;
  // One lap more than were completed, so that the re-simulation runs every recorded tick rather
  // than stopping at the last completed lap (runRace ends a race once its laps are done).
  r.laps = session.progress().lapsCompleted() + 1;
  r.cars = 1;
  r.tick_hz = static_cast<int>(std::lround(1.0 / session.tickS()));
  r.rolling_start = false;
  r.ending = ReplayEnding::Stopped;  // Saved on quitting, wherever the car was.
  r.driven_by_person = {session.playerIsPerson()};
  r.seed = source.seed;
  r.inputs = session.inputs();
  r.state_hash = session.stateHash();
  std::vector<double>& times = r.lap_times_s.emplace_back();
  for (const LapRecord& lap : session.progress().laps()) times.push_back(lap.time_s);
  return r;
}

}  // namespace redline
