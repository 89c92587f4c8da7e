#include "app/replay_command.h"

#include <iostream>

#include "app/race_json.h"
#include "app/replay_scene.h"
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
  const std::size_t cars = static_cast<std::size_t>(replay.cars);
  race.input_source = [&replay, cars](std::int64_t tick, std::vector<DriverInput>& inputs) {
    if (tick >= replay.ticks()) return false;
    const auto first = replay.inputs.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(tick) * cars);
    inputs.assign(first, first + static_cast<std::ptrdiff_t>(cars));
    return true;
  };
  const RaceResult r = runRace(track, car, race);

  const Json j = raceJson(r, replay.model);
  if (options.json) {
    std::cout << j.dump() << '\n';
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
