#include "assets/scenery/scenery_meshes.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace redline {
namespace {

using Colour = VertexColour;
constexpr Colour kConcreteFace{0.80f, 0.80f, 0.78f};
constexpr Colour kConcreteDirt{0.42f, 0.42f, 0.40f};
constexpr Colour kConcreteTop{0.66f, 0.66f, 0.64f};
constexpr Colour kConcreteBack{0.52f, 0.52f, 0.50f};
constexpr Colour kStripeRed{0.72f, 0.10f, 0.09f};
constexpr Colour kStripeBlue{0.10f, 0.22f, 0.62f};
constexpr Colour kSteel{0.70f, 0.72f, 0.74f};
constexpr Colour kSteelDark{0.36f, 0.37f, 0.38f};
constexpr Colour kBank{0.22f, 0.33f, 0.16f};
constexpr Colour kBankTop{0.26f, 0.40f, 0.19f};
constexpr Colour kTyre{0.07f, 0.07f, 0.075f};
constexpr Colour kTyreLight{0.13f, 0.13f, 0.14f};
constexpr Colour kTyreWhite{0.88f, 0.88f, 0.86f};
constexpr Colour kFencePost{0.30f, 0.32f, 0.30f};
constexpr Colour kFenceMesh{0.40f, 0.42f, 0.43f};
constexpr Colour kFenceWire{0.45f, 0.47f, 0.48f};
constexpr Colour kStandFrame{0.74f, 0.74f, 0.76f};
constexpr Colour kRoof{0.22f, 0.26f, 0.34f};
constexpr Colour kBlack{0.04f, 0.04f, 0.045f};
constexpr Colour kWhite{0.93f, 0.93f, 0.93f};
constexpr Colour kLampOff{0.20f, 0.03f, 0.03f};
constexpr Colour kLampOn{1.0f, 0.06f, 0.04f};
constexpr Colour kTrunk{0.33f, 0.22f, 0.13f};
constexpr Colour kNeedles{0.10f, 0.24f, 0.11f};
constexpr Colour kNeedlesLight{0.16f, 0.33f, 0.14f};
constexpr Colour kLeaves{0.20f, 0.36f, 0.13f};
// Seats and the people in them, seen from the track: a speckle of clothes on blue seats.
constexpr std::array<Colour, 6> kCrowd{{{0.15f, 0.25f, 0.55f},
                                        {0.70f, 0.16f, 0.12f},
                                        {0.85f, 0.82f, 0.75f},
                                        {0.20f, 0.20f, 0.22f},
                                        {0.80f, 0.65f, 0.20f},
                                        {0.25f, 0.45f, 0.30f}}};

Vec3 add(const Vec3& a, const Vec3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
Vec3 scaled(const Vec3& a, double k) { return {a.x * k, a.y * k, a.z * k}; }

void tri(TriangleMesh& m, const Vec3& a, const Vec3& b, const Vec3& c, const Colour& col) {
  const auto i = static_cast<std::uint32_t>(m.vertices.size());
  m.vertices.insert(m.vertices.end(), {a, b, c});
  m.colours.insert(m.colours.end(), {col, col, col});
  m.triangles.push_back({i, i + 1, i + 2});
}
// a, b, c, d round the quad.
void quad(TriangleMesh& m, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, const Colour& col) {
  const auto i = static_cast<std::uint32_t>(m.vertices.size());
  m.vertices.insert(m.vertices.end(), {a, b, c, d});
  m.colours.insert(m.colours.end(), {col, col, col, col});
  m.triangles.push_back({i, i + 1, i + 2});
  m.triangles.push_back({i, i + 2, i + 3});
}

// A frame in the ground plane: origin, `u` and `v` unit and level, z up.
struct Frame {
  Vec3 o, u, v;
  [[nodiscard]] Vec3 at(double a, double b, double z) const {
    return {o.x + u.x * a + v.x * b, o.y + u.y * a + v.y * b, o.z + z};
  }
};

// A box [a0, a1] × [b0, b1] × [z0, z1] in the frame, its five visible faces (no bottom).
void box(TriangleMesh& m, const Frame& f, double a0, double a1, double b0, double b1, double z0, double z1,
         const Colour& col, const Colour& top) {
  const Vec3 p000 = f.at(a0, b0, z0), p100 = f.at(a1, b0, z0), p110 = f.at(a1, b1, z0), p010 = f.at(a0, b1, z0);
  const Vec3 p001 = f.at(a0, b0, z1), p101 = f.at(a1, b0, z1), p111 = f.at(a1, b1, z1), p011 = f.at(a0, b1, z1);
  quad(m, p000, p100, p101, p001, col);
  quad(m, p100, p110, p111, p101, col);
  quad(m, p110, p010, p011, p111, col);
  quad(m, p010, p000, p001, p011, col);
  quad(m, p001, p101, p111, p011, top);
}
void box(TriangleMesh& m, const Frame& f, double a0, double a1, double b0, double b1, double z0, double z1,
         const Colour& col) {
  box(m, f, a0, a1, b0, b1, z0, z1, col, col);
}

// The point `out_m` beyond the wall on `side` (+1 left, −1 right) at centreline point p, `up_m`
// over the road's edge there.
Vec3 beyondWall(const CenterlinePoint& p, int side, double out_m, double up_m) {
  const double left = side * (p.half_width_m + out_m);
  return {p.position.x + p.left.x * left, p.position.y + p.left.y * left, p.surfaceZ(side * p.half_width_m) + up_m};
}

// A band of the wall's face between heights z0 and z1, `out_m` beyond the wall, from p to q.
void band(TriangleMesh& m, const CenterlinePoint& p, const CenterlinePoint& q, int side, double out0, double out1,
          double z0, double z1, const Colour& col) {
  quad(m, beyondWall(p, side, out0, z0), beyondWall(q, side, out0, z0), beyondWall(q, side, out1, z1),
       beyondWall(p, side, out1, z1), col);
}

void concreteSegment(TriangleMesh& m, const CenterlinePoint& p, const CenterlinePoint& q, int side, int i) {
  const double f = -kBarrierFaceInsetM;
  // Dirt at the foot, the painted face, a stripe in the circuit's colours alternating every 12
  // blocks (the pit wall's red and the stands' blue), the face again, then the top and the back.
  const Colour& stripe = (i / 12) % 2 == 0 ? kStripeRed : kStripeBlue;
  band(m, p, q, side, f, f, 0.0, 0.14, kConcreteDirt);
  band(m, p, q, side, f, f, 0.14, 0.62, kConcreteFace);
  band(m, p, q, side, f, f, 0.62, 0.86, stripe);
  band(m, p, q, side, f, f, 0.86, kConcreteHeightM, kConcreteFace);
  band(m, p, q, side, f, 0.32, kConcreteHeightM, kConcreteHeightM, kConcreteTop);
  band(m, p, q, side, 0.32, 0.32, kConcreteHeightM, -0.3, kConcreteBack);
}

// The earth bank behind a guardrail in section (out beyond the wall, height), m: no plain wall
// stands there (track_builder.cpp's visualWalls), so its foot is at the road's edge and its face
// slopes back at about 31° to a verge 0.9 m up, then down again behind. A vertical face was a
// 1.12 m slab in the bumper camera, dark wherever the sun was behind it; a slope faces the sky
// and reads as earth.
constexpr std::array<std::array<double, 2>, 4> kBankProfile{{{-0.02, -0.05}, {1.55, 0.9}, {2.3, 0.9}, {4.0, -0.4}}};

// The bank's open end at point p, where its run meets another barrier's.
void guardrailBankEnd(TriangleMesh& m, const CenterlinePoint& p, int side) {
  const auto at = [&](std::size_t k) { return beyondWall(p, side, kBankProfile[k][0], kBankProfile[k][1]); };
  quad(m, at(0), at(1), at(2), at(3), kBank);
}

void guardrailSegment(TriangleMesh& m, const CenterlinePoint& p, const CenterlinePoint& q, int side) {
  for (std::size_t k = 0; k + 1 < kBankProfile.size(); ++k) {
    band(m, p, q, side, kBankProfile[k][0], kBankProfile[k + 1][0], kBankProfile[k][1], kBankProfile[k + 1][1],
         k == 0 ? kBank : kBankTop);
  }
  // The W-beam's profile (out from the wall, height): two ridges towards the road, each face
  // its own plane so that the sun picks the corrugation out.
  constexpr std::array<std::array<double, 2>, 7> kW{{{-0.06, 0.45},
                                                     {-0.14, 0.51},
                                                     {-0.14, 0.57},
                                                     {-0.08, 0.615},
                                                     {-0.14, 0.66},
                                                     {-0.14, 0.72},
                                                     {-0.06, 0.78}}};
  for (std::size_t k = 0; k + 1 < kW.size(); ++k) {
    band(m, p, q, side, kW[k][0], kW[k + 1][0], kW[k][1], kW[k + 1][1], k % 3 == 1 ? kSteel : kSteelDark);
  }
  // A post under the beam at each section.
  const double l = side * (p.half_width_m - 0.06);
  const Frame fr{{p.position.x + p.left.x * l, p.position.y + p.left.y * l, p.surfaceZ(side * p.half_width_m)},
                 p.tangent,
                 {p.left.x * side, p.left.y * side, 0}};
  box(m, fr, -0.06, 0.06, -0.02, 0.06, -0.05, 0.74, kSteelDark);
}

void tyreSegment(TriangleMesh& m, const CenterlinePoint& p, const CenterlinePoint& q, int side, int i) {
  // Stacks of four tyres 0.62 m across, each stack's front bowed out in two facets (the sun
  // shades one side of the round, the other not), the top tyre of every other stack painted.
  const double len = std::hypot(q.position.x - p.position.x, q.position.y - p.position.y);
  const int stacks = std::max(1, static_cast<int>(std::lround(len / 0.62)));
  auto lerp = [&](double t, double out, double z) {
    const Vec3 a = beyondWall(p, side, out, z), b = beyondWall(q, side, out, z);
    return Vec3{a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t, a.z + (b.z - a.z) * t};
  };
  for (int s = 0; s < stacks; ++s) {
    const double t0 = static_cast<double>(s) / stacks, t1 = static_cast<double>(s + 1) / stacks, tm = 0.5 * (t0 + t1);
    for (int row = 0; row < 4; ++row) {
      const double z0 = 0.25 * row, z1 = z0 + 0.25;
      const bool painted = row == 3 && (i * stacks + s) % 2 == 0;
      const Colour& c = painted ? kTyreWhite : (row % 2 == 0 ? kTyre : kTyreLight);
      const double edge = -0.06, bulge = -0.22;
      quad(m, lerp(t0, edge, z0), lerp(tm, bulge, z0), lerp(tm, bulge, z1), lerp(t0, edge, z1), c);
      quad(m, lerp(tm, bulge, z0), lerp(t1, edge, z0), lerp(t1, edge, z1), lerp(tm, bulge, z1), c);
    }
  }
  band(m, p, q, side, -0.2, 0.5, 1.0, 1.0, kTyre);
}

void fenceSegment(TriangleMesh& opaque, TriangleMesh& fence, const CenterlinePoint& p, const CenterlinePoint& q,
                  int side, int i) {
  const double b = kFenceBehindWallM;
  constexpr double kLeanFromM = 3.3, kLeanM = 0.55;  // The top leans over towards the road.
  const double top = kFenceHeightM;
  quad(fence, beyondWall(p, side, b, 0.9), beyondWall(q, side, b, 0.9), beyondWall(q, side, b, kLeanFromM),
       beyondWall(p, side, b, kLeanFromM), kFenceMesh);
  quad(fence, beyondWall(p, side, b, kLeanFromM), beyondWall(q, side, b, kLeanFromM),
       beyondWall(q, side, b - kLeanM, top), beyondWall(p, side, b - kLeanM, top), kFenceMesh);
  // The mesh's horizontal wires every 40 cm, and the cables at the lean and the top: what of a
  // chain-link fence the eye resolves from a car; the translucent panel is the rest of it.
  for (double z = 1.3; z < kLeanFromM - 0.1; z += 0.4) band(opaque, p, q, side, b, b, z, z + 0.02, kFenceWire);
  band(opaque, p, q, side, b, b, kLeanFromM, kLeanFromM + 0.04, kFencePost);
  band(opaque, p, q, side, b - kLeanM, b - kLeanM, top - 0.05, top, kFencePost);
  if (i % 2 != 0) return;
  // A post every other section, bent over at the lean as the fence is.
  const Vec3 foot = beyondWall(p, side, b, -0.3), knee = beyondWall(p, side, b, kLeanFromM),
             head = beyondWall(p, side, b - kLeanM, top);
  const Vec3 along = scaled(p.tangent, 0.05);
  const Vec3 across{p.left.x * side * 0.05, p.left.y * side * 0.05, 0};
  for (const auto& [a, c] : {std::pair{foot, knee}, std::pair{knee, head}}) {
    quad(opaque, add(a, scaled(along, -1)), add(a, along), add(c, along), add(c, scaled(along, -1)), kFencePost);
    quad(opaque, add(a, scaled(across, -1)), add(a, across), add(c, across), add(c, scaled(across, -1)), kFencePost);
  }
}

void grandstand(TriangleMesh& m, const Grandstand& g, std::uint32_t seed) {
  // Frame: u along the front, v back from it (away from the road).
  const Vec3 towards{std::cos(g.yaw_rad), std::sin(g.yaw_rad), 0};
  const Frame f{g.front, {-towards.y, towards.x, 0}, {-towards.x, -towards.y, 0}};
  const double half = 0.5 * g.length_m;
  constexpr int kTiers = 9;
  constexpr double kFrontWallM = 1.8, kRiseM = 0.48;
  const double tier_depth = g.depth_m / kTiers;
  box(m, f, -half, half, 0, 0.3, -0.2, kFrontWallM, kStandFrame);
  constexpr int kBlocks = 64;  // Seats of a metre or so: a crowd, not a mosaic.
  for (int t = 0; t < kTiers; ++t) {
    const double z = kFrontWallM + kRiseM * t, b0 = tier_depth * t, b1 = b0 + tier_depth;
    for (int k = 0; k < kBlocks; ++k) {
      const double a0 = -half + g.length_m * k / kBlocks, a1 = a0 + g.length_m / kBlocks;
      const auto h = (seed * 2654435761u) ^ static_cast<std::uint32_t>(t * 131 + k * 7919);
      const Colour& c = kCrowd[(h >> 7) % kCrowd.size()];
      // The seated crowd's front (the riser's upper half) and the tread.
      quad(m, f.at(a0, b0, z), f.at(a1, b0, z), f.at(a1, b0, z + kRiseM), f.at(a0, b0, z + kRiseM), c);
      quad(m, f.at(a0, b0, z + kRiseM), f.at(a1, b0, z + kRiseM), f.at(a1, b1, z + kRiseM), f.at(a0, b1, z + kRiseM),
           kStandFrame);
    }
  }
  const double top = kFrontWallM + kRiseM * kTiers;
  // The back wall, the two ends and the roof on its columns, overhanging the front rows.
  box(m, f, -half, half, g.depth_m, g.depth_m + 0.3, -0.2, top + 3.2, kStandFrame);
  for (double a : {-half, half - 0.3}) box(m, f, a, a + 0.3, 0, g.depth_m, -0.2, top + 0.8, kStandFrame);
  for (int c = 0; c <= 4; ++c) {
    const double a = -half + 0.2 + (g.length_m - 0.4) * c / 4;
    box(m, f, a - 0.12, a + 0.12, 0.3, 0.55, kFrontWallM, top + 3.2, kSteelDark);
  }
  box(m, f, -half - 0.5, half + 0.5, -1.5, g.depth_m + 0.4, top + 3.2, top + 3.5, kRoof);
}

// A disc of radius r facing `normal` (level, unit), at c: eight triangles.
void disc(TriangleMesh& m, const Vec3& c, const Vec3& right, double r, const Colour& col) {
  for (int k = 0; k < 8; ++k) {
    const double a0 = 2 * std::numbers::pi * k / 8, a1 = 2 * std::numbers::pi * (k + 1) / 8;
    const Vec3 p0 = add(c, {right.x * r * std::cos(a0), right.y * r * std::cos(a0), r * std::sin(a0)});
    const Vec3 p1 = add(c, {right.x * r * std::cos(a1), right.y * r * std::cos(a1), r * std::sin(a1)});
    tri(m, c, p0, p1, col);
  }
}

void gantry(SceneryMeshes& out, const Track& track, const Gantry& g) {
  TriangleMesh& m = out.opaque;
  const CenterlinePoint& p = track.centerline[0];
  const double road_z = p.position.z;
  const double beam_z = road_z + g.beam_height_m;
  // u: from the right foot to the left; v: towards the grid.
  const Vec3 span{g.left_foot.x - g.right_foot.x, g.left_foot.y - g.right_foot.y, 0};
  const double width = std::hypot(span.x, span.y);
  const Vec3 u{span.x / width, span.y / width, 0};
  const Frame right{{g.right_foot.x, g.right_foot.y, 0}, u, g.facing};
  for (const Vec3& foot : {g.right_foot, g.left_foot}) {
    const Frame f{{foot.x, foot.y, 0}, u, g.facing};
    box(m, f, -0.25, 0.25, -0.25, 0.25, foot.z - 0.2, beam_z + 0.9, kStandFrame);
  }
  // The truss: two chords and a banner between them, red on white, facing the grid.
  box(m, right, 0, width, -0.25, 0.25, beam_z + 0.75, beam_z + 0.95, kStandFrame);
  box(m, right, 0, width, -0.25, 0.25, beam_z - 0.05, beam_z + 0.15, kStandFrame);
  box(m, right, 0, width, -0.05, 0.05, beam_z + 0.15, beam_z + 0.75, kWhite);
  quad(m, right.at(0, 0.06, beam_z + 0.32), right.at(width, 0.06, beam_z + 0.32), right.at(width, 0.06, beam_z + 0.58),
       right.at(0, 0.06, beam_z + 0.58), kStripeRed);
  // The light panel under the truss's middle, and five pods of two lamps on its face.
  const double mid = 0.5 * width;
  box(m, right, mid - 1.75, mid + 1.75, -0.2, 0.2, beam_z - 1.25, beam_z - 0.05, kBlack);
  for (int k = 0; k < kStartLights; ++k) {
    // Pod 0 is the leftmost seen from the grid, looking along the lap: the left foot's way.
    const double a = mid + (2 - k) * 0.68;
    for (double z : {beam_z - 0.38, beam_z - 0.88}) {
      const Vec3 c = right.at(a, 0.21, z);
      disc(out.lights_off, c, u, 0.2, kLampOff);
      disc(out.lights_on, c, u, 0.2, kLampOn);
    }
  }
  out.pod_triangles = 16;
}

// The road's surface under (x, y), from the centreline point nearest in plan (a point nearest
// in 3-D can be one up or down the hill).
double roadSurfaceZ(const Centerline& line, double x, double y) {
  int best = 0;
  double best_d = 1e300;
  for (int i = 0; i < line.size(); ++i) {
    const double d = std::hypot(line[i].position.x - x, line[i].position.y - y);
    if (d < best_d) best_d = d, best = i;
  }
  const Vec3 p{x, y, 0};
  return line[best].surfaceZ(line.lateralOffset(best, p));
}

// A flat quad painted on the road, each corner at the road's surface under it plus `lift_m`.
void paint(TriangleMesh& m, const Centerline& line, Vec3 a, Vec3 b, Vec3 c, Vec3 d, double lift_m, const Colour& col) {
  for (Vec3* v : {&a, &b, &c, &d}) v->z = roadSurfaceZ(line, v->x, v->y) + lift_m;
  quad(m, a, b, c, d, col);
}

// The start line across the road, a chequer two squares deep, and a white bar ahead of each grid slot.
void roadMarkings(TriangleMesh& m, const Track& track, const SceneryLayout& layout) {
  const Centerline& line = track.centerline;
  constexpr double kLift = 0.015;  // Over the builder's lines (1 cm).
  const CenterlinePoint& p = line[0];
  const Frame f{{p.position.x, p.position.y, 0}, p.tangent, p.left};
  const int across = std::max(2, static_cast<int>(2 * p.half_width_m / 0.55));
  const double sq = 2 * p.half_width_m / across;
  for (int r = 0; r < 2; ++r) {
    for (int k = 0; k < across; ++k) {
      const double b0 = -p.half_width_m + sq * k, b1 = b0 + sq, a0 = -sq + sq * r, a1 = a0 + sq;
      const Colour& c = (r + k) % 2 == 0 ? kWhite : kBlack;
      quad(m, f.at(a0, b0, p.surfaceZ(b0) + kLift), f.at(a1, b0, p.surfaceZ(b0) + kLift),
           f.at(a1, b1, p.surfaceZ(b1) + kLift), f.at(a0, b1, p.surfaceZ(b1) + kLift), c);
    }
  }
  for (int slot = 0; slot < 12; ++slot) {
    const Pose pose = track.gridPose(slot);
    const CenterlinePoint& q = line[line.nearest(pose.ground)];
    // The slot's bar 2.6 m ahead of the car's middle, 2 m wide, 0.25 deep.
    const Frame g{{pose.ground.x, pose.ground.y, 0}, q.tangent, q.left};
    paint(m, line, g.at(2.6, -1.0, 0), g.at(2.85, -1.0, 0), g.at(2.85, 1.0, 0), g.at(2.6, 1.0, 0), kLift, kWhite);
  }
  for (const Crossing& c : layout.crossings) {
    const CenterlinePoint& q = line[c.point];
    const Frame z{{q.position.x, q.position.y, 0}, q.tangent, q.left};
    for (double b = -q.half_width_m + 0.3; b + 0.5 <= q.half_width_m - 0.3; b += 1.0) {
      paint(m, line, z.at(-1.5, b, 0), z.at(1.5, b, 0), z.at(1.5, b + 0.5, 0), z.at(-1.5, b + 0.5, 0), kLift, kWhite);
    }
  }
}

void distanceBoard(TriangleMesh& m, const DistanceBoard& d) {
  // Frame: u across the board (to the right seen by the oncoming driver), v towards the cars.
  const Vec3 v = d.facing;
  const Frame f{d.base, {-v.y, v.x, 0}, v};
  box(m, f, -0.05, 0.05, -0.05, 0.05, -0.2, 1.3, kSteelDark);
  box(m, f, -0.6, 0.6, -0.04, 0.04, 1.3, 2.2, kWhite, kSteelDark);
  // The number, black, in seven-segment strokes 1 cm proud of the face.
  const int digits[3] = {d.metres / 100, 0, 0};
  constexpr double kH = 0.56, kW = 0.26, kS = 0.07, kPitch = 0.36;
  const double z0 = 1.47, face = 0.045;
  for (int k = 0; k < 3; ++k) {
    const double x0 = (k - 1) * kPitch - 0.5 * kW;  // Left to right as read.
    const std::array<bool, 7> on = sevenSegments(digits[k]);
    // Each segment's rectangle: [x0, x1] × [z0, z1] in the digit's box.
    const std::array<std::array<double, 4>, 7> seg{{{0, kW, kH - kS, kH},
                                                    {kW - kS, kW, 0.5 * kH, kH},
                                                    {kW - kS, kW, 0, 0.5 * kH},
                                                    {0, kW, 0, kS},
                                                    {0, kS, 0, 0.5 * kH},
                                                    {0, kS, 0.5 * kH, kH},
                                                    {0, kW, 0.5 * (kH - kS), 0.5 * (kH + kS)}}};
    for (std::size_t s = 0; s < 7; ++s) {
      if (!on[s]) continue;
      // Seen from the cars (looking along −v), their right is u: a reader's x runs along u.
      const double a0 = x0 + seg[s][0], a1 = x0 + seg[s][1];
      quad(m, f.at(a0, face, z0 + seg[s][2]), f.at(a1, face, z0 + seg[s][2]), f.at(a1, face, z0 + seg[s][3]),
           f.at(a0, face, z0 + seg[s][3]), kBlack);
    }
  }
}

void streetLamp(TriangleMesh& m, const PropPlacement& l) {
  // u: towards the road (the lamp's facing), v: along it.
  const Vec3 u{std::cos(l.yaw_rad), std::sin(l.yaw_rad), 0};
  const Frame f{l.base, u, {-u.y, u.x, 0}};
  box(m, f, -0.08, 0.08, -0.08, 0.08, -0.2, 7.6, kSteelDark);
  box(m, f, 0, 1.9, -0.05, 0.05, 7.35, 7.45, kSteelDark);
  box(m, f, 1.6, 2.3, -0.16, 0.16, 7.2, 7.4, kSteelDark, kSteelDark);
  quad(m, f.at(1.62, -0.14, 7.19), f.at(2.28, -0.14, 7.19), f.at(2.28, 0.14, 7.19), f.at(1.62, 0.14, 7.19),
       {0.95f, 0.93f, 0.80f});
}

// A cone's side from radius r at z0 to a point at z1, `sides` facets, its colour from base to tip;
// with `underside`, the tier's underside too.
void cone(TriangleMesh& m, double r, double z0, double z1, int sides, const Colour& base, const Colour& tip,
          bool underside = true) {
  for (int k = 0; k < sides; ++k) {
    const double a0 = 2 * std::numbers::pi * k / sides, a1 = 2 * std::numbers::pi * (k + 1) / sides;
    const auto i = static_cast<std::uint32_t>(m.vertices.size());
    m.vertices.push_back({r * std::cos(a0), r * std::sin(a0), z0});
    m.vertices.push_back({r * std::cos(a1), r * std::sin(a1), z0});
    m.vertices.push_back({0, 0, z1});
    m.colours.insert(m.colours.end(), {base, base, tip});
    m.triangles.push_back({i, i + 1, i + 2});
    if (!underside) continue;
    // The tier's underside, a shallow cone back to the trunk.
    tri(m, {r * std::cos(a1), r * std::sin(a1), z0}, {r * std::cos(a0), r * std::sin(a0), z0},
        {0, 0, z0 + 0.35 * (z1 - z0)}, kNeedles);
  }
}

// A prism between radii r0 at z0 and r1 at z1.
void frustum(TriangleMesh& m, double r0, double r1, double z0, double z1, int sides, const Colour& c0,
             const Colour& c1) {
  for (int k = 0; k < sides; ++k) {
    const double a0 = 2 * std::numbers::pi * k / sides, a1 = 2 * std::numbers::pi * (k + 1) / sides;
    const auto i = static_cast<std::uint32_t>(m.vertices.size());
    m.vertices.push_back({r0 * std::cos(a0), r0 * std::sin(a0), z0});
    m.vertices.push_back({r0 * std::cos(a1), r0 * std::sin(a1), z0});
    m.vertices.push_back({r1 * std::cos(a1), r1 * std::sin(a1), z1});
    m.vertices.push_back({r1 * std::cos(a0), r1 * std::sin(a0), z1});
    m.colours.insert(m.colours.end(), {c0, c0, c1, c1});
    m.triangles.push_back({i, i + 1, i + 2});
    m.triangles.push_back({i, i + 2, i + 3});
  }
}

}  // namespace

std::array<bool, 7> sevenSegments(int digit) {
  // a b c d e f g
  static constexpr std::array<std::array<bool, 7>, 10> kDigits{{{1, 1, 1, 1, 1, 1, 0},
                                                                 {0, 1, 1, 0, 0, 0, 0},
                                                                 {1, 1, 0, 1, 1, 0, 1},
                                                                 {1, 1, 1, 1, 0, 0, 1},
                                                                 {0, 1, 1, 0, 0, 1, 1},
                                                                 {1, 0, 1, 1, 0, 1, 1},
                                                                 {1, 0, 1, 1, 1, 1, 1},
                                                                 {1, 1, 1, 0, 0, 0, 0},
                                                                 {1, 1, 1, 1, 1, 1, 1},
                                                                 {1, 1, 1, 1, 0, 1, 1}}};
  return kDigits.at(static_cast<std::size_t>(std::clamp(digit, 0, 9)));
}

TriangleMesh coniferMesh() {
  TriangleMesh m;
  frustum(m, 0.22, 0.14, -0.3, 2.0, 6, kTrunk, kTrunk);
  cone(m, 2.3, 1.3, 4.3, 9, kNeedles, kNeedlesLight);
  cone(m, 1.8, 3.1, 5.9, 9, kNeedles, kNeedlesLight);
  cone(m, 1.2, 4.7, 7.6, 9, kNeedles, kNeedlesLight);
  return m;
}

TriangleMesh coniferMeshLow() {
  TriangleMesh m;
  frustum(m, 0.22, 0.14, -0.3, 1.6, 4, kTrunk, kTrunk);
  cone(m, 2.2, 1.3, 5.0, 6, kNeedles, kNeedlesLight, false);
  cone(m, 1.5, 3.6, 7.6, 6, kNeedles, kNeedlesLight, false);
  return m;
}

TriangleMesh bushMeshLow() {
  TriangleMesh m;
  frustum(m, 1.0, 1.3, -0.2, 0.6, 5, kLeaves, kLeaves);
  frustum(m, 1.3, 0.0, 0.6, 1.45, 5, kLeaves, kNeedlesLight);
  return m;
}

TriangleMesh bushMesh() {
  TriangleMesh m;
  frustum(m, 0.9, 1.3, -0.2, 0.6, 7, kLeaves, kLeaves);
  frustum(m, 1.3, 0.8, 0.6, 1.2, 7, kLeaves, kNeedlesLight);
  frustum(m, 0.8, 0.0, 1.2, 1.45, 7, kNeedlesLight, kNeedlesLight);
  return m;
}

SceneryMeshes buildSceneryMeshes(const Track& track, const SceneryLayout& layout) {
  SceneryMeshes out;
  const Centerline walls = wallLine(track);  // The barriers and fences stand at the walls.
  const Centerline& line = walls;
  for (const BarrierRun& run : layout.barriers) {
    for (int k = 0; k < run.count; ++k) {
      const int i = line.wrap(run.first + k);
      const CenterlinePoint& p = line[i];
      const CenterlinePoint& q = line[i + 1];
      switch (run.kind) {
        case BarrierKind::Concrete: concreteSegment(out.opaque, p, q, run.side, i); break;
        case BarrierKind::Guardrail: {
          guardrailSegment(out.opaque, p, q, run.side);
          const bool whole_lap = run.count >= line.size();  // No end to close.
          if (!whole_lap && k == 0) guardrailBankEnd(out.opaque, p, run.side);
          if (!whole_lap && k + 1 == run.count) guardrailBankEnd(out.opaque, q, run.side);
          break;
        }
        case BarrierKind::TyreWall: tyreSegment(out.opaque, p, q, run.side, i); break;
      }
    }
  }
  const int n = line.size();
  for (int i = 0; i < n && !layout.fenced.empty(); ++i) {
    for (int side : {1, -1}) {
      if (!layout.fenced[static_cast<std::size_t>(2 * i + (side > 0 ? 0 : 1))]) continue;
      fenceSegment(out.opaque, out.fence, line[i], line[i + 1], side, i);
    }
  }
  std::uint32_t seed = 1;
  for (const Grandstand& g : layout.stands) grandstand(out.opaque, g, seed++);
  gantry(out, track, layout.gantry);
  for (const DistanceBoard& d : layout.boards) distanceBoard(out.opaque, d);
  for (const PropPlacement& l : layout.lamps) streetLamp(out.opaque, l);
  roadMarkings(out.opaque, track, layout);
  out.tree = coniferMesh();
  out.bush = bushMesh();
  out.tree_low = coniferMeshLow();
  out.bush_low = bushMeshLow();
  return out;
}

}  // namespace redline
