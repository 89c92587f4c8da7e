#include "assets/road_crossings.h"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <utility>

#include "assets/track_builder.h"

namespace redline {
namespace {

// Beyond the two half widths, how far in plan a point still counts as over the other pass (m):
// room for a pier outside the lower road's edge and for the deck's fascia.
constexpr double kBridgeMarginM = 2.0;
constexpr double kPierHalfM = 0.6;    // Piers 1.2 m square.
constexpr double kPierInsetM = 0.8;   // A pier's centre inside the deck's edge (m).
constexpr double kRetainingMinM = 0.3;  // Higher than this above the ground, a ramp has side walls (m).
constexpr VertexColour kBridgeConcrete{0.55f, 0.55f, 0.53f};

Vec3 edge(const CenterlinePoint& p, double left_m, double up_m) {
  return {p.position.x + p.left.x * left_m, p.position.y + p.left.y * left_m, p.surfaceZ(left_m) + up_m};
}

Vec3 at(const Vec3& p, double z) { return {p.x, p.y, z}; }

// The quad a, b, c, d (a polygon in that order), wound so that it faces along `outward`.
void quad(TriangleMesh& mesh, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, const Vec3& outward) {
  const Vec3 u{b.x - a.x, b.y - a.y, b.z - a.z};
  const Vec3 v{c.x - a.x, c.y - a.y, c.z - a.z};
  const Vec3 n{u.y * v.z - u.z * v.y, u.z * v.x - u.x * v.z, u.x * v.y - u.y * v.x};
  const bool flip = n.x * outward.x + n.y * outward.y + n.z * outward.z < 0;
  const auto base = static_cast<std::uint32_t>(mesh.vertices.size());
  for (const Vec3* p : {&a, &b, &c, &d}) {
    mesh.vertices.push_back(*p);
    mesh.colours.push_back(kBridgeConcrete);
  }
  if (flip) {
    mesh.triangles.push_back({base, base + 2, base + 1});
    mesh.triangles.push_back({base, base + 3, base + 2});
  } else {
    mesh.triangles.push_back({base, base + 1, base + 2});
    mesh.triangles.push_back({base, base + 2, base + 3});
  }
}

Vec3 scaled(const Vec3& v, double s) { return {v.x * s, v.y * s, v.z * s}; }

// Side walls of section k..k+1 from the road's edges down to `bottom` (a z, or the deck's depth
// under the surface where `deck`), and up to the parapets' tops, facing out.
void sides(TriangleMesh& mesh, const CenterlinePoint& p, const CenterlinePoint& q, bool deck, double ground_z_m) {
  for (const double side : {1.0, -1.0}) {
    const double hp = side * p.half_width_m, hq = side * q.half_width_m;
    const Vec3 top_p = edge(p, hp, kVisualWallHeightM), top_q = edge(q, hq, kVisualWallHeightM);
    const Vec3 low_p = deck ? edge(p, hp, -kBridgeDeckM) : at(edge(p, hp, 0), ground_z_m);
    const Vec3 low_q = deck ? edge(q, hq, -kBridgeDeckM) : at(edge(q, hq, 0), ground_z_m);
    quad(mesh, low_p, low_q, top_q, top_p, scaled(p.left, side));
  }
}

// A pier under the deck at point p, `left_m` left of its centre, unless it would stand on the
// lower road (within its half width and the pier's size, with a metre to spare).
void pier(TriangleMesh& mesh, const Centerline& line, const RoadCrossings& c, int k, double left_m,
          double ground_z_m) {
  const CenterlinePoint& p = line[k];
  const Vec3 centre = edge(p, left_m, -kBridgeDeckM);
  for (int j = 0; j < line.size(); ++j) {
    if (!c.under[static_cast<std::size_t>(j)]) continue;
    const CenterlinePoint& q = line[j];
    if (std::hypot(q.position.x - centre.x, q.position.y - centre.y) < q.half_width_m + kPierHalfM + 1.0) return;
  }
  const Vec3 t = p.tangent, l = p.left;
  for (const auto& [along, across] :
       std::initializer_list<std::pair<double, double>>{{1.0, 0.0}, {-1.0, 0.0}, {0.0, 1.0}, {0.0, -1.0}}) {
    const Vec3 out = {t.x * along + l.x * across, t.y * along + l.y * across, 0};
    const Vec3 side = {t.x * across + l.x * -along, t.y * across + l.y * -along, 0};  // Along the face.
    const Vec3 mid{centre.x + out.x * kPierHalfM, centre.y + out.y * kPierHalfM, 0};
    const Vec3 a{mid.x - side.x * kPierHalfM, mid.y - side.y * kPierHalfM, ground_z_m};
    const Vec3 b{mid.x + side.x * kPierHalfM, mid.y + side.y * kPierHalfM, ground_z_m};
    quad(mesh, a, b, at(b, centre.z), at(a, centre.z), out);
  }
}

}  // namespace

bool RoadCrossings::any() const { return std::find(over.begin(), over.end(), 1) != over.end(); }

int RoadCrossings::bridges() const {
  const std::size_t n = over.size();
  int runs = 0;
  for (std::size_t i = 0; i < n; ++i) runs += over[i] && !over[(i + n - 1) % n];
  return runs;
}

RoadCrossings findCrossings(const Centerline& line, double widest_m) {
  const int n = line.size();
  RoadCrossings c;
  c.over.assign(static_cast<std::size_t>(n), 0);
  c.under.assign(static_cast<std::size_t>(n), 0);
  // Neighbours along the lap are always close; two points a road's width or two apart along it
  // are not a crossing.
  const double spacing = line.length() / n;
  const int neighbours = static_cast<int>(std::ceil(2.0 * widest_m / spacing)) + 2;
  for (int i = 0; i < n; ++i) {
    for (int j = i + neighbours; j < n; ++j) {
      if (n - (j - i) < neighbours) continue;
      const CenterlinePoint& a = line[i];
      const CenterlinePoint& b = line[j];
      const double plan_m = std::hypot(a.position.x - b.position.x, a.position.y - b.position.y);
      const double halves_m = a.half_width_m + b.half_width_m;
      if (plan_m >= halves_m + kBridgeMarginM) continue;
      const double dz = a.position.z - b.position.z;
      // Closer than the two half widths (the whole width on a road of one width): one road.
      if (plan_m < halves_m * 1.05 && std::fabs(dz) < kBridgeClearanceM && !c.refused) {
        c.refused = RoadOverlap{i, j, std::fabs(dz)};
      }
      if (std::fabs(dz) >= kLevelSeparationM) {
        c.over[static_cast<std::size_t>(dz > 0 ? i : j)] = 1;
        c.under[static_cast<std::size_t>(dz > 0 ? j : i)] = 1;
      }
    }
  }
  return c;
}

TriangleMesh bridgeStructures(const Centerline& line, const RoadCrossings& c, double ground_z_m) {
  TriangleMesh mesh;
  const int n = line.size();
  auto over = [&](int k) { return c.over[static_cast<std::size_t>(line.wrap(k))] != 0; };
  for (int start = 0; start < n; ++start) {
    // Each run of points over another pass, from its first point.
    if (!over(start) || over(start - 1)) continue;
    int end = start;
    while (over(end + 1) && end - start < n) ++end;
    // The deck: underside, and fascias up to the parapets' tops, one section beyond each end.
    for (int k = start - 1; k <= end; ++k) {
      const CenterlinePoint& p = line[k];
      const CenterlinePoint& q = line[k + 1];
      quad(mesh, edge(p, p.half_width_m, -kBridgeDeckM), edge(q, q.half_width_m, -kBridgeDeckM),
           edge(q, -q.half_width_m, -kBridgeDeckM), edge(p, -p.half_width_m, -kBridgeDeckM), {0, 0, -1});
      sides(mesh, p, q, true, ground_z_m);
    }
    // Abutments where the deck meets the ramps, facing the span.
    for (const auto& [k, towards] : std::initializer_list<std::pair<int, double>>{{start - 1, 1.0}, {end + 1, -1.0}}) {
      const CenterlinePoint& p = line[k];
      const double hw = p.half_width_m;
      quad(mesh, at(edge(p, hw, 0), ground_z_m), at(edge(p, -hw, 0), ground_z_m), edge(p, -hw, -kBridgeDeckM),
           edge(p, hw, -kBridgeDeckM), scaled(p.tangent, towards));
      for (const double side : {1.0, -1.0}) pier(mesh, line, c, k, side * (hw - kPierInsetM), ground_z_m);
    }
    // Retaining walls along the ramps, down to the ground, while the road stands above it.
    for (const int step : {-1, 1}) {
      for (int k = step < 0 ? start - 2 : end + 1, count = 0; count < n / 2; k += step, ++count) {
        const CenterlinePoint& p = line[k];
        const CenterlinePoint& q = line[k + 1];
        if (over(k) || over(k + 1)) break;
        if (std::min(p.position.z, q.position.z) - ground_z_m < kRetainingMinM) break;
        sides(mesh, p, q, false, ground_z_m);
      }
    }
  }
  return mesh;
}

}  // namespace redline
