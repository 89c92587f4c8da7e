#include "app/replay_command.h"

#include <iostream>

#include "app/car_selection.h"
#include "app/race_json.h"
#include "assets/car_loader.h"
#include "assets/records/atomic_write.h"
#include "assets/records/content_hash.h"
#include "assets/records/replay_file.h"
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
  const Result<Replay> read = readReplayFile(path);
  if (!read) return badInput(read.error());
  const Replay& replay = read.value();
  const std::optional<VehicleModel> model = parseVehicleModel(replay.model);
  if (!model) {
    return badInput(Error{path, 0, "model", "one of: " + vehicleModelChoices(), "'" + replay.model + "'"});
  }
  // The replay's own copy of the car file: the setup that was driven, whatever the file says now.
  const Result<CarSettings> car = parseCarToml(replay.car_toml, path + " (its car, " + replay.car + ")");
  if (!car) return badInput(car.error());
  const std::filesystem::path spec_path = selectedTrackPath(replay.track);
  const Result<std::string> spec = readWholeFile(spec_path, "the track spec the replay was recorded on");
  if (!spec) return badInput(spec.error());
  if (const std::uint64_t now = contentHash(spec.value()); now != replay.track_hash) {
    return badInput(Error{spec_path.string(), 0, "track",
                          "the track spec " + path + " was recorded on (hash " +
                              toHex64(replay.track_hash) + ")",
                          "a spec that has changed since (hash " + toHex64(now) + ")"});
  }
  const Result<Track> track = loadSelectedTrack(replay.track);
  if (!track) return badInput(track.error());

  RaceOptions race;
  race.laps = replay.laps;
  race.cars = replay.cars;
  race.model = *model;
  race.tick_hz = replay.tick_hz;
  race.rolling_start = replay.rolling_start;
  const std::size_t cars = static_cast<std::size_t>(replay.cars);
  race.input_source = [&replay, cars](std::int64_t tick, std::vector<DriverInput>& inputs) {
    if (tick >= replay.ticks()) return false;
    const auto first = replay.inputs.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(tick) * cars);
    inputs.assign(first, first + static_cast<std::ptrdiff_t>(cars));
    return true;
  };
  const RaceResult r = runRace(track.value(), car.value(), race);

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
