#include "app/cli/bench_command.h"

#include <algorithm>
#include <chrono>
#include <iostream>
#include <memory>
#include <vector>

#include "app/cli/car_selection.h"
#include "app/cli/result_json.h"
#include "sim/scenarios/bench_scene.h"
#include "sim/simulation.h"

namespace redline {
namespace {

// Wall time (µs) per tick of `scene` over `ticks` ticks, after a short warm-up.
double timeScene(BenchScene& scene, std::int64_t ticks, double& sink) {
  for (int i = 0; i < scene.tickHz() / 4; ++i) scene.step();
  const auto start = std::chrono::steady_clock::now();
  for (std::int64_t i = 0; i < ticks; ++i) scene.step();
  const auto end = std::chrono::steady_clock::now();
  sink += scene.checksum();
  return std::chrono::duration<double, std::micro>(end - start).count() /
         static_cast<double>(ticks);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

int runBenchCommand(const BenchOptions& bench, const CommonOptions& options) {
  const Result<VehicleModel> model = selectedModel(options);
  const Result<CarSettings> car = model ? loadSelectedCar(options) : Result<CarSettings>(model.error());
  if (!car) {
    std::cerr << "redline: " << car.error().message() << '\n';
    return kExitBadInput;
  }
  const int hz = kDefaultTickHz;
  const auto ticks = static_cast<std::int64_t>(bench.seconds * hz);
  std::vector<double> ours, baseline;
  double sink = 0;
  // Alternate the two so that machine noise hits both alike; report medians.
  for (int round = 0; round < bench.rounds; ++round) {
    auto a = makeRedlineBenchScene(car.value(), model.value(), bench.cars, hz);
    ours.push_back(timeScene(*a, ticks, sink));
    auto b = makeBaselineBenchScene(car.value(), bench.cars, hz);
    baseline.push_back(timeScene(*b, ticks, sink));
  }
  const double us = median(ours);
  const double base_us = median(baseline);
  Json j;
  j["cars"] = bench.cars;
  j["hz"] = hz;
  j["steps_per_s"] = std::round(1e6 / us);
  j["us_per_step"] = std::round(us * 100) / 100;
  j["realtime_factor"] = std::round(1e6 / hz / us * 10) / 10;
  j["baseline_us_per_step"] = std::round(base_us * 100) / 100;
  j["ratio_vs_baseline"] = std::round(us / base_us * 1000) / 1000;
  j["model"] = modelName(model.value());
  j["rounds"] = bench.rounds;
  j["sim_seconds_per_round"] = bench.seconds;
  j["checksum"] = sink;  // Printed so the optimiser cannot drop the work.
  if (options.json) {
    std::cout << jsonLine(j) << '\n';
  } else {
    std::cout << "bench\n" << toText(j);
  }
  return kExitOk;
}

}  // namespace redline
