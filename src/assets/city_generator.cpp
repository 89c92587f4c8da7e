#include "assets/city_generator.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "core/split_mix.h"

namespace redline {
namespace {

// How far (x, y) is outside the road's edge, each point's own half width off its centre (m).
double distanceToRoadEdge(const Centerline& line, double x, double y) {
  double best = 1e18;
  for (int i = 0; i < line.size(); i += 2) {
    const Vec3& p = line[i].position;
    best = std::min(best, std::sqrt((p.x - x) * (p.x - x) + (p.y - y) * (p.y - y)) - line[i].half_width_m);
  }
  return best;
}

VertexColour scaled(VertexColour c, float k) { return {c[0] * k, c[1] * k, c[2] * k}; }

// The walls' colour: weathered concrete, sandstone, brick, or the dark mullions of a glass tower.
VertexColour wallColour(Facade facade, float shade) {
  switch (facade) {
    case Facade::Concrete: return {shade, shade * 0.98f, shade * 0.94f};
    case Facade::Sandstone: return scaled({0.80f, 0.71f, 0.56f}, 0.75f + 0.3f * shade);
    case Facade::Brick: return scaled({0.58f, 0.32f, 0.25f}, 0.8f + 0.3f * shade);
    case Facade::CurtainGlass: return scaled({0.30f, 0.35f, 0.40f}, 0.8f + 0.3f * shade);
  }
  return {shade, shade, shade};
}

}  // namespace

bool insideLap(const Centerline& line, double x, double y) {
  bool inside = false;
  for (int i = 0, n = line.size(); i < n; ++i) {
    const Vec3& a = line[i].position;
    const Vec3& b = line[i + 1].position;
    if ((a.y > y) != (b.y > y) && x < a.x + (y - a.y) * (b.x - a.x) / (b.y - a.y)) inside = !inside;
  }
  return inside;
}

std::vector<Building> planCity(const Centerline& line, const CitySettings& cfg) {
  const Extent extent = line.extent();
  const double ground = extent.low.z;
  SplitMix random(cfg.seed);
  std::vector<Building> city;
  for (double y = extent.low.y + 0.5 * cfg.block_m; y < extent.high.y; y += cfg.block_m) {
    for (double x = extent.low.x + 0.5 * cfg.block_m; x < extent.high.x; x += cfg.block_m) {
      // Draw every block's numbers, built or not, so one block's fate never shifts another's.
      const double w = random.uniform(cfg.min_footprint_m, cfg.max_footprint_m);
      const double d = random.uniform(cfg.min_footprint_m, cfg.max_footprint_m);
      const double h = random.uniform(0, 1);
      const double angle = random.uniform(-0.12, 0.12);
      const auto shade = static_cast<float>(random.uniform(0.45, 0.8));
      const double facade_pick = random.uniform(0, 1);
      const double podium_share = random.uniform(0.22, 0.4);
      const double tower_scale = random.uniform(0.55, 0.8);
      const double offset_u = random.uniform(-1, 1), offset_v = random.uniform(-1, 1);
      const double crown_pick = random.uniform(0, 1), crown_at = random.uniform(0.78, 0.88);
      const std::uint64_t detail_seed = random.next();
      // Off the grid by whatever room the block leaves, so the streets do not run dead straight.
      const double room = std::max(0.0, 0.5 * (cfg.block_m - std::max(w, d)));
      const double bx = x + random.uniform(-room, room);
      const double by = y + random.uniform(-room, room);
      if (!insideLap(line, bx, by)) continue;
      const double reach = 0.5 * std::hypot(w, d);
      if (distanceToRoadEdge(line, bx, by) - reach < cfg.clearance_m) continue;

      Building b;
      b.frame = {bx, by, angle};
      // Taller towards the middle of the infield, as a city centre is.
      const double height = cfg.min_height_m + (cfg.max_height_m - cfg.min_height_m) * h * h;
      if (height > 45 && facade_pick < 0.55) {
        b.facade = Facade::CurtainGlass;
      } else {
        const double pick = std::fmod(facade_pick * 7.0, 1.0);  // Independent of the glass choice.
        b.facade = pick < 0.35 ? Facade::Concrete : pick < 0.65 ? Facade::Sandstone : Facade::Brick;
      }
      b.wall = wallColour(b.facade, shade);
      b.detail_seed = detail_seed;
      if (height <= cfg.podium_above_m) {
        b.tiers.push_back({0, 0, 0.5 * w, 0.5 * d, ground, ground + height});
      } else {
        // A podium at street level, the tower set back on it, off centre by up to 60% of the room.
        const double top_of_podium = ground + podium_share * height;
        const double tu = 0.5 * w * tower_scale, tv = 0.5 * d * tower_scale;
        const FrameBox tower{0.6 * offset_u * (0.5 * w - tu), 0.6 * offset_v * (0.5 * d - tv), tu, tv,
                             top_of_podium, ground + height};
        b.tiers.push_back({0, 0, 0.5 * w, 0.5 * d, ground, top_of_podium});
        if (height > 50 && crown_pick < 0.5) {
          // The tallest step back once more near the top.
          const double split = ground + crown_at * height;
          b.tiers.push_back({tower.u, tower.v, tu, tv, top_of_podium, split});
          b.tiers.push_back({tower.u, tower.v, 0.75 * tu, 0.75 * tv, split, ground + height});
        } else {
          b.tiers.push_back(tower);
        }
      }
      city.push_back(std::move(b));
    }
  }
  return city;
}

TriangleMesh cityShells(const std::vector<Building>& buildings) {
  TriangleMesh mesh;
  const VertexColour roof{0.35f, 0.35f, 0.37f};
  for (const Building& b : buildings) {
    for (const FrameBox& tier : b.tiers) addBox(mesh, b.frame, tier, b.wall, roof);
  }
  return mesh;
}

namespace {

// The lowest the drawn terrain comes under the footprint, or less: the terrain is flat between
// its samples (two triangles a cell), so it is no lower than the lowest sample of the cells the
// footprint's bounding box touches.
double lowestGroundUnder(const Heightfield& terrain, const std::array<Vec3, 4>& footprint) {
  double x0 = footprint[0].x, x1 = x0, y0 = footprint[0].y, y1 = y0;
  for (const Vec3& p : footprint) x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
  const auto index = [&](double v) {
    return std::clamp(static_cast<int>(std::floor((v + terrain.halfExtentM()) / terrain.cell_m)), 0, terrain.samples - 1);
  };
  double lowest = std::numeric_limits<double>::infinity();
  for (int j = index(y0); j <= std::min(index(y1) + 1, terrain.samples - 1); ++j) {
    for (int i = index(x0); i <= std::min(index(x1) + 1, terrain.samples - 1); ++i) {
      lowest = std::min(lowest, static_cast<double>(terrain.heights_m[static_cast<std::size_t>(j * terrain.samples + i)]));
    }
  }
  return lowest;
}

}  // namespace

std::vector<Occluder> cityOccluders(const std::vector<Building>& buildings, const Heightfield* terrain) {
  std::vector<Occluder> out;
  for (const Building& b : buildings) {
    for (const FrameBox& t : b.tiers) {
      // Each tier reaches down to the building's foot: it stands within the tier below it, so the
      // column under it is solid too, and a culler sees no seam at the step back (where the
      // coarse pixels on the line would be covered half by each box, wholly by neither).
      const double u0 = t.u - t.half_u, u1 = t.u + t.half_u, v0 = t.v - t.half_v, v1 = t.v + t.half_v;
      out.push_back({{b.frame.at(u0, v0, 0), b.frame.at(u1, v0, 0), b.frame.at(u1, v1, 0), b.frame.at(u0, v1, 0)},
                     b.tiers.front().z0,
                     t.z1});
    }
    if (terrain != nullptr && !terrain->empty()) {
      const FrameBox& foot = b.tiers.front();
      const std::array<Vec3, 4> corners{b.frame.at(foot.u - foot.half_u, foot.v - foot.half_v, 0),
                                        b.frame.at(foot.u + foot.half_u, foot.v - foot.half_v, 0),
                                        b.frame.at(foot.u + foot.half_u, foot.v + foot.half_v, 0),
                                        b.frame.at(foot.u - foot.half_u, foot.v + foot.half_v, 0)};
      if (lowestGroundUnder(*terrain, corners) < foot.z0) out.resize(out.size() - b.tiers.size());
    }
  }
  return out;
}

TriangleMesh generateCity(const Centerline& line, const CitySettings& settings, int* buildings) {
  const std::vector<Building> plan = planCity(line, settings);
  if (buildings) *buildings = static_cast<int>(plan.size());
  return cityShells(plan);
}

}  // namespace redline
