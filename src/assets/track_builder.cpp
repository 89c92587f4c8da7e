#include "assets/track_builder.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>

#include "assets/centerline_csv.h"
#include "assets/city_detail.h"
#include "assets/city_generator.h"
#include "assets/ground_plane.h"
#include "assets/heightmap.h"
#include "assets/mesh_import.h"
#include "assets/road_controls.h"
#include "assets/road_crossings.h"
#include "assets/road_surface_check.h"
#include "assets/scenery/scenery_layout.h"
#include "sim/track/spline.h"

namespace redline {
namespace {

constexpr int kSamplesPerSegment = 64;
constexpr double kKerbWidthM = 1.0;
constexpr double kKerbLengthM = 4.0;   // Red and white blocks.
constexpr double kGroundMarginM = 200; // Ground beyond the track's bounding box (m).
constexpr double kGroundCellM = 80;  // The ground's squares (m): the renderer's chunk size.
constexpr double kMaxCityBlocks = 250000;  // A 17 km square of 34 m blocks, Greeble City's pitch.

using Colour = VertexColour;
constexpr Colour kAsphalt{0.23f, 0.23f, 0.25f};
constexpr Colour kKerbRed{0.75f, 0.1f, 0.1f};
constexpr Colour kKerbWhite{0.92f, 0.92f, 0.92f};
constexpr Colour kConcrete{0.62f, 0.62f, 0.6f};
constexpr Colour kGrass{0.28f, 0.42f, 0.22f};
constexpr Colour kLineWhite{0.95f, 0.95f, 0.95f};
// Run-off: mown grass a shade lighter than the ground's, and a gravel trap's pale stone.
constexpr Colour kRunoffGrass{0.33f, 0.5f, 0.24f};
constexpr Colour kRunoffGravel{0.66f, 0.6f, 0.5f};
constexpr double kLineWidthM = 0.2;
constexpr double kMarkingLiftM = 0.01;

Vec3 offset(const CenterlinePoint& p, double left_m, double up_m = 0) {
  return {p.position.x + p.left.x * left_m, p.position.y + p.left.y * left_m, p.surfaceZ(left_m) + up_m};
}

constexpr double kRadPerDeg = 3.14159265358979323846 / 180;

// Banking at each centerline point, linear between the control points' nearest points (rad).
// For a spec's few hand-placed points; a measured file's dense ones go along the spline instead
// (two of them can share a nearest point, which this would read as a whole lap between them).
std::vector<double> bankingAlong(const RoadControls& c, const std::vector<Vec3>& even) {
  if (c.banking_deg.empty()) return {};
  const Centerline flat(even, 0.0);
  const std::size_t m = c.points.size();
  std::vector<int> at(m);
  for (std::size_t j = 0; j < m; ++j) at[j] = flat.nearest(c.points[j]);
  std::vector<double> bank(even.size(), 0.0);
  for (std::size_t j = 0; j < m; ++j) {
    const int from = at[j];
    const int span = std::max(1, flat.wrap(at[(j + 1) % m] - from));
    const double a = c.banking_deg[j] * kRadPerDeg;
    const double b = c.banking_deg[(j + 1) % m] * kRadPerDeg;
    for (int k = 0; k < span; ++k) bank[static_cast<std::size_t>(flat.wrap(from + k))] = a + (b - a) * k / span;
  }
  return bank;
}

// A value per control point at each of the even points: along the spline, then resampled with
// the points themselves.
std::vector<double> alongSpline(const std::vector<double>& per_control, const std::vector<Vec3>& dense) {
  return resampleClosedValues(dense, sampleClosedValues(per_control, kSamplesPerSegment), kCenterlinePoints);
}

// Half the road's width at each even point (m): one width exactly as it was, or the controls'
// widths along the spline.
std::vector<double> halfWidthsAlong(const RoadControls& c, const std::vector<Vec3>& dense) {
  bool one_width = true;
  for (double w : c.widths_m) one_width = one_width && w == c.widths_m.front();
  if (one_width) return std::vector<double>(kCenterlinePoints, 0.5 * c.widths_m.front());
  std::vector<double> half = alongSpline(c.widths_m, dense);
  for (double& h : half) h *= 0.5;
  return half;
}

// How far left of the centre a strip's side runs at a point (m): each point's own edge, a
// distance inside it, or a distance from the centre.
using Across = std::function<double(const CenterlinePoint&)>;
Across leftEdge(double inside_m = 0) {
  return [inside_m](const CenterlinePoint& p) { return p.half_width_m - inside_m; };
}
Across rightEdge(double inside_m = 0) {
  return [inside_m](const CenterlinePoint& p) { return -(p.half_width_m - inside_m); };
}
Across fromCentre(double left_m) {
  return [left_m](const CenterlinePoint&) { return left_m; };
}

// A strip between two offset curves along the lap, `from` to `to` left of centre; with
// `section_drawn`, only the sections i → i + 1 it is true for.
void addStrip(TriangleMesh& mesh, const Centerline& line, const Across& from, const Across& to, double up_from,
              double up_to, bool vertical, const std::function<Colour(int)>& colour,
              const std::function<bool(int)>& section_drawn = {}) {
  const int n = line.size();
  const auto base = static_cast<std::uint32_t>(mesh.vertices.size());
  for (int i = 0; i < n; ++i) {
    const CenterlinePoint& p = line[i];
    const double a = from(p);
    mesh.vertices.push_back(offset(p, a, up_from));
    mesh.vertices.push_back(offset(p, vertical ? a : to(p), up_to));
    if (!colour) continue;
    const Colour c = colour(i);
    mesh.colours.push_back(c);
    mesh.colours.push_back(c);
  }
  for (int i = 0; i < n; ++i) {
    if (section_drawn && !section_drawn(i)) continue;
    const auto a = base + static_cast<std::uint32_t>(2 * i);
    const auto b = base + static_cast<std::uint32_t>(2 * ((i + 1) % n));
    // a, a+1 on this section; b, b+1 on the next.
    mesh.triangles.push_back({a, b, b + 1});
    mesh.triangles.push_back({a, b + 1, a + 1});
  }
}

// The same strip in blocks of one colour each, one block a section of the lap: each section has
// vertices of its own, so that a red kerb block ends crisply against the white one after it
// instead of fading into it across the section (the colour is interpolated between vertices).
void addBlockStrip(TriangleMesh& mesh, const Centerline& line, const Across& from, const Across& to, double up_m,
                   const std::function<Colour(int)>& colour) {
  const int n = line.size();
  for (int i = 0; i < n; ++i) {
    const auto a = static_cast<std::uint32_t>(mesh.vertices.size());
    const CenterlinePoint& p = line[i];
    const CenterlinePoint& q = line[(i + 1) % n];
    mesh.vertices.push_back(offset(p, from(p), up_m));
    mesh.vertices.push_back(offset(p, to(p), up_m));
    mesh.vertices.push_back(offset(q, from(q), up_m));
    mesh.vertices.push_back(offset(q, to(q), up_m));
    const Colour c = colour(i);
    for (int k = 0; k < 4; ++k) mesh.colours.push_back(c);
    // a, a+1 on this section; a+2, a+3 on the next (as addStrip's b, b+1).
    mesh.triangles.push_back({a, a + 2, a + 3});
    mesh.triangles.push_back({a, a + 3, a + 1});
  }
}

// The ground plane's height: a few centimetres under the lowest point of the road, so that it
// never shows through it (m).
double groundZ(const Centerline& line) { return line.extent().low.z - 0.05; }

// The road and the walls, at each point's edges or `runoff_m` beyond them with a run-off strip
// of `runoff` between, its triangles tagged so that a wheel's ray finds the surface (surface.h).
TriangleMesh collisionMesh(const Centerline& line, double wall_height, double runoff_m, Surface runoff) {
  TriangleMesh mesh;
  const std::function<Colour(int)> none;
  addStrip(mesh, line, rightEdge(), leftEdge(), 0, 0, false, none);           // Road.
  if (runoff_m > 0) {
    mesh.surfaces.resize(mesh.triangles.size(), Surface::Asphalt);
    addStrip(mesh, line, leftEdge(), leftEdge(-runoff_m), 0, 0, false, none);    // Left run-off.
    addStrip(mesh, line, rightEdge(-runoff_m), rightEdge(), 0, 0, false, none);  // Right run-off.
    mesh.surfaces.resize(mesh.triangles.size(), runoff);
  }
  addStrip(mesh, line, leftEdge(-runoff_m), leftEdge(-runoff_m), 0, wall_height, true, none);    // Left wall.
  addStrip(mesh, line, rightEdge(-runoff_m), rightEdge(-runoff_m), wall_height, 0, true, none);  // Right wall.
  if (runoff_m > 0) mesh.surfaces.resize(mesh.triangles.size(), Surface::Asphalt);
  return mesh;
}

// The visual walls, lower than the collision walls (report 5.1): what of the track casts shadows.
// Not where the circuit's dressing puts a guardrail (scenery_layout.h's barrierKinds, the rule the
// renderer dresses by): a guardrail stands on a verge in front of a sloping earth bank
// (scenery_meshes.cpp), and a wall there would stand up through the slope. The collision wall
// stays, unseen behind the rail.
TriangleMesh visualWalls(const Centerline& line, double runoff_m, bool city) {
  TriangleMesh mesh;
  const auto concrete = [](int) { return kConcrete; };
  // Section i is dressed with point i's kind (scenery_meshes.cpp's runs).
  const std::vector<BarrierKind> left = barrierKinds(line, 1, city), right = barrierKinds(line, -1, city);
  const auto noGuardrail = [](const std::vector<BarrierKind>& kinds) {
    return [&kinds](int i) { return kinds[static_cast<std::size_t>(i)] != BarrierKind::Guardrail; };
  };
  // The right wall from top to foot, so that both face the road.
  addStrip(mesh, line, leftEdge(-runoff_m), leftEdge(-runoff_m), 0, kVisualWallHeightM, true, concrete,
           noGuardrail(left));
  addStrip(mesh, line, rightEdge(-runoff_m), rightEdge(-runoff_m), kVisualWallHeightM, 0, true, concrete,
           noGuardrail(right));
  return mesh;
}

// The run-off strips in their own colour, between the road's edges and the walls.
TriangleMesh visualRunoff(const Centerline& line, double runoff_m, Surface runoff) {
  TriangleMesh mesh;
  const Colour colour = runoff == Surface::Gravel ? kRunoffGravel : kRunoffGrass;
  addStrip(mesh, line, leftEdge(), leftEdge(-runoff_m), 0, 0, false, [colour](int) { return colour; });
  addStrip(mesh, line, rightEdge(-runoff_m), rightEdge(), 0, 0, false, [colour](int) { return colour; });
  return mesh;
}

// The road with its markings and kerbs, and the ground: surfaces that only receive shadows.
TriangleMesh visualSurfaces(const Centerline& line, bool ground) {
  TriangleMesh mesh;
  // Blocks of whole sections, alternating, each about kKerbLengthM long (a section's length).
  const double section_m = line.size() > 1 ? line[1].distance_m - line[0].distance_m : kKerbLengthM;
  const int per_block = std::max(1, static_cast<int>(std::lround(kKerbLengthM / std::max(section_m, 0.1))));
  auto kerb = [per_block](int i) { return (i / per_block) % 2 == 0 ? kKerbRed : kKerbWhite; };
  addStrip(mesh, line, rightEdge(kKerbWidthM), leftEdge(kKerbWidthM), 0, 0, false, [](int) { return kAsphalt; });
  // Markings, a centimetre above the asphalt: white edge lines inside the kerbs and a dashed
  // centre line (dashes two points long, as long again between).
  addStrip(mesh, line, leftEdge(kKerbWidthM + kLineWidthM), leftEdge(kKerbWidthM), kMarkingLiftM, kMarkingLiftM,
           false, [](int) { return kLineWhite; });
  addStrip(mesh, line, rightEdge(kKerbWidthM), rightEdge(kKerbWidthM + kLineWidthM), kMarkingLiftM, kMarkingLiftM,
           false, [](int) { return kLineWhite; });
  addBlockStrip(mesh, line, fromCentre(-0.5 * kLineWidthM), fromCentre(0.5 * kLineWidthM), kMarkingLiftM,
                [](int i) { return (i / 2) % 2 == 0 ? kLineWhite : kAsphalt; });
  addBlockStrip(mesh, line, leftEdge(kKerbWidthM), leftEdge(), 0, kerb);
  addBlockStrip(mesh, line, rightEdge(), rightEdge(kKerbWidthM), 0, kerb);
  if (!ground) return mesh;
  // Ground: a plane under everything, a few centimetres down so it never shows through the road,
  // in squares of the renderer's chunk size so that it can be culled and drawn after what stands
  // on it (one quad would cover every pixel below the horizon before the road and the city do),
  // and cut away under the asphalt, where nothing would ever see it (ground_plane.h).
  GroundPlaneSettings plane;
  plane.cell_m = kGroundCellM;
  plane.margin_m = kGroundMarginM;
  plane.z_m = groundZ(line);
  plane.hole_follows_road = true;
  plane.hole_inset_m = kKerbWidthM;
  mesh.append(groundPlane(line, plane, kGrass));
  return mesh;
}

Error specError(const TrackSpec& spec, const std::string& expected, const std::string& got) {
  if (!spec.centerline_tumftm.empty()) {
    return Error{spec.file, spec.centerline_tumftm_line, "track.centerline_tumftm", expected, got};
  }
  return Error{spec.file, spec.points_line, "track.points", expected, got};
}

std::string at(const Vec3& p) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "near (%.0f, %.0f)", p.x, p.y);
  return buffer;
}

}  // namespace

Result<Track> buildImportedTrack(const TrackSpec& spec) {
  std::vector<double> halves;  // The CSV's own, where it has them (track build writes them).
  const Result<std::vector<Vec3>> points =
      readCenterlineCsv(spec.centerline_csv, Error{spec.file, spec.centerline_line, "track.centerline", "", ""}, &halves);
  if (!points) return points.error();
  const Result<TriangleMesh> collision = importMesh(
      spec.collision_mesh, Error{spec.file, spec.collision_mesh_line, "track.collision_mesh", "", ""});
  if (!collision) return collision.error();
  Track track;
  track.name = spec.name;
  track.sectors = spec.sectors;
  track.wall_height_m = spec.wall_height_m;
  const std::vector<Vec3> even = resampleClosed(points.value(), kCenterlinePoints);
  track.centerline = halves.empty() ? Centerline(even, 0.5 * spec.road_width_m)
                                    : Centerline(even, resampleClosedValues(points.value(), halves, kCenterlinePoints));
  track.collision = collision.value();
  // The road must be there to drive on: a surface under (or just over) the centre line, within
  // the walls' height, at 200 points round the lap.
  if (const int missing = firstPointWithoutSurface(track.centerline, track.collision, 200, spec.wall_height_m); missing >= 0) {
    return Error{spec.file, spec.collision_mesh_line, "track.collision_mesh",
                 "a collision mesh with the road's surface under the centerline (within wall_height_m)",
                 "no surface at centerline point " + std::to_string(missing) + " " + at(track.centerline[missing].position)};
  }
  if (spec.visual_mesh.empty()) {
    track.visual = visualWalls(track.centerline, 0, false);  // An imported track has no run-off (track_spec.cpp).
    track.visual.append(visualSurfaces(track.centerline, true));
  } else {
    const Result<TriangleMesh> visual = importMesh(
        spec.visual_mesh, Error{spec.file, spec.visual_mesh_line, "track.visual_mesh", "", ""});
    if (!visual) return visual.error();
    track.visual = visual.value();
  }
  return track;
}

// The road laid over a terrain: at each point as high as the ground anywhere across its width (so
// the ground never shows through it), smoothed along the lap so that the terrain's grid does not
// become bumps, and never below the ground after smoothing.
std::vector<Vec3> layOnTerrain(std::vector<Vec3> points, const Heightfield& terrain, const std::vector<double>& halves) {
  const Centerline flat(points, halves);
  std::vector<double> ground(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const CenterlinePoint& p = flat[static_cast<int>(i)];
    const double half = p.half_width_m;
    double h = -1e18;
    for (double across : {-half, -0.5 * half, 0.0, 0.5 * half, half}) {
      h = std::max(h, terrain.heightAt(p.position.x + p.left.x * across, p.position.y + p.left.y * across));
    }
    ground[i] = h + 0.05;
  }
  std::vector<double> z = ground;
  const int n = static_cast<int>(points.size());
  constexpr int kSmooth = 6;
  for (int pass = 0; pass < 3; ++pass) {
    std::vector<double> next(z.size());
    for (int i = 0; i < n; ++i) {
      double sum = 0;
      for (int k = -kSmooth; k <= kSmooth; ++k) sum += z[static_cast<std::size_t>(((i + k) % n + n) % n)];
      next[static_cast<std::size_t>(i)] = std::max(ground[static_cast<std::size_t>(i)], sum / (2 * kSmooth + 1));
    }
    z = next;
  }
  for (std::size_t i = 0; i < points.size(); ++i) points[i].z = z[i];
  return points;
}

Result<Track> buildTrack(const TrackSpec& spec, const TrackBuildOptions& options) {
  if (spec.imported()) return buildImportedTrack(spec);
  const Result<RoadControls> controlled = roadControls(spec);
  if (!controlled) return controlled.error();
  const RoadControls& controls = controlled.value();
  const std::vector<Vec3> dense = sampleClosedSpline(controls.points, kSamplesPerSegment);
  std::vector<Vec3> even = resampleClosed(dense, kCenterlinePoints);
  const std::vector<double> halves = halfWidthsAlong(controls, dense);
  const double widest = 2 * *std::max_element(halves.begin(), halves.end());
  Heightfield terrain;
  if (spec.terrain) {
    Result<Heightfield> loaded =
        loadHeightmap(spec.heightmap, Error{spec.file, spec.heightmap_line, "track.terrain.heightmap", "", ""});
    if (!loaded) return loaded.error();
    terrain = std::move(loaded.value());
    for (const Vec3& p : even) {
      if (std::fabs(p.x) > terrain.halfExtentM() - 20 || std::fabs(p.y) > terrain.halfExtentM() - 20) {
        return specError(spec, "a road inside the terrain (within " +
                                   std::to_string(static_cast<int>(terrain.halfExtentM())) + " m of the origin)",
                         "a point " + at(p));
      }
    }
    even = layOnTerrain(std::move(even), terrain, halves);
  }
  Track track;
  track.name = spec.name;
  track.sectors = spec.sectors;
  track.wall_height_m = spec.wall_height_m;
  std::vector<double> banking;
  if (controls.measured && !controls.banking_deg.empty()) {
    banking = alongSpline(controls.banking_deg, dense);
    for (double& b : banking) b *= kRadPerDeg;
  } else {
    banking = bankingAlong(controls, even);
  }
  track.centerline = Centerline(even, halves, banking);
  const Centerline& line = track.centerline;

  // A bend of radius under the half width folds the inner edge over itself.
  for (int i = 0; i < line.size(); ++i) {
    const double half = line[i].half_width_m;
    if (std::fabs(line[i].curvature) * half > 0.95) {
      return specError(spec, "bends wider than half the road width (radius > " +
                                 std::to_string(half) + " m)",
                       "a bend of radius " + std::to_string(1 / std::fabs(line[i].curvature)) +
                           " m " + at(line[i].position));
    }
  }
  // Nor may a run-off's inner edge fold over itself: its walls would cross.
  for (int i = 0; spec.runoff_m > 0 && i < line.size(); ++i) {
    const double out = line[i].half_width_m + spec.runoff_m;
    if (std::fabs(line[i].curvature) * out > 0.95) {
      return Error{spec.file, spec.points_line, "track.runoff_m",
                   "a run-off narrower than the bends' radius less half the road width", std::to_string(spec.runoff_m) +
                       " m beside a bend of radius " + std::to_string(1 / std::fabs(line[i].curvature)) + " m " +
                       at(line[i].position)};
    }
  }
  // Two parts of the lap closer than a road width (and its run-offs) that are not neighbours
  // along it: the road overlaps itself, unless one passes over the other on a bridge
  // (road_crossings.h).
  const RoadCrossings crossings = findCrossings(line, widest + 2 * spec.runoff_m);
  if (crossings.refused) {
    const RoadOverlap& o = *crossings.refused;
    const Vec3& a = line[o.i].position;
    char got[160];
    if (o.height_gap_m < kLevelSeparationM) {
      std::snprintf(got, sizeof got, "an overlap %s (points %d and %d of the lap)", at(a).c_str(), o.i, o.j);
    } else {
      std::snprintf(got, sizeof got, "a crossing %s only %.1f m above the road below (points %d and %d of the lap)",
                    at(a).c_str(), o.height_gap_m, o.i, o.j);
    }
    return specError(spec,
                     "a road that does not cross or touch itself, except over itself on a bridge at least " +
                         std::to_string(static_cast<int>(kBridgeClearanceM)) + " m above the road below",
                     got);
  }

  track.runoff_m = spec.runoff_m;
  track.collision = collisionMesh(line, spec.wall_height_m, spec.runoff_m, spec.runoff_surface);
  // What casts shadows first (walls, buildings), then what only receives them (road, ground).
  track.visual = visualWalls(line, spec.runoff_m, spec.city);
  if (crossings.any()) track.visual.append(bridgeStructures(line, crossings, groundZ(line)));
  if (spec.city) {
    // The planner draws every block of the grid over the lap's extent; a city of a few million
    // blocks (a track tens of kilometres across with 5 m blocks) would take minutes to plan and
    // more memory to draw than any GPU has.
    const Extent e = line.extent();
    const double block = spec.city_settings.block_m;
    const double blocks = std::ceil((e.high.x - e.low.x) / block) * std::ceil((e.high.y - e.low.y) / block);
    if (blocks > kMaxCityBlocks) {
      return Error{spec.file, spec.points_line, "track.city.block_m",
                   "a city of at most " + std::to_string(kMaxCityBlocks) + " blocks over the lap's extent (larger blocks)",
                   std::to_string(static_cast<long long>(blocks)) + " blocks of " + std::to_string(block) + " m"};
    }
    const std::vector<Building> city = planCity(line, spec.city_settings);
    track.visual.append(cityShells(city));
    track.occluders = cityOccluders(city, &terrain);
    if (options.visual_detail) {
      track.visual_detail = cityDetail(city);
      CityDetailSettings far;
      far.frames = false;
      track.visual_detail_far = cityDetail(city, far);
    }
  }
  track.visual_casters = track.visual.triangleCount();
  track.visual.append(visualSurfaces(line, terrain.empty()));
  if (spec.runoff_m > 0) track.visual.append(visualRunoff(line, spec.runoff_m, spec.runoff_surface));
  if (!terrain.empty()) track.visual.append(terrain.mesh());
  track.visual_one_sided = true;  // tests/assets/visual_winding_test.cpp holds the builder to it.
  track.terrain = std::move(terrain);
  return track;
}

}  // namespace redline
