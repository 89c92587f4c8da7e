#include "app/game/session_replay.h"

#include <algorithm>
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
  const FieldOptions& field = session.fieldOptions();
  Replay r;
  r.track = source.track;
  r.track_hash = source.track_hash;
  r.car = source.car;
  r.car_toml = drivenCarToml(source.car_toml, session.settings());
  r.model = source.model;
  r.cars = static_cast<int>(session.cars());
  r.tick_hz = static_cast<int>(std::lround(1.0 / session.tickS()));
  r.rolling_start = field.rolling_start;
  r.seed = source.seed;
  r.player = static_cast<int>(session.playerIndex());
  for (std::size_t i = 0; i < session.cars(); ++i) {
    r.driven_by_person.push_back(i < field.driven_by_person.size() && field.driven_by_person[i]);
  }
  r.inputs = session.fieldInputs();
  const RaceControl* race = session.race();
  // A race ended by race control is saved as it ended (its inputs stop on the tick it was
  // Done); otherwise it was stopped wherever the cars were.
  const bool done = race != nullptr && session.raceDone();
  r.ending = done ? ReplayEnding::RaceOver : ReplayEnding::Stopped;
  r.state_hash = done ? session.doneStateHash() : session.stateHash();
  const std::vector<CarRaceResult> results = done ? session.doneResults() : session.field().results();
  if (race != nullptr) {
    r.laps = race->settings().laps;
    r.race_control = race->settings();
    for (std::size_t i = 0; i < session.cars(); ++i) r.names.push_back(session.carName(i));
    // The player who quit is a DNF in the game; the replay says where, so it is one there too.
    const std::vector<std::int64_t>& retired = session.field().retireTicks();
    if (std::any_of(retired.begin(), retired.end(), [](std::int64_t t) { return t >= 0; })) r.retire_tick = retired;
  } else {
    // One lap more than any car completed, so that the re-simulation runs every recorded tick
    // rather than stopping at the last completed lap (runRace ends a race once its laps are done).
    int most = 0;
    for (const CarRaceResult& c : results) most = std::max(most, static_cast<int>(c.laps.size()));
    r.laps = most + 1;
  }
  // The AI each car was given, as the field was made (the player's car keeps the default).
  r.field_ai = ReplayAi{Difficulty::Pro, field.ai.grip_margin};
  for (std::size_t i = 0; i < field.ai_per_car.size(); ++i) {
    r.car_ai.push_back(ReplayAi{session.aiLevels()[i], field.ai_per_car[i].grip_margin});
  }
  for (const CarRaceResult& c : results) {
    std::vector<double>& times = r.lap_times_s.emplace_back();
    for (const LapRecord& lap : c.laps) times.push_back(lap.time_s);
  }
  return r;
}

}  // namespace redline
