#include "app/cli/replay_command.h"

#include <cmath>
#include <iostream>

#include "app/cli/race_json.h"
#include "app/game/replay_scene.h"
#include "app/cli/result_json.h"
#include "core/state_hash.h"
#include "sim/race/race.h"

namespace redline {
namespace {

int badInput(const Error& e) {
  std::cerr << "redline: " << e.message() << '\n';
  return kExitBadInput;
}

bool sameLapTimes(const RaceResult& r, const Replay& replay) {
  if (r.cars.size() != replay.lap_times_s.size()) return false;
  for (std::size_t i = 0; i < r.cars.size(); ++i) {
    const std::vector<LapRecord>& laps = r.cars[i].laps;
    if (laps.size() != replay.lap_times_s[i].size()) return false;
    for (std::size_t k = 0; k < laps.size(); ++k) {
      if (laps[k].time_s != replay.lap_times_s[i][k]) return false;
    }
  }
  return true;
}

}  // namespace

int runReplayCommand(const std::string& path, const CommonOptions& options) {
  const Result<ReplayScene> scene = loadReplayScene(path);
  if (!scene) return badInput(scene.error());
  const Replay& replay = scene.value().replay;
  const Track& track = scene.value().track;
  const CarSettings& car = scene.value().car;

  RaceOptions race;
  race.laps = replay.laps;
  race.cars = replay.cars;
  race.model = scene.value().model;
  race.tick_hz = replay.tick_hz;
  race.rolling_start = replay.rolling_start;
  race.driven_by_person = replay.driven_by_person;
  const std::size_t cars = static_cast<std::size_t>(replay.cars);
  race.input_source = [&replay, cars](std::int64_t tick, std::vector<DriverInput>& inputs) {
    if (tick >= replay.ticks()) return false;
    const auto first = replay.inputs.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(tick) * cars);
    inputs.assign(first, first + static_cast<std::ptrdiff_t>(cars));
    return true;
  };
  const RaceResult r = runRace(track, car, race);
  // The header must describe the inputs: a race run to its end re-simulates to its end on the
  // last recorded tick, and a stopped session's inputs run out before its race is over. A header
  // edited to say more laps (or fewer) than were driven fails one or the other.
  const std::int64_t ticks_run = std::llround(r.sim_seconds * replay.tick_hz);
  const bool over_at_last_tick = !r.inputs_ran_out && ticks_run == replay.ticks();
  if ((replay.ending == ReplayEnding::RaceOver && !over_at_last_tick) ||
      (replay.ending == ReplayEnding::Stopped && !r.inputs_ran_out)) {
    return badInput(Error{path, 0, "laps",
                          "a header that matches the recorded inputs (" + std::to_string(replay.ticks()) +
                              " ticks recorded of a race " +
                              (replay.ending == ReplayEnding::RaceOver ? "run to its end" : "stopped early") + ")",
                          std::to_string(replay.laps) + " laps, which the race " +
                              (r.inputs_ran_out ? "is not over after" : "ends before the inputs end in")});
  }

  const Json j = raceJson(r, replay.model);
  if (options.json) {
    std::cout << jsonLine(j) << '\n';
  } else {
    std::cout << "replay\n" << toText(j);
  }
  if (r.state_hash != replay.state_hash || !sameLapTimes(r, replay)) {
    std::cerr << "redline: " << path << ": the replay did not reproduce the recorded run (state_hash "
              << toHex64(r.state_hash) << ", recorded " << toHex64(replay.state_hash)
              << "); was it recorded by another build of Redline?\n";
    return kExitRuntime;
  }
  return kExitOk;
}

}  // namespace redline
