#include "assets/car_wheel_mesh.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include "assets/mesh_builder.h"

namespace redline {

namespace {

using Colour = VertexColour;
constexpr Colour kTire{0.05f, 0.05f, 0.055f};
constexpr Colour kSidewall{0.07f, 0.07f, 0.075f};
constexpr Colour kRim{0.74f, 0.75f, 0.77f};       // Painted silver.
constexpr Colour kRimDark{0.20f, 0.20f, 0.21f};   // The barrel's inside, the hub's bore.
constexpr Colour kDisc{0.42f, 0.42f, 0.43f};      // Cast iron, its face worn bright.
constexpr Colour kDiscHat{0.16f, 0.16f, 0.17f};
constexpr Colour kCaliper{0.62f, 0.06f, 0.05f};   // Red: it shows between the spokes.

struct Counts {
  int tire, rim;
};
constexpr std::array<Counts, 3> kCounts{{{48, 180}, {28, 90}, {12, 30}}};

Vec3 at(double x, double r, double a) { return {x, r * std::cos(a), r * std::sin(a)}; }

/// A surface of revolution through (x, r) points: each span a band of quads round the axis,
/// facing outwards when the profile runs the way `outward` says (+1: r grows to the left of the
/// profile's direction in (x, r)).
void revolve(TriangleMesh& m, const std::vector<std::array<double, 2>>& prof, int seg, const Colour& col) {
  for (std::size_t k = 0; k + 1 < prof.size(); ++k) {
    for (int i = 0; i < seg; ++i) {
      const double a0 = 2 * std::numbers::pi * i / seg, a1 = 2 * std::numbers::pi * (i + 1) / seg;
      const auto& p = prof[k];
      const auto& q = prof[k + 1];
      // Round the axis from +y to +z is a turn about +x: a profile running towards −x on the
      // outside (the tread from +x to −x) faces outwards with this order.
      addQuad(m, at(p[0], p[1], a0), at(q[0], q[1], a0), at(q[0], q[1], a1), at(p[0], p[1], a1), col);
    }
  }
}

}  // namespace

CarWheelMeshes buildCarWheel(const WheelSettings& wheel, int level) {
  const Counts n = kCounts[static_cast<std::size_t>(std::clamp(level, 0, 2))];
  const double tire_r = wheel.rolling_radius_m / 0.98;
  // The rim's flange as a share of the tire's radius (0.71 for 18 in under a 235/40).
  const double rim = std::clamp(0.5 * wheel.rim_diameter_m / tire_r, 0.4, 0.9);
  CarWheelMeshes out;
  TriangleMesh& m = out.wheel;

  // The tire: from the outer bead over the shoulder, the tread, the far shoulder to the inner
  // bead (x from +0.5 to −0.5 along the outside).
  const std::vector<std::array<double, 2>> tread{{0.46, 0.985}, {0.30, 1.0}, {-0.30, 1.0}, {-0.46, 0.985}};
  revolve(m, tread, n.tire, kTire);
  const double bulge = rim + 0.55 * (1 - rim);
  const std::vector<std::array<double, 2>> outer{{0.44, rim + 0.02}, {0.49, rim + 0.08}, {0.51, bulge},
                                                 {0.49, 0.94}, {0.46, 0.985}};
  revolve(m, outer, n.tire, kSidewall);
  const std::vector<std::array<double, 2>> inner{{-0.46, 0.985}, {-0.49, 0.94}, {-0.51, bulge},
                                                 {-0.49, rim + 0.08}, {-0.44, rim + 0.02}};
  revolve(m, inner, n.tire, kSidewall);

  // The rim: its flange, then the barrel inside it back to the inner bead, dark.
  const double lip = rim - 0.045;
  revolve(m, {{0.42, lip}, {0.47, rim - 0.005}, {0.44, rim + 0.02}}, n.tire, kRim);
  revolve(m, {{-0.44, rim + 0.02}, {-0.44, lip}, {0.42, lip}}, n.tire, kRimDark);

  // Five twin spokes, dished: the hub sits 0.14 of the width further in than the flange.
  const auto dish = [&](double r) { return 0.28 + 0.14 * std::min(1.0, r / lip); };
  const std::array<double, 5> rings{0.0, 0.10, 0.20, 0.45 * lip + 0.2 * 0.55, lip};
  for (int i = 0; i < n.rim; ++i) {
    const double a0 = 2 * std::numbers::pi * i / n.rim, a1 = 2 * std::numbers::pi * (i + 1) / n.rim;
    // The cell's angle from the nearest pair's centre line (72° apart), in degrees.
    const double deg = std::fmod(180.0 / std::numbers::pi * 0.5 * (a0 + a1) + 36.0, 72.0) - 36.0;
    for (std::size_t k = 0; k + 1 < rings.size(); ++k) {
      const double r0 = rings[k], r1 = rings[k + 1];
      // Each spoke of a pair 9° wide, the pair 2° apart at the hub and spreading to 8° at the rim.
      const double rm = 0.5 * (r0 + r1) / lip;
      const double gap = 1.0 + 3.0 * rm;
      const bool spoke = k < 2 || (std::abs(deg) > gap && std::abs(deg) < gap + 9.0);
      if (!spoke) continue;
      addQuad(m, at(dish(r0), r0, a0), at(dish(r0), r0, a1), at(dish(r1), r1, a1), at(dish(r1), r1, a0),
              k == 0 ? kRimDark : kRim);
    }
  }

  // The disc (380 mm in front on the R8: 0.59 of this tire's radius) and its hat, facing out.
  const double disc = std::min(0.6, lip - 0.06);
  for (int i = 0; i < n.tire; ++i) {
    const double a0 = 2 * std::numbers::pi * i / n.tire, a1 = 2 * std::numbers::pi * (i + 1) / n.tire;
    addQuad(m, at(0.0, 0.55 * disc, a0), at(0.0, 0.55 * disc, a1), at(0.0, disc, a1), at(0.0, disc, a0), kDisc);
    addQuad(m, at(0.05, 0.0, a0), at(0.05, 0.0, a1), at(0.05, 0.55 * disc, a1), at(0.05, 0.55 * disc, a0), kDiscHat);
    addQuad(m, at(0.0, disc, a0), at(0.0, disc, a1), at(-0.1, disc, a1), at(-0.1, disc, a0), kDisc);
  }

  // The caliper: a block round the disc's rim behind the axle, high (a from 110° to 160°),
  // astride it from the inside to just under the spokes.
  TriangleMesh& cal = out.caliper;
  const int cs = std::max(3, n.tire / 8);
  const double c0 = 110.0 * std::numbers::pi / 180, c1 = 160.0 * std::numbers::pi / 180;
  const double rin = disc - 0.17, rout = disc + 0.06, xin = -0.16, xout = 0.16;
  for (int i = 0; i < cs; ++i) {
    const double a0 = c0 + (c1 - c0) * i / cs, a1 = c0 + (c1 - c0) * (i + 1) / cs;
    addQuad(cal, at(xout, rin, a0), at(xout, rin, a1), at(xout, rout, a1), at(xout, rout, a0), kCaliper);
    addQuad(cal, at(xin, rout, a0), at(xin, rout, a1), at(xin, rin, a1), at(xin, rin, a0), kCaliper);
    addQuad(cal, at(xout, rout, a0), at(xout, rout, a1), at(xin, rout, a1), at(xin, rout, a0), kCaliper);
    addQuad(cal, at(xin, rin, a0), at(xin, rin, a1), at(xout, rin, a1), at(xout, rin, a0), kCaliper);
  }
  for (const double a : {c0, c1}) {
    const bool first = a == c0;
    const Vec3 p = at(xout, rin, a), q = at(xout, rout, a), r = at(xin, rout, a), s = at(xin, rin, a);
    if (first) {
      addQuad(cal, p, q, r, s, kCaliper);
    } else {
      addQuad(cal, s, r, q, p, kCaliper);
    }
  }
  return out;
}

}  // namespace redline
