#include "app/cli/track_laptime_command.h"

#include <cmath>
#include <iostream>
#include <string>

#include "app/cli/car_selection.h"
#include "app/cli/laptime_trace.h"
#include "app/cli/result_json.h"
#include "core/units.h"
#include "sim/ai/racing_line.h"
#include "sim/laptime/laptime_solver.h"
#include "sim/laptime/wheel_drive.h"

namespace redline {
namespace {

int reportBadInput(const Error& e) {
  std::cerr << "redline: " << e.message() << '\n';
  return kExitBadInput;
}

// The line the lap is driven on. By default the racing line lets the car's edge meet the road's
// edge: its centre keeps half the body's width from the edge, the closest a car on the road can be.
LapPath pathFor(const Track& track, bool racing, double edge_margin_m) {
  if (!racing) return lapPathFromCenterline(track.centerline);
  const RacingLine line = computeRacingLine(track.centerline, edge_margin_m);
  return lapPathFromRacingLine(line, track.centerline);
}

// Each sector's time: the lap cut into `sectors` equal runs of points (the centre line's points
// are evenly spaced and the racing line's follow them one for one).
Json sectorTimes(const LapTimeResult& lap, int sectors) {
  Json out = Json::array();
  const int n = static_cast<int>(lap.elapsed_s.size());
  double previous = 0;
  for (int s = 1; s <= sectors; ++s) {
    const double at = s == sectors ? lap.lap_time_s : lap.elapsed_s[static_cast<std::size_t>(s * n / sectors)];
    out.push_back({{"sector", s}, {"time_s", rounded(at - previous)}});
    previous = at;
  }
  return out;
}

}  // namespace

int runTrackLaptime(const LaptimeOptions& laptime, const CommonOptions& options) {
  const std::string& line = laptime.line;
  if (line != "racing" && line != "centre") {
    return reportBadInput(Error{"", 0, "--line", "racing or centre", "'" + line + "'"});
  }
  if (laptime.edge_margin_m && !(*laptime.edge_margin_m >= 0 && std::isfinite(*laptime.edge_margin_m))) {
    return reportBadInput(Error{"", 0, "--edge-margin-m", "a distance >= 0 (m)", std::to_string(*laptime.edge_margin_m)});
  }
  const Result<VehicleModel> model = selectedModel(options);
  if (!model) return reportBadInput(model.error());
  const Result<CarSettings> car = loadSelectedCar(options);
  if (!car) return reportBadInput(car.error());
  const Result<Track> track = loadSelectedTrack(laptime.track.empty() ? options.track : laptime.track);
  if (!track) return reportBadInput(track.error());

  const LapTimeCar sim_car = lapTimeCarFor(car.value(), model.value());
  const double margin_m = laptime.edge_margin_m.value_or(0.5 * car.value().chassis.body_width_m);
  const LapPath path = pathFor(track.value(), line == "racing", margin_m);
  const Result<LapTimeResult> lap = simulateLap(path, sim_car);
  if (!lap) return reportBadInput(lap.error());
  const LapTimeResult& r = lap.value();
  if (!laptime.trace.empty()) {
    if (const Result<bool> w = writeLaptimeTrace(laptime.trace, path, sim_car, r); !w) return reportBadInput(w.error());
  }
  const TopSpeed top = flatTopSpeed(sim_car);

  Json j;
  j["track"] = track.value().name;
  j["car"] = car.value().id;
  j["model"] = modelName(model.value());
  j["line"] = line;
  if (line == "racing") j["edge_margin_m"] = rounded(margin_m);
  j["lap_time_s"] = rounded(r.lap_time_s);
  j["length_m"] = rounded(r.length_m, 1);
  j["max_speed_kmh"] = rounded(units::mpsToKmh(r.max_speed_mps), 1);
  j["min_speed_kmh"] = rounded(units::mpsToKmh(r.min_speed_mps), 1);
  j["mean_speed_kmh"] = rounded(units::mpsToKmh(r.length_m / r.lap_time_s), 1);
  j["mu"] = rounded(sim_car.mu);
  j["flat_top_speed_kmh"] = rounded(units::mpsToKmh(top.speed_mps), 1);
  j["flat_top_speed_limit"] = top.rev_limited ? "rev_limit" : "drag";
  j["corner_limited_share"] = rounded(r.corner_share);
  j["power_limited_share"] = rounded(r.power_share);
  j["traction_limited_share"] = rounded(r.traction_share);
  j["brake_limited_share"] = rounded(r.brake_share);
  j["rev_limited_share"] = rounded(r.rev_limit_share);
  j["sectors"] = sectorTimes(r, std::max(1, track.value().sectors));
  if (options.json) {
    std::cout << jsonLine(j) << '\n';
  } else {
    std::cout << "track laptime\n" << toText(j);
  }
  return kExitOk;
}

}  // namespace redline
