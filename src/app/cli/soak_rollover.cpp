#include "app/cli/soak_rollover.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <optional>
#include <random>
#include <utility>

#include "app/cli/car_selection.h"
#include "assets/data_paths.h"
#include "input/keyboard_ramp.h"
#include "sim/scenarios/steer_sequence_run.h"
#include "sim/scenarios/steer_sequence_trace.h"
#include "sim/simulation.h"

namespace redline {
namespace {
constexpr double kSteeringS = 3.0;     // Keys pressed for this long, then 2 s straight.
constexpr double kMinKmh = 60.0, kMaxKmh = 250.0;
constexpr double kMaxOffsetM = 2.0;    // Start up to this far either side of the centre line.
}  // namespace

std::vector<float> keyboardSteerSequence(std::uint64_t seed, int tick_hz, double duration_s,
                                         std::string* events_out) {
  std::mt19937_64 rng(seed);
  auto uniform = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
  // Key targets over time: a list of (until_s, target).
  std::vector<std::pair<double, int>> keys;
  std::string events;
  auto note = [&](const char* what, int dir, double s) {
    char text[48];
    std::snprintf(text, sizeof text, "%s%s %s %.2fs", events.empty() ? "" : ", ", what, dir < 0 ? "L" : "R", s);
    events += text;
  };
  double t = uniform(0.0, 0.5);
  keys.emplace_back(t, 0);
  while (t < duration_s) {
    const int dir = uniform(0, 1) < 0.5 ? -1 : 1;
    const double kind = uniform(0, 1);
    if (kind < 0.4) {  // A tap: a correction.
      const double s = uniform(0.05, 0.3);
      keys.emplace_back(t += s, dir);
      note("tap", dir, s);
    } else if (kind < 0.7) {  // A hold: a corner.
      const double s = uniform(0.3, 1.5);
      keys.emplace_back(t += s, dir);
      note("hold", dir, s);
    } else {  // A reversal: one way, then straight to the other (a swerve).
      const double a = uniform(0.1, 0.5), b = uniform(0.1, 0.6);
      keys.emplace_back(t += a, dir);
      keys.emplace_back(t += b, -dir);
      note("swerve", dir, a + b);
    }
    keys.emplace_back(t += uniform(0.0, 0.8), 0);  // Hands off between presses.
  }
  KeyboardControls controls{KeyboardRampSettings{}};
  const double dt = 1.0 / tick_hz;
  const std::size_t ticks = static_cast<std::size_t>(duration_s * tick_hz);
  std::vector<float> steer(ticks);
  std::size_t k = 0;
  for (std::size_t i = 0; i < ticks; ++i) {
    const double now = static_cast<double>(i) * dt;
    while (k + 1 < keys.size() && now >= keys[k].first) ++k;
    const int target = now < keys[k].first ? keys[k].second : 0;
    steer[i] = static_cast<float>(controls.steer.update(target, dt));
  }
  if (events_out) *events_out = events;
  return steer;
}

Json runSoakRollover(int sequences, std::uint64_t seed, const std::vector<std::string>& tracks,
                     const std::vector<Track>& built, const CarSettings& car, VehicleModel model,
                     int only, std::ostream* trace) {
  const ScenarioOptions scenario{.model = model};
  std::mt19937_64 rng(seed);
  Json j;
  j["test"] = "soak-rollover";
  j["car"] = car.id;
  j["model"] = modelName(model);
  j["sequences"] = sequences;
  j["seed"] = seed;
  if (only >= 0) j["only"] = only;
  j["tracks"] = tracks;
  int rollovers = 0, nan_resets = 0;
  double max_lift = 0, min_up = 1;
  Json worst, rolled = Json::array();
  std::vector<double> track_lift(built.size(), 0.0);
  for (int i = 0; i < sequences; ++i) {
    const std::size_t which = static_cast<std::size_t>(i) % built.size();
    const Track& track = built[which];
    SteerSequenceStart start;
    start.centerline_index = std::uniform_int_distribution<int>(0, track.centerline.size() - 1)(rng);
    start.offset_m = std::uniform_real_distribution<double>(-kMaxOffsetM, kMaxOffsetM)(rng);
    start.speed_kmh = std::uniform_real_distribution<double>(kMinKmh, kMaxKmh)(rng);
    const std::uint64_t keys_seed = rng();
    std::string events;
    const std::vector<float> steer = keyboardSteerSequence(keys_seed, scenario.tick_hz, kSteeringS, &events);
    if (only >= 0 && i != only) continue;
    SteerSequenceWatch watch;
    if (trace) {
      *trace << traceHeader() << '\n';
      watch = [trace](Simulation& sim, std::size_t tick) { *trace << traceTick(sim, tick) << '\n'; };
    }
    const SteerSequenceRun run = runSteerSequence(track, car, scenario, start, steer, 2.0, watch);
    nan_resets += run.nan_resets;
    min_up = std::min(min_up, run.min_up_z);
    track_lift[which] = std::max(track_lift[which], run.max_wheel_lift_mm);
    Json about = {{"sequence", i},          {"track", tracks[which]},
                  {"centerline_index", start.centerline_index},
                  {"speed_kmh", rounded(start.speed_kmh, 1)},
                  {"keys", events},         {"max_wheel_lift_mm", rounded(run.max_wheel_lift_mm, 1)},
                  {"min_up_z", rounded(run.min_up_z)}};
    if (run.max_wheel_lift_mm > max_lift || worst.is_null()) {
      max_lift = run.max_wheel_lift_mm;
      worst = about;
    }
    if (run.rolled) {
      ++rollovers;
      rolled.push_back(about);
    }
  }
  j["rollovers"] = rollovers;
  j["rolled"] = rollovers > 0;
  j["max_wheel_lift_mm"] = rounded(max_lift, 1);
  Json per_track;
  for (std::size_t t = 0; t < built.size(); ++t) per_track[tracks[t]] = rounded(track_lift[t], 1);
  j["max_wheel_lift_mm_by_track"] = per_track;
  j["min_up_z"] = rounded(min_up);
  j["nan_resets"] = nan_resets;
  j["worst_lift"] = worst;
  j["rolled_sequences"] = rolled;
  return j;
}

int runSoakRolloverCommand(int sequences, const CommonOptions& options, int only,
                           const std::string& trace_path) {
  if (only >= sequences) {
    std::cerr << "redline: --only " << only << ": expected a sequence below --sequences (" << sequences << ")\n";
    return kExitBadInput;
  }
  const std::optional<ModelAndCar> selected = loadModelAndCarOrReport(options);
  if (!selected) return kExitBadInput;
  std::vector<std::string> tracks;
  if (options.track.empty()) {
    tracks = shippedTracks();
  } else {
    tracks.push_back(options.track);
  }
  std::vector<Track> built;
  for (const std::string& name : tracks) {
    Result<Track> track = loadSelectedTrack(name);
    if (!track) {
      std::cerr << "redline: " << track.error().message() << '\n';
      return kExitBadInput;
    }
    built.push_back(std::move(track.value()));
  }
  std::ofstream trace;
  if (!trace_path.empty()) {
    trace.open(trace_path);
    if (!trace) {
      std::cerr << "redline: --trace " << trace_path << ": expected a file that can be written\n";
      return kExitBadInput;
    }
  }
  const Json result = runSoakRollover(sequences, options.seed, tracks, built, selected->car, selected->model,
                                      only, trace_path.empty() ? nullptr : &trace);
  if (options.json) {
    std::cout << jsonLine(result) << '\n';
  } else {
    std::cout << "soak-rollover\n" << toText(result);
  }
  return kExitOk;
}

}  // namespace redline
