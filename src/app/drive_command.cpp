#include "app/drive_command.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <system_error>

#include "app/car_selection.h"
#include "app/result_json.h"
#include "core/state_hash.h"
#include "sim/race/race.h"

namespace redline {
namespace {

Json round3(double v) { return std::round(v * 1000) / 1000; }

Json carJson(const CarRaceResult& c) {
  Json j;
  Json laps = Json::array();
  for (const LapRecord& lap : c.laps) {
    Json sectors = Json::array();
    for (double s : lap.sector_times_s) sectors.push_back(round3(s));
    laps.push_back({{"lap", lap.lap}, {"time_s", round3(lap.time_s)}, {"sectors_s", sectors}});
  }
  j["laps"] = laps;
  j["best_lap_s"] = c.best_lap_s ? round3(*c.best_lap_s) : Json(nullptr);
  j["distance_m"] = std::round(c.distance_m * 10) / 10;
  j["max_speed_kmh"] = std::round(c.max_speed_kmh * 10) / 10;
  j["wall_hits"] = c.wall_hits;
  j["car_contacts"] = c.car_contacts;
  j["wrong_way_events"] = c.wrong_way_events;
  j["resets"] = c.resets;
  j["finished"] = c.finished;
  return j;
}

// The CSV of shared/CLI.md, written to a temporary name and renamed into place.
Result<bool> writeTelemetry(const std::string& path, const std::vector<TelemetrySample>& rows) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::trunc);
    out << "t_s,lap,distance_m,speed_kmh,rpm,gear,throttle,brake,steer,lat_g,long_g,"
           "lap_distance_m,x_m,y_m,z_m,wrong_way\n";
    char line[256];
    for (const TelemetrySample& r : rows) {
      std::snprintf(line, sizeof line,
                    "%.4f,%d,%.2f,%.2f,%.0f,%d,%.3f,%.3f,%.3f,%.3f,%.3f,%.2f,%.2f,%.2f,%.2f,%d\n",
                    r.t_s, r.lap, r.distance_m, r.speed_kmh, r.rpm, r.gear, r.throttle, r.brake,
                    r.steer, r.lat_g, r.long_g, r.lap_distance_m, r.x_m, r.y_m, r.z_m,
                    r.wrong_way ? 1 : 0);
      out << line;
    }
    if (!out) return Error{path, 0, "--telemetry", "a writable file", "a write error"};
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) return Error{path, 0, "--telemetry", "a writable file", ec.message()};
  return true;
}

}  // namespace

int runDriveCommand(const DriveOptions& drive, const CommonOptions& options) {
  const Result<VehicleModel> model = selectedModel(options);
  const Result<CarSettings> car = model ? loadSelectedCar(options) : Result<CarSettings>(model.error());
  const Result<Track> track = car ? loadSelectedTrack(options.track) : Result<Track>(car.error());
  if (!track) {
    std::cerr << "redline: " << track.error().message() << '\n';
    return kExitBadInput;
  }
  RaceOptions race;
  race.laps = drive.laps;
  race.cars = drive.cars;
  race.model = model.value();
  if (!drive.telemetry.empty()) race.telemetry_every_ticks = 4;  // 60 Hz at 240 Hz.
  const RaceResult r = runRace(track.value(), car.value(), race);
  if (!drive.telemetry.empty()) {
    if (const Result<bool> w = writeTelemetry(drive.telemetry, r.telemetry); !w) {
      std::cerr << "redline: " << w.error().message() << '\n';
      return kExitBadInput;
    }
  }

  Json j;
  j["track"] = r.track;
  j["model"] = modelName(model.value());
  const Json first = carJson(r.cars.front());
  for (const auto& [key, value] : first.items()) j[key] = value;
  j["sim_seconds"] = round3(r.sim_seconds);
  j["state_hash"] = toHex64(r.state_hash);
  if (drive.cars > 1) {
    Json cars = Json::array();
    for (const CarRaceResult& c : r.cars) cars.push_back(carJson(c));
    j["cars"] = cars;
  }
  if (options.json) {
    std::cout << j.dump() << '\n';
  } else {
    std::cout << "drive\n" << toText(j);
  }
  return kExitOk;
}

}  // namespace redline
