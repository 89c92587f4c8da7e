#include "assets/scenery/scenery_layout.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace redline {
namespace {

// splitmix64: a placement's dice from its cell, so that the same track always gets the same trees.
std::uint64_t mix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}
double unit(std::uint64_t h) { return static_cast<double>(h >> 11) * (1.0 / 9007199254740992.0); }

// Value noise, about one feature a `cell` metres: woods and clearings rather than an even scatter.
double valueNoise(double x, double y, std::uint64_t seed) {
  const double fx = std::floor(x), fy = std::floor(y);
  const double tx = x - fx, ty = y - fy;
  auto at = [&](double i, double j) {
    return unit(mix(seed ^ mix(static_cast<std::uint64_t>(static_cast<std::int64_t>(i) * 73856093) ^
                               static_cast<std::uint64_t>(static_cast<std::int64_t>(j) * 19349663))));
  };
  const double sx = tx * tx * (3 - 2 * tx), sy = ty * ty * (3 - 2 * ty);
  const double a = at(fx, fy) + (at(fx + 1, fy) - at(fx, fy)) * sx;
  const double b = at(fx, fy + 1) + (at(fx + 1, fy + 1) - at(fx, fy + 1)) * sx;
  return a + (b - a) * sy;
}

Vec3 offsetAt(const CenterlinePoint& p, double left_m) {
  return {p.position.x + p.left.x * left_m, p.position.y + p.left.y * left_m, p.surfaceZ(left_m)};
}

double spacingM(const Centerline& line) { return line.length() / std::max(1, line.size()); }

// Whether (x, y) is on a grandstand's footprint, grown by `margin_m`.
bool onStand(const std::vector<Grandstand>& stands, double x, double y, double margin_m) {
  for (const Grandstand& g : stands) {
    // The stand's frame: u along its front, w back from it (away from the road).
    const double fx = std::cos(g.yaw_rad), fy = std::sin(g.yaw_rad);  // Towards the road.
    const double dx = x - g.front.x, dy = y - g.front.y;
    const double back = -(dx * fx + dy * fy);
    const double along = dx * -fy + dy * fx;
    if (back > -margin_m && back < g.depth_m + margin_m && std::fabs(along) < 0.5 * g.length_m + margin_m) return true;
  }
  return false;
}

}  // namespace

std::vector<double> smoothedCurvature(const Centerline& line, double window_m) {
  const int n = line.size();
  const int w = std::max(0, static_cast<int>(std::lround(window_m / spacingM(line))));
  std::vector<double> out(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    double sum = 0;
    for (int k = -w; k <= w; ++k) sum += line[i + k].curvature;
    out[static_cast<std::size_t>(i)] = sum / (2 * w + 1);
  }
  return out;
}

std::vector<BarrierKind> barrierKinds(const Centerline& line, int side, bool city, const ScenerySettings& s) {
  const int n = line.size();
  std::vector<BarrierKind> kinds(static_cast<std::size_t>(n), BarrierKind::Guardrail);
  if (city) {
    std::fill(kinds.begin(), kinds.end(), BarrierKind::Concrete);
    return kinds;
  }
  const std::vector<double> k = smoothedCurvature(line, s.curvature_window_m);
  const double spacing = spacingM(line);
  const int exit_points = static_cast<int>(std::lround(s.tyre_exit_m / spacing));
  // Outside of a bend: a left-hander (curvature > 0) throws the car to the right (side −1).
  std::vector<bool> tyres(static_cast<std::size_t>(n), false);
  for (int i = 0; i < n; ++i) {
    const double ki = k[static_cast<std::size_t>(i)];
    if (ki * side < 0 && std::fabs(ki) * s.tyre_wall_radius_m >= 1) {
      for (int e = 0; e <= exit_points; ++e) tyres[static_cast<std::size_t>(line.wrap(i + e))] = true;
    }
  }
  for (int i = 0; i < n; ++i) {
    const double d = line[i].distance_m;
    const double from_start = std::min(d, line.length() - d);
    if (tyres[static_cast<std::size_t>(i)]) {
      kinds[static_cast<std::size_t>(i)] = BarrierKind::TyreWall;
    } else if (from_start <= s.main_straight_m) {
      kinds[static_cast<std::size_t>(i)] = BarrierKind::Concrete;
    }
  }
  return kinds;
}

std::vector<int> brakingPoints(const Centerline& line, const ScenerySettings& s) {
  const int n = line.size();
  const std::vector<double> k = smoothedCurvature(line, s.curvature_window_m);
  const int window = static_cast<int>(std::lround(s.straight_before_brake_m / spacingM(line)));
  if (window <= 0 || window >= n) return {};
  std::vector<int> out;
  auto curv = [&](int i) { return std::fabs(k[static_cast<std::size_t>(line.wrap(i))]); };
  for (int i = 0; i < n; ++i) {
    // The bend begins here: tight enough now, not at the point before.
    if (curv(i) * s.brake_radius_m < 1 || curv(i - 1) * s.brake_radius_m >= 1) continue;
    // Most of the road before it is a straight: 80 % of it, so that a kink or the bend's own
    // entry curve does not hide a straight.
    int straight = 0;
    for (int j = 1; j <= window; ++j) straight += curv(i - j) * s.straight_radius_m < 1 ? 1 : 0;
    if (straight * 5 >= window * 4) out.push_back(i);
  }
  return out;
}

double distanceBeyondRoadEdge(const Centerline& line, const Vec3& p) {
  double best = std::numeric_limits<double>::infinity();
  const int n = line.size();
  for (int i = 0; i < n; ++i) {
    const CenterlinePoint& a = line[i];
    const CenterlinePoint& b = line[i + 1];
    const double ux = b.position.x - a.position.x, uy = b.position.y - a.position.y;
    const double len2 = ux * ux + uy * uy;
    const double t = len2 > 0 ? std::clamp(((p.x - a.position.x) * ux + (p.y - a.position.y) * uy) / len2, 0.0, 1.0) : 0;
    const double dx = p.x - (a.position.x + t * ux), dy = p.y - (a.position.y + t * uy);
    const double half = a.half_width_m + t * (b.half_width_m - a.half_width_m);
    best = std::min(best, std::hypot(dx, dy) - half);
  }
  return best;
}

double groundHeight(const Track& track, double x, double y) {
  if (!track.terrain.empty()) return track.terrain.heightAt(x, y);
  // assets/track_builder.cpp's groundZ: the flat ground 5 cm under the road's lowest point.
  return track.centerline.extent().low.z - 0.05;
}

Centerline wallLine(const Track& track) {
  const Centerline& road = track.centerline;
  if (track.runoff_m <= 0) return road;
  std::vector<Vec3> points;
  std::vector<double> half_widths, banking;
  for (int i = 0; i < road.size(); ++i) {
    points.push_back(road[i].position);
    half_widths.push_back(road[i].half_width_m + track.runoff_m);
    banking.push_back(road[i].banking_rad);
  }
  return Centerline(points, half_widths, banking);
}

SceneryLayout layScenery(const Track& track, const ScenerySettings& s) {
  const Centerline walls = wallLine(track);
  const Centerline& line = walls;
  SceneryLayout out;
  const int n = line.size();
  if (n < 4) return out;
  // A track with buildings is a city (assets/city_generator.h): its walls are concrete kerbs,
  // its verges pavements under street lamps, with no room for trees or stands.
  out.city = !track.occluders.empty();
  const double spacing = spacingM(line);

  // Barriers, side by side, merged into runs of one kind.
  out.fenced.assign(static_cast<std::size_t>(2 * n), false);
  for (int side : {1, -1}) {
    const std::vector<BarrierKind> kinds = barrierKinds(line, side, out.city, s);
    int first = 0;
    for (int i = 1; i <= n; ++i) {
      if (i < n && kinds[static_cast<std::size_t>(i)] == kinds[static_cast<std::size_t>(first)]) continue;
      out.barriers.push_back({side, first, i - first, kinds[static_cast<std::size_t>(first)]});
      first = i;
    }
    // Catch fences where people stand: behind the concrete of the straight and the tyres of the
    // bends' outsides. Not in a city: its kerbs have pavements and buildings behind them.
    if (!out.city) {
      for (int i = 0; i < n; ++i) {
        const BarrierKind k = kinds[static_cast<std::size_t>(i)];
        out.fenced[static_cast<std::size_t>(2 * i + (side > 0 ? 0 : 1))] = k != BarrierKind::Guardrail;
      }
    }
  }

  // Which side is the outside of the lap: the turning adds up to +2π on a lap run anticlockwise
  // (infield on the left), −2π clockwise. A figure eight's adds to nothing: either side will do.
  double turning = 0;
  for (int i = 0; i < n; ++i) turning += line[i].curvature * spacing;
  const int outside = turning >= 0 ? -1 : 1;

  // The gantry over the start line, its feet 1.5 m beyond the walls.
  {
    const CenterlinePoint& p = line[0];
    const Vec3 l = offsetAt(p, p.half_width_m + 1.5), r = offsetAt(p, -(p.half_width_m + 1.5));
    out.gantry.left_foot = {l.x, l.y, groundHeight(track, l.x, l.y)};
    out.gantry.right_foot = {r.x, r.y, groundHeight(track, r.x, r.y)};
    out.gantry.facing = {-p.tangent.x, -p.tangent.y, 0};
  }

  // Grandstands on the outside of the main straight: one beside the grid, one past the line, each
  // where the straight is straight enough that its front stays clear of the road.
  if (!out.city) {
    for (double along : {-55.0, 45.0}) {
      const int i = line.wrap(static_cast<int>(std::lround(along / spacing)));
      const CenterlinePoint& p = line[i];
      Grandstand g;
      const double set_back = p.half_width_m + 5.0;  // Behind the wall and its fence.
      const Vec3 f = offsetAt(p, outside * set_back);
      g.front = {f.x, f.y, groundHeight(track, f.x, f.y)};
      g.yaw_rad = std::atan2(-outside * p.left.y, -outside * p.left.x);  // Facing the road.
      // Its corners and its front's length, all off the road by 3 m at least.
      const double fx = std::cos(g.yaw_rad), fy = std::sin(g.yaw_rad);
      bool clear = true;
      for (double a = -0.5; a <= 0.5; a += 0.125) {
        for (double b : {0.0, g.depth_m}) {
          const Vec3 q{g.front.x - fy * a * g.length_m - fx * b, g.front.y + fx * a * g.length_m - fy * b, 0};
          clear = clear && distanceBeyondRoadEdge(line, q) > 3.0;
        }
      }
      if (clear) out.stands.push_back(g);
    }
  }

  // Distance boards before each braking zone, on the outside of the coming bend (where the
  // driver lines up for it), 1.2 m behind the wall.
  const std::vector<double> k = smoothedCurvature(line, s.curvature_window_m);
  out.braking_points = out.city ? std::vector<int>{} : brakingPoints(line, s);
  for (int b : out.braking_points) {
    const int side = k[static_cast<std::size_t>(b)] > 0 ? -1 : 1;
    for (int metres : {300, 200, 100}) {
      const int i = line.wrap(b - static_cast<int>(std::lround(metres / spacing)));
      const CenterlinePoint& p = line[i];
      const Vec3 at = offsetAt(p, side * (p.half_width_m + 1.2));
      out.boards.push_back({{at.x, at.y, groundHeight(track, at.x, at.y)}, {-p.tangent.x, -p.tangent.y, 0}, metres, i});
    }
  }

  if (out.city) {
    // Street lamps every 36 m along both kerbs, staggered, 0.6 m behind the wall.
    const int every = std::max(1, static_cast<int>(std::lround(36.0 / spacing)));
    for (int i = 0; i < n; i += every) {
      for (int side : {1, -1}) {
        const CenterlinePoint& p = line[i + (side > 0 ? 0 : every / 2)];
        const Vec3 at = offsetAt(p, side * (p.half_width_m + 0.6));
        out.lamps.push_back({{at.x, at.y, p.surfaceZ(side * p.half_width_m)},
                             std::atan2(-side * p.left.y, -side * p.left.x), 1.0});
      }
    }
    // A zebra crossing every 240 m, none on the grid or the start line.
    const int cross_every = std::max(1, static_cast<int>(std::lround(240.0 / spacing)));
    for (int i = cross_every; i + cross_every / 2 < n; i += cross_every) out.crossings.push_back({i});
    return out;
  }

  // Trees and bushes: a jittered grid over the lap's box, kept where the woods' noise says and
  // where the ground is clear of the road, the stands and the gantry.
  const Extent e = line.extent();
  const double cell = s.tree_spacing_m;
  const double reach = s.tree_reach_m;
  const int nx = static_cast<int>(std::ceil((e.high.x - e.low.x + 2 * reach) / cell));
  const int ny = static_cast<int>(std::ceil((e.high.y - e.low.y + 2 * reach) / cell));
  const Vec3& start = line[0].position;
  for (int gy = 0; gy < ny; ++gy) {
    for (int gx = 0; gx < nx; ++gx) {
      const std::uint64_t h = mix(s.seed ^ mix(static_cast<std::uint64_t>(gy) * 1000003u + static_cast<std::uint64_t>(gx)));
      const double x = e.low.x - reach + (gx + unit(h)) * cell;
      const double y = e.low.y - reach + (gy + unit(mix(h))) * cell;
      const double woods = valueNoise(x / 90.0, y / 90.0, s.seed);
      const double roll = unit(mix(h + 1));
      if (std::hypot(x - start.x, y - start.y) < 30 || onStand(out.stands, x, y, 4.0)) continue;
      // The cheap test first: most of the box is far from the road or too near it.
      const double beyond = distanceBeyondRoadEdge(line, {x, y, 0});
      if (beyond < s.bush_clearance_m || beyond > reach) continue;
      PropPlacement prop{{x, y, groundHeight(track, x, y)}, 2 * std::numbers::pi * unit(mix(h + 2)),
                         0.75 + 0.5 * unit(mix(h + 3))};
      if (beyond >= s.tree_clearance_m && woods > 0.42 && roll < 0.85) {
        out.trees.push_back(prop);
      } else if (beyond < s.tree_clearance_m + 12 && roll < 0.35) {
        prop.scale *= 0.9;
        out.bushes.push_back(prop);
      }
    }
  }
  // A fixed shuffle: the first k of each list are an even thinning of the whole (density by preset).
  auto shuffle = [&](std::vector<PropPlacement>& v, std::uint64_t salt) {
    for (std::size_t i = v.size(); i > 1; --i) {
      const std::size_t j = static_cast<std::size_t>(mix(s.seed ^ salt ^ i) % i);
      std::swap(v[i - 1], v[j]);
    }
  };
  shuffle(out.trees, 0x7e1);
  shuffle(out.bushes, 0xb05);
  return out;
}

}  // namespace redline
