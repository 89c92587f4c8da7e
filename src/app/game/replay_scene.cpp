#include "app/game/replay_scene.h"

#include <cmath>

#include "app/cli/car_selection.h"
#include "assets/car_loader.h"
#include "assets/io/regular_file.h"
#include "assets/records/content_hash.h"
#include "assets/records/replay_file.h"
#include "core/state_hash.h"

namespace redline {

Result<ReplayScene> loadReplayScene(const std::string& path) {
  Result<Replay> read = readReplayFile(path);
  if (!read) return read.error();
  const Replay& replay = read.value();
  const std::optional<VehicleModel> model = parseVehicleModel(replay.model);
  if (!model) return Error{path, 0, "model", "one of: " + vehicleModelChoices(), "'" + replay.model + "'"};
  // The replay's own copy of the car file: the setup that was driven, whatever the file says now.
  Result<CarSettings> car = parseCarToml(replay.car_toml, path + " (its car, " + replay.car + ")");
  if (!car) return car.error();
  const std::filesystem::path spec_path = selectedTrackPath(replay.track);
  const Result<std::string> spec = readWholeFile(spec_path, "the track spec the replay was recorded on");
  if (!spec) return spec.error();
  if (const std::uint64_t now = contentHash(spec.value()); now != replay.track_hash) {
    return Error{spec_path.string(), 0, "track",
                 "the track spec " + path + " was recorded on (hash " + toHex64(replay.track_hash) + ")",
                 "a spec that has changed since (hash " + toHex64(now) + ")"};
  }
  Result<Track> track = loadSelectedTrack(replay.track);
  if (!track) return track.error();
  return ReplayScene{std::move(read.value()), std::move(car.value()), *model, std::move(track.value())};
}

AiDriverSettings replayAiSettings(const ReplayAi& ai) {
  AiDriverSettings s = aiSettingsFor(ai.level);
  s.grip_margin = ai.grip_margin;
  return s;
}

RaceOptions replayRaceOptions(const Replay& replay, VehicleModel model) {
  RaceOptions race;
  race.laps = replay.laps;
  race.cars = replay.cars;
  race.model = model;
  race.tick_hz = replay.tick_hz;
  race.rolling_start = replay.rolling_start;
  race.driven_by_person = replay.driven_by_person;
  race.race_control = replay.race_control;  // Its laps and start are the header's (race_field.h).
  race.names = replay.names;
  race.retire_at_tick = replay.retire_tick;  // The player who quit is out where they quit.
  race.ai = replayAiSettings(replay.field_ai);
  for (const ReplayAi& ai : replay.car_ai) race.ai_per_car.push_back(replayAiSettings(ai));
  return race;
}

RaceOptions replayedRaceOptions(const Replay& replay, VehicleModel model) {
  RaceOptions race = replayRaceOptions(replay, model);
  const std::size_t cars = static_cast<std::size_t>(replay.cars);
  race.input_source = [&replay, cars](std::int64_t tick, std::vector<DriverInput>& inputs) {
    if (tick >= replay.ticks()) return false;
    const auto first = replay.inputs.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(tick) * cars);
    inputs.assign(first, first + static_cast<std::ptrdiff_t>(cars));
    return true;
  };
  return race;
}

std::optional<Error> headerMismatch(const Replay& replay, const RaceResult& run, const std::string& path) {
  const std::int64_t ticks_run = std::llround(run.sim_seconds * replay.tick_hz);
  const bool over_at_last_tick = !run.inputs_ran_out && ticks_run == replay.ticks();
  if ((replay.ending == ReplayEnding::RaceOver && over_at_last_tick) ||
      (replay.ending == ReplayEnding::Stopped && run.inputs_ran_out) || replay.ending == ReplayEnding::Unknown) {
    return std::nullopt;
  }
  return Error{path, 0, "laps",
               "a header that matches the recorded inputs (" + std::to_string(replay.ticks()) + " ticks recorded of a race " +
                   (replay.ending == ReplayEnding::RaceOver ? "run to its end" : "stopped early") + ")",
               std::to_string(replay.laps) + " laps, which the race " +
                   (run.inputs_ran_out ? "is not over after" : "ends before the inputs end in")};
}

}  // namespace redline
