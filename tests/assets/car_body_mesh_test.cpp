#include "assets/car_body_mesh.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <string>
#include <tuple>
#include <vector>

#include "assets/car_loader.h"
#include "assets/car_mesh.h"

namespace redline {
namespace {

CarSettings r8() {
  const Result<CarSettings> r = loadCarFile(std::string(REDLINE_DATA_DIR) + "/cars/audi_r8.toml");
  EXPECT_TRUE(r);
  return r ? r.value() : CarSettings{};
}

/// Body and glass as one mesh, its vertices welded to the tenth of a millimetre: the parts of a
/// colour have their own vertices at the same places.
struct Welded {
  std::vector<Vec3> points;
  std::vector<std::array<std::size_t, 3>> triangles;
};

Welded weld(const CarBodyLevel& level) {
  Welded w;
  std::map<std::tuple<long, long, long>, std::size_t> at;
  for (const TriangleMesh* m : {&level.body, &level.glass}) {
    std::vector<std::size_t> to(m->vertices.size());
    for (std::size_t i = 0; i < m->vertices.size(); ++i) {
      const Vec3& p = m->vertices[i];
      const auto key = std::make_tuple(std::lround(p.x * 1e4), std::lround(p.y * 1e4), std::lround(p.z * 1e4));
      const auto [it, fresh] = at.try_emplace(key, w.points.size());
      if (fresh) w.points.push_back(p);
      to[i] = it->second;
    }
    for (const auto& t : m->triangles) w.triangles.push_back({to[t[0]], to[t[1]], to[t[2]]});
  }
  return w;
}

Vec3 operator+(const Vec3& a, const Vec3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
Vec3 operator-(const Vec3& a, const Vec3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
Vec3 operator*(const Vec3& a, double k) { return {a.x * k, a.y * k, a.z * k}; }
Vec3 cross(const Vec3& a, const Vec3& b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
double dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

TEST(CarBodyMesh, EveryLevelIsClosedAndWoundOneWay) {
  const CarSettings car = r8();
  for (int level = 0; level < kCarLevels; ++level) {
    const Welded w = weld(buildCarBody(car, level));
    // Closed and consistently wound: each directed edge once, and its reverse once.
    std::map<std::pair<std::size_t, std::size_t>, int> edges;
    for (const auto& t : w.triangles) {
      for (std::size_t k = 0; k < 3; ++k) ++edges[{t[k], t[(k + 1) % 3]}];
    }
    int bad = 0;
    for (const auto& [e, n] : edges) {
      const auto back = edges.find({e.second, e.first});
      if (n != 1 || back == edges.end() || back->second != 1) ++bad;
    }
    EXPECT_EQ(bad, 0) << "level " << level << ": edges not shared by exactly two triangles, once each way";
  }
}

TEST(CarBodyMesh, EachClosedPieceEnclosesAPositiveVolumeAndTheNormalsPointOut) {
  const CarSettings car = r8();
  for (int level = 0; level < kCarLevels; ++level) {
    const Welded w = weld(buildCarBody(car, level));
    // The pieces (the body, the mirrors, the tailpipes): triangles joined through their vertices.
    std::vector<std::size_t> parent(w.points.size());
    std::iota(parent.begin(), parent.end(), 0);
    const auto root = [&](std::size_t i) {
      while (parent[i] != i) i = parent[i] = parent[parent[i]];
      return i;
    };
    for (const auto& t : w.triangles) {
      parent[root(t[1])] = root(t[0]);
      parent[root(t[2])] = root(t[0]);
    }
    // Signed volume by the divergence theorem: V = Σ a·(b × c) / 6, positive when every
    // triangle winds counter-clockwise seen from outside.
    std::map<std::size_t, double> volume;
    for (const auto& t : w.triangles) {
      volume[root(t[0])] += dot(w.points[t[0]], cross(w.points[t[1]], w.points[t[2]])) / 6;
    }
    EXPECT_GE(volume.size(), 9u) << "level " << level << ": the body, 4 mirror parts, 4 tailpipes";
    double largest = 0;
    std::size_t body = 0;
    for (const auto& [piece, v] : volume) {
      EXPECT_GT(v, 0) << "level " << level << ": a piece is wound inside out";
      if (v > largest) largest = v, body = piece;
    }
    // The R8 fills about half of its 4.43 × 1.90 × 1.25 m box (the greenhouse, the rounded ends).
    const double box = car.chassis.body_length_m * car.chassis.body_width_m * car.chassis.body_height_m;
    EXPECT_GT(largest / box, 0.40) << "level " << level;
    EXPECT_LT(largest / box, 0.80) << "level " << level;
    // Per triangle: its normal against the way from the body's centroid to it, by area. Only the
    // wheel wells' ceilings and the hood's dip between the fenders may face in.
    Vec3 centroid{};
    std::size_t count = 0;
    for (std::size_t i = 0; i < w.points.size(); ++i) {
      if (root(i) == body) centroid = centroid + w.points[i], ++count;
    }
    centroid = centroid * (1.0 / static_cast<double>(count));
    double out = 0, all = 0;
    for (const auto& t : w.triangles) {
      if (root(t[0]) != body) continue;
      const Vec3 n = cross(w.points[t[1]] - w.points[t[0]], w.points[t[2]] - w.points[t[0]]);
      const double area = 0.5 * std::sqrt(dot(n, n));
      const Vec3 mid = (w.points[t[0]] + w.points[t[1]] + w.points[t[2]]) * (1.0 / 3.0);
      all += area;
      if (dot(n, mid - centroid) > 0) out += area;
    }
    EXPECT_GT(out / all, 0.9) << "level " << level;
  }
}

TEST(CarBodyMesh, TheLevelsCountDownFromAbout30000Triangles) {
  const CarSettings car = r8();
  std::size_t previous = 0;
  for (int level = 0; level < kCarLevels; ++level) {
    const CarBodyLevel l = buildCarBody(car, level);
    const std::size_t n = l.body.triangleCount() + l.glass.triangleCount();
    if (level == 0) {
      EXPECT_GT(n, 25000u);
      EXPECT_LT(n, 35000u);
    } else {
      EXPECT_LT(n, previous * 4 / 10) << "level " << level << " is not coarser than the one before";
    }
    EXPECT_GT(l.glass.triangleCount(), 0u);
    EXPECT_EQ(l.lamps.size(), l.body.vertices.size());
    previous = n;
  }
}

TEST(CarBodyMesh, ItHasTheCarFilesDimensions) {
  const CarSettings car = r8();
  const ChassisSettings& c = car.chassis;
  const CarBodyLevel l = buildCarBody(car, 0);
  Vec3 lo{1e9, 1e9, 1e9}, hi{-1e9, -1e9, -1e9};
  for (const TriangleMesh* m : {&l.body, &l.glass}) {
    for (const Vec3& p : m->vertices) {
      lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
      hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
    }
  }
  // Length nose to tailpipe tips (3 cm past the tail), height above the ground.
  EXPECT_NEAR(hi.y - lo.y, c.body_length_m + 0.03, 0.02);
  EXPECT_NEAR(hi.z + c.cg_height_m, c.body_height_m, 0.01);
  EXPECT_NEAR(lo.z + c.cg_height_m, c.ground_clearance_m, 0.01);
  // Across the mirrors: the report's 2.029 m (the body without them is 1.904 m).
  EXPECT_NEAR(hi.x - lo.x, car.spec.width_m, 0.06);
  // Symmetric about the centre line.
  EXPECT_NEAR(hi.x, -lo.x, 1e-9);
}

TEST(CarBodyMesh, TheLampsAreAtTheirEnds) {
  const CarSettings car = r8();
  const CarBodyLevel l = buildCarBody(car, 1);
  const double front = car.chassis.cgToFrontAxleM(), rear = -car.chassis.cgToRearAxleM();
  std::array<int, 4> seen{};
  for (std::size_t i = 0; i < l.lamps.size(); ++i) {
    const CarLamp lamp = l.lamps[i];
    const double y = l.body.vertices[i].y;
    ++seen[static_cast<std::size_t>(lamp)];
    if (lamp == CarLamp::Head) {
      EXPECT_GT(y, front) << "a headlight behind the front axle";
    }
    if (lamp == CarLamp::Tail || lamp == CarLamp::Reverse) {
      EXPECT_LT(y, rear) << "a rear lamp ahead of the rear axle";
    }
  }
  EXPECT_GT(seen[static_cast<std::size_t>(CarLamp::Head)], 0);
  EXPECT_GT(seen[static_cast<std::size_t>(CarLamp::Tail)], 0);
  EXPECT_GT(seen[static_cast<std::size_t>(CarLamp::Reverse)], 0);
}

TEST(CarMesh, TheWheelHasACaliperAndEveryLevelIsCoarserThanTheLast) {
  const CarMeshes m = buildCarMeshes(r8());
  for (std::size_t level = 1; level < kCarLevels; ++level) {
    EXPECT_LT(m.levels[level].wheel.triangleCount(), m.levels[level - 1].wheel.triangleCount());
    EXPECT_GT(m.levels[level].caliper.triangleCount(), 0u);
  }
  // The rim and the disc inside the tire's radius (1 in the unit wheel), the caliper behind the
  // spokes' face.
  for (const Vec3& p : m.levels[0].caliper.vertices) {
    EXPECT_LT(std::hypot(p.y, p.z), 0.8);
    EXPECT_LT(p.x, 0.28);
  }
}

}  // namespace
}  // namespace redline
