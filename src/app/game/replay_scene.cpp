#include "app/game/replay_scene.h"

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

}  // namespace redline
