#include "app/cli/drive_command.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <system_error>

#include "app/cli/bad_input.h"
#include "app/cli/car_selection.h"
#include "app/cli/ffb_log.h"
#include "app/net/board_submitter.h"
#include "app/records/lap_recorder.h"
#include "app/cli/race_json.h"
#include "app/cli/race_results_text.h"
#include "app/records/records_path.h"
#include "app/scr/scr_drive_command.h"
#include "app/cli/result_json.h"
#include "assets/io/regular_file.h"
#include "assets/records/content_hash.h"
#include "assets/records/driver_name.h"
#include "assets/records/lap_store.h"
#include "assets/records/replay_file.h"
#include "sim/ai/difficulty.h"
#include "sim/race/field_names.h"
#include "sim/race/race.h"

namespace redline {
namespace {

// The CSV of shared/CLI.md, written to a temporary name and renamed into place.
Result<bool> writeTelemetry(const std::string& path, const std::vector<TelemetrySample>& rows) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::trunc);
    out << "t_s,lap,distance_m,speed_kmh,rpm,gear,throttle,brake,steer,lat_g,long_g,"
           "lap_distance_m,x_m,y_m,z_m,wrong_way,offset_m,line_offset_m,plan_kmh,half_width_m,wall\n";
    char line[256];
    for (const TelemetrySample& r : rows) {
      std::snprintf(line, sizeof line,
                    "%.4f,%d,%.2f,%.2f,%.0f,%d,%.3f,%.3f,%.3f,%.3f,%.3f,%.2f,%.2f,%.2f,%.2f,%d,%.3f,%.3f,%.2f,%.3f,%d\n",
                    r.t_s, r.lap, r.distance_m, r.speed_kmh, r.rpm, r.gear, r.throttle, r.brake,
                    r.steer, r.lat_g, r.long_g, r.lap_distance_m, r.x_m, r.y_m, r.z_m,
                    r.wrong_way ? 1 : 0, r.offset_m, r.line_offset_m, r.plan_kmh, r.half_width_m, r.touching_wall ? 1 : 0);
      out << line;
    }
    if (!out) return Error{path, 0, "--telemetry", "a writable file", "a write error"};
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) return Error{path, 0, "--telemetry", "a writable file", ec.message()};
  return true;
}

// An output path (--record, --ffb-log) whose folder is missing would only fail after the race;
// say so before it.
std::optional<Error> unwritableOutputPath(const std::string& record, const std::string& key) {
  const std::filesystem::path path(record);
  const std::filesystem::path dir = path.has_parent_path() ? path.parent_path() : ".";
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) {
    return Error{record, 0, key, "a file path in an existing directory", "no directory " + dir.string()};
  }
  if (std::filesystem::is_directory(path, ec)) {
    return Error{record, 0, key, "a file path", "a directory"};
  }
  return std::nullopt;
}

}  // namespace

RaceOptions driveRaceOptions(const DriveOptions& drive, VehicleModel model, Difficulty difficulty, std::uint64_t seed) {
  RaceOptions race;
  race.laps = drive.laps;
  race.cars = drive.cars;
  race.model = model;
  race.ai = aiSettingsFor(difficulty);
  if (drive.standing_start) {
    race.rolling_start = false;
    RaceControlSettings rules;
    rules.seed = seed;  // The lights' hold.
    race.race_control = rules;
  }
  return race;
}

int runDriveCommand(const DriveOptions& drive, const CommonOptions& options) {
  if (drive.driver == "scr") return runScrDriveCommand(drive, options);
  const Result<VehicleModel> model = selectedModel(options);
  if (!model) return badInput(model.error());
  const Result<SelectedCar> car = loadSelectedCarWithSource(options);
  if (!car) return badInput(car.error());
  const Result<Track> track = loadSelectedTrack(options.track);
  if (!track) return badInput(track.error());
  const Result<std::string> name = validDriverName(drive.name);
  if (!name) return badInput(name.error());
  const std::optional<Difficulty> difficulty = difficultyFromName(drive.difficulty);
  if (!difficulty) {
    return badInput(Error{"", 0, "--difficulty", difficultyNamesExpected(), "'" + drive.difficulty + "'"});
  }
  if (!drive.record.empty()) {
    if (const std::optional<Error> e = unwritableOutputPath(drive.record, "--record")) return badInput(*e);
  }
  std::optional<ServerAddress> board_server;
  if (!drive.server.empty()) {
    // A lap is submitted with its replay, which holds no race rules (as --record).
    if (drive.standing_start) {
      return badInput(Error{"", 0, "--server", "no --server with --standing-start (a replay holds no race rules)", drive.server});
    }
    const Result<ServerAddress> address = parseServerAddress(drive.server, "--server");
    if (!address) return badInput(address.error());
    board_server = address.value();
  }
  if (!drive.ffb_log.empty()) {
    if (const std::optional<Error> e = unwritableOutputPath(drive.ffb_log, "--ffb-log")) return badInput(*e);
  }
  // The records are opened before the race, so a bad --db costs no race.
  const Result<std::filesystem::path> db_path = recordsDatabasePath(drive.db, true);
  if (!db_path) return badInput(db_path.error());
  Result<LapStore> store = LapStore::open(db_path.value(), LapStore::Mode::CreateIfMissing, "--db");
  if (!store) return badInput(store.error());

  const std::string model_name = modelName(model.value());
  LapRecorder recorder(store.value(), RunIdentity{name.value(), car.value().id, model_name,
                                                  car.value().setup_hash, car.value().modified,
                                                  track.value().name});
  RaceOptions race = driveRaceOptions(drive, model.value(), *difficulty, options.seed);
  if (drive.standing_start) {
    // Race control names every car not named here with fieldName(), as this always named them.
    if (drive.name != kDefaultDriverName) race.names = {name.value()};
  }
  if (!drive.telemetry.empty()) race.telemetry_every_ticks = 4;  // 60 Hz at 240 Hz.
  if (drive.telemetry_car > drive.cars) {
    return badInput(Error{"", 0, "--telemetry-car", "a car of the race, 1 to --cars", std::to_string(drive.telemetry_car)});
  }
  race.telemetry_car = drive.telemetry_car - 1;
  race.on_lap = [&recorder](int i, const LapRecord& lap, const CarRaceResult& so_far) {
    recorder.onLap(i, lap, so_far);
  };

  // The feedback model runs on every tick (its jolts and rumble need each one); the log keeps
  // 60 Hz like --telemetry.
  FeedbackLog ffb(1.0 / race.tick_hz, 4);
  if (drive.feedback == "falcon-sim") ffb.addSimulatedFalcon();
  if (!drive.ffb_log.empty()) {
    race.on_first_car = [&ffb](double t_s, const VehicleState& state, bool in_contact) {
      ffb.onTick(t_s, state, in_contact);
    };
  }

  Replay replay;
  if (!drive.record.empty() || board_server) {
    replay.track = options.track;
    const Result<std::string> spec = readWholeFile(selectedTrackPath(options.track), "a track spec");
    replay.track_hash = spec ? contentHash(spec.value()) : 0;
    replay.car = options.car;
    replay.car_toml = car.value().toml;
    replay.model = model_name;
    replay.laps = race.laps;
    replay.cars = race.cars;
    replay.tick_hz = race.tick_hz;
    replay.rolling_start = race.rolling_start;
    replay.seed = options.seed;
    // Format 4: the rules a standing start was run to and its drivers' names, and the level
    // the field drove at, so `redline replay` runs the same race to the same end.
    replay.race_control = race.race_control;
    if (race.race_control) {
      for (int i = 0; i < race.cars; ++i) {
        const auto k = static_cast<std::size_t>(i);
        replay.names.push_back(k < race.names.size() ? race.names[k] : fieldName(i));
      }
    }
    replay.field_ai = ReplayAi{*difficulty, race.ai.grip_margin};
    race.on_inputs = [&replay](std::int64_t, const std::vector<DriverInput>& inputs) {
      replay.inputs.insert(replay.inputs.end(), inputs.begin(), inputs.end());
    };
  }

  const RaceResult r = runRace(track.value(), car.value().settings, race);
  if (!drive.telemetry.empty()) {
    if (const Result<bool> w = writeTelemetry(drive.telemetry, r.telemetry); !w) return badInput(w.error());
  }
  if (!drive.ffb_log.empty()) {
    if (const Result<bool> w = writeFeedbackLog(drive.ffb_log, ffb.rows()); !w) return badInput(w.error());
  }
  if (!drive.record.empty() || board_server) {
    replay.state_hash = r.state_hash;
    for (const CarRaceResult& c : r.cars) {
      std::vector<double>& times = replay.lap_times_s.emplace_back();
      for (const LapRecord& lap : c.laps) times.push_back(lap.time_s);
    }
  }
  if (!drive.record.empty()) {
    if (const Result<bool> w = writeReplayFile(drive.record, replay); !w) return badInput(w.error());
  }

  Json j = raceJson(r, model_name);
  if (board_server) {
    // Every lap of the first car, each with the whole run's replay: the server re-simulates the
    // run and takes the lap it is told, or refuses it and says why (a lap with a reset, say).
    BoardSubmitter submitter(*board_server);
    const std::vector<LapRecord>& laps = r.cars.at(0).laps;
    for (const LapRecord& lap : laps) submitter.submit(name.value(), replay, lap.lap, lap.time_s, !car.value().modified);
    submitter.drain(120);
    for (const std::string& line : submitter.takeNotes()) std::cerr << "redline: " << line << '\n';
    const BoardSubmitterCounts n = submitter.counts();
    j["board"] = {{"submitted", n.submitted}, {"accepted", n.accepted}, {"refused", n.refused}, {"failed", n.failed}};
  }
  if (options.json) {
    std::cout << jsonLine(j) << '\n';
  } else {
    std::cout << "drive\n" << toText(j);
    if (r.race) std::cout << raceResultsText(*r.race);
  }
  if (recorder.error()) {
    // The race ran; its laps from the failure on are not in the records. Not the user's input.
    std::cerr << "redline: a lap could not be stored (" << recorder.committed()
              << " were before it): " << recorder.error()->message() << '\n';
    return kExitRuntime;
  }
  return kExitOk;
}

}  // namespace redline
