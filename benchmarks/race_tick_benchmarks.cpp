// The race tick's hot parts on Greeble City, each alone (docs/design.md, "Where a race tick's
// time goes"): the wheel rays (Bullet's BVH walk against the car's nearby triangles), track
// progress's nearest-point search, the AI driver with a field of nine others, and the brush
// tire's force (the load's part per call, or once per tick). The whole tick is `redline bench
// --race`; these say which part a change moved.

#include <benchmark/benchmark.h>
#include <btBulletDynamicsCommon.h>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

#include "assets/car_loader.h"
#include "assets/track_builder.h"
#include "assets/track_spec.h"
#include "sim/ai/ai_driver.h"
#include "sim/ai/racing_line.h"
#include "sim/ai/speed_profile.h"
#include "sim/tire/brush_tire.h"
#include "sim/track/track_progress.h"
#include "sim/world/physics_world.h"

namespace redline {
namespace {

const Track& greebleCity() {
  static const Track track = [] {
    auto spec = loadTrackSpec(std::string(REDLINE_DATA_DIR) + "/tracks/greeble_city.toml");
    if (!spec) {
      std::cerr << spec.error().message() << '\n';
      std::exit(1);
    }
    return buildTrack(spec.value()).value();
  }();
  return track;
}

const CarSettings& audiR8() {
  static const CarSettings car = [] {
    auto loaded = loadCarFile(std::string(REDLINE_DATA_DIR) + "/cars/audi_r8.toml");
    if (!loaded) {
      std::cerr << loaded.error().message() << '\n';
      std::exit(1);
    }
    return loaded.value();
  }();
  return car;
}

// A point `s_m` along the centre line, `left_m` to its left, at the road's height (m).
Vec3 alongLap(const Centerline& line, double s_m, double left_m) {
  const double spacing = line.length() / line.size();
  const int i = static_cast<int>(s_m / spacing);
  const double f = s_m / spacing - i;
  const CenterlinePoint& a = line[i];
  const CenterlinePoint& b = line[i + 1];
  return {a.position.x + f * (b.position.x - a.position.x) + left_m * a.left.x,
          a.position.y + f * (b.position.y - a.position.y) + left_m * a.left.y,
          a.position.z + f * (b.position.z - a.position.z)};
}

constexpr double kStepM = 0.25;  // About a tick at 216 km/h and 240 Hz (m).

// Four wheel rays a car's length apart, from 0.6 m above the road to 0.1 m below it.
void wheelRays(const Centerline& line, double s_m, std::vector<btVector3>& from, std::vector<btVector3>& to) {
  from.clear();
  to.clear();
  for (const double along : {1.3, -1.3}) {
    for (const double side : {0.8, -0.8}) {
      const Vec3 p = alongLap(line, s_m + along + line.length(), side);
      from.emplace_back(static_cast<btScalar>(p.x), static_cast<btScalar>(p.y), static_cast<btScalar>(p.z + 0.6));
      to.emplace_back(static_cast<btScalar>(p.x), static_cast<btScalar>(p.y), static_cast<btScalar>(p.z - 0.1));
    }
  }
}

// Bullet's own path: the world's ray test, the track mesh's BVH walked from the root.
void BM_WheelRaysBulletWalk(benchmark::State& state) {
  const Track& track = greebleCity();
  PhysicsWorld world;
  addTrackToWorld(world, track);
  std::vector<btVector3> from, to;
  double s = 0, sum = 0;
  for (auto _ : state) {
    wheelRays(track.centerline, s, from, to);
    for (std::size_t i = 0; i < from.size(); ++i) {
      btCollisionWorld::ClosestRayResultCallback ray(from[i], to[i]);
      world.dynamics().rayTest(from[i], to[i], ray);
      sum += ray.m_closestHitFraction;
    }
    s = s + kStepM < track.centerline.length() ? s + kStepM : 0;
  }
  benchmark::DoNotOptimize(sum);
  state.SetItemsProcessed(state.iterations() * 4);
}
BENCHMARK(BM_WheelRaysBulletWalk);

// The car's nearby triangles (PhysicsWorld::rayTest), refreshed as the car moves on.
void BM_WheelRaysNearby(benchmark::State& state) {
  const Track& track = greebleCity();
  PhysicsWorld world;
  addTrackToWorld(world, track);
  NearbyTriangles near;
  std::vector<btVector3> from, to;
  double s = 0, sum = 0;
  for (auto _ : state) {
    wheelRays(track.centerline, s, from, to);
    btVector3 low = from[0], high = from[0];
    for (std::size_t i = 0; i < from.size(); ++i) {
      low.setMin(to[i]);
      low.setMin(from[i]);
      high.setMax(to[i]);
      high.setMax(from[i]);
    }
    world.gatherNearby(low, high, nullptr, near);
    for (std::size_t i = 0; i < from.size(); ++i) sum += world.rayTest(from[i], to[i], nullptr, near).fraction;
    s = s + kStepM < track.centerline.length() ? s + kStepM : 0;
  }
  benchmark::DoNotOptimize(sum);
  state.SetItemsProcessed(state.iterations() * 4);
}
BENCHMARK(BM_WheelRaysNearby);

// Track progress's search: ±25 points around last tick's, a car moving on.
void BM_NearestNear(benchmark::State& state) {
  const Centerline& line = greebleCity().centerline;
  double s = 0;
  int index = 0;
  for (auto _ : state) {
    index = line.nearestNear(alongLap(line, s, 1.5), index, 25);
    benchmark::DoNotOptimize(index);
    s = s + kStepM < line.length() ? s + kStepM : 0;
  }
}
BENCHMARK(BM_NearestNear);

void BM_TrackProgressUpdate(benchmark::State& state) {
  const Centerline& line = greebleCity().centerline;
  TrackProgress progress(line, ProgressSettings{}, alongLap(line, 0, 0), 0);
  double s = 0, t = 0;
  for (auto _ : state) {
    const CenterlinePoint& p = line[progress.index()];
    const Vec3 v{60 * p.tangent.x, 60 * p.tangent.y, 0};
    benchmark::DoNotOptimize(progress.update(alongLap(line, s, 1.5), v, t, 1.0 / 240));
    s = s + kStepM < line.length() ? s + kStepM : 0;
    t += 1.0 / 240;
  }
}
BENCHMARK(BM_TrackProgressUpdate);

// One AI driver's tick with nine other cars spread over the next 100 m, two columns.
void BM_AiDrive(benchmark::State& state) {
  const Track& track = greebleCity();
  const CarSettings& car = audiR8();
  RacingLine line = computeRacingLine(track.centerline, AiDriverSettings{}.edge_margin_m);
  fillSpeedProfile(line, carLimits(car, VehicleModel::Sim, AiDriverSettings{}.grip_margin));
  AiDriver driver(track.centerline, line, car);
  const Centerline& c = track.centerline;
  std::vector<TrafficCar> traffic;
  for (int k = 0; k < 9; ++k) traffic.push_back({10.0 + 11.0 * k, k % 2 ? 2.0 : -2.0, 50.0});
  VehicleState s;
  double at = 0;
  for (auto _ : state) {
    const int index = static_cast<int>(at / (c.length() / c.size()));
    const CenterlinePoint& p = c[index];
    s.position = alongLap(c, at, 0.5);
    s.forward_speed_mps = 55;
    s.velocity = {55 * p.tangent.x, 55 * p.tangent.y, 0};
    for (std::size_t k = 0; k < traffic.size(); ++k) {
      traffic[k].lap_distance_m = std::fmod(at + 10.0 + 11.0 * static_cast<double>(k), c.length());
    }
    benchmark::DoNotOptimize(driver.drive(s, index, at, traffic, 1.0 / 240));
    at = at + kStepM < c.length() ? at + kStepM : 0;
  }
}
BENCHMARK(BM_AiDrive);

// The brush tire's force as a substep asks for it: the load's part (two pow()) in every call...
void BM_BrushForceFromLoad(benchmark::State& state) {
  const TireSettings& tire = audiR8().front_tire;
  double kappa = 0.01, sum = 0;
  for (auto _ : state) {
    sum += brushForce(tire, 4200.0, kappa, 0.02).fx_N;
    kappa = kappa < 0.1 ? kappa + 1e-4 : 0.01;
  }
  benchmark::DoNotOptimize(sum);
}
BENCHMARK(BM_BrushForceFromLoad);

// ...or once per tick for the four substeps (TireAtLoad), as the sim model now does.
void BM_BrushForceAtLoad(benchmark::State& state) {
  const TireSettings& tire = audiR8().front_tire;
  const TireAtLoad at = tireAtLoad(tire, 4200.0);
  double kappa = 0.01, sum = 0;
  for (auto _ : state) {
    sum += brushForce(tire, at, kappa, 0.02).fx_N;
    kappa = kappa < 0.1 ? kappa + 1e-4 : 0.01;
  }
  benchmark::DoNotOptimize(sum);
}
BENCHMARK(BM_BrushForceAtLoad);

}  // namespace
}  // namespace redline

BENCHMARK_MAIN();
