#include "app/scr/scr_bench.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <vector>

#include "app/cli/car_selection.h"
#include "app/cli/result_json.h"
#include "app/scr/scr_builtin_client.h"
#include "app/scr/scr_race.h"
#include "core/state_hash.h"

namespace redline {
namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double roundedTo(double v, double scale) { return std::round(v * scale) / scale; }

}  // namespace

int runScrBench(const BenchOptions& bench, const CommonOptions& options) {
  auto bad = [](const Error& e) {
    std::cerr << "redline: " << e.message() << '\n';
    return kExitBadInput;
  };
  const Result<VehicleModel> model = selectedModel(options);
  if (!model) return bad(model.error());
  const Result<CarSettings> car = loadSelectedCar(options);
  if (!car) return bad(car.error());
  const Result<Track> track = loadSelectedTrack(options.track);
  if (!track) return bad(track.error());
  RaceOptions race;
  race.laps = bench.laps;
  race.cars = bench.cars;
  race.model = model.value();
  ScrServerOptions server;
  server.port = bench.port;
  server.clients = 1;
  server.connect_timeout_ms = 10000;

  std::vector<double> steps_per_s, factor, sensors_us, answers_us, sim_us;
  std::int64_t steps = 0;
  double sim_s = 0;
  std::uint64_t hash = 0;
  int step_ms = 0;
  for (int round = 0; round < bench.rounds; ++round) {
    ScrBuiltinClientOptions client;
    client.server_port = server.port;
    client.give_up_ms = 10000;
    ScrBuiltinClient c(client);
    const Result<ScrRaceResult> r = runScrRace(track.value(), car.value(), race, server);
    if (!r) return bad(r.error());
    c.join();
    const ScrRaceResult& res = r.value();
    if (res.clients.empty() || !res.clients[0].identified || res.clients[0].missed_answers > 0) {
      std::cerr << "redline: bench --scr: the built-in client did not answer every step\n";
      return kExitRuntime;
    }
    steps_per_s.push_back(static_cast<double>(res.control_steps) / res.race_wall_s);
    factor.push_back(res.race.sim_seconds / res.race_wall_s);
    const double per_step_us = 1e6 / static_cast<double>(std::max<std::int64_t>(1, res.control_steps));
    sensors_us.push_back(res.sensors_wall_s * per_step_us);
    answers_us.push_back(res.answers_wall_s * per_step_us);
    sim_us.push_back(res.sim_wall_s * per_step_us);
    steps = res.control_steps;
    step_ms = res.step_ms;
    sim_s = res.race.sim_seconds;
    hash = res.race.state_hash;
  }
  Json j;
  j["control_steps_per_s"] = std::round(median(steps_per_s));
  j["realtime_factor"] = roundedTo(median(factor), 10);
  // Where a step's wall time goes (µs): the sensors read and sent, the wait for the answer (the
  // round trip through the kernel and the client's thread), the sim's 4.8 ticks.
  Json split;
  split["sensors"] = roundedTo(median(sensors_us), 10);
  split["answer"] = roundedTo(median(answers_us), 10);
  split["sim"] = roundedTo(median(sim_us), 10);
  j["split_us_per_step"] = split;
  Json rounds = Json::array();
  for (double f : factor) rounds.push_back(roundedTo(f, 10));
  j["rounds_realtime_factor"] = rounds;
  j["control_steps_per_round"] = steps;
  j["sim_seconds_per_round"] = roundedTo(sim_s, 1e3);
  j["step_ms"] = step_ms;  // What the race ran: ControlStep's step (sim/sensors/control_step.h).
  j["clients"] = 1;
  j["cars"] = bench.cars;
  j["laps"] = bench.laps;
  j["track"] = track.value().name;
  j["model"] = modelName(model.value());
  j["rounds"] = bench.rounds;
  j["port"] = server.port;
  j["client"] = "built-in (a thread of this process, UDP on 127.0.0.1, answering at once)";
  j["state_hash"] = toHex64(hash);  // The same race every round: lockstep.
  if (options.json) {
    std::cout << jsonLine(j) << '\n';
  } else {
    std::cout << "bench --scr\n" << toText(j);
  }
  return kExitOk;
}

}  // namespace redline
