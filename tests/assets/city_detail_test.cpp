#include "assets/city_detail.h"

#include <gtest/gtest.h>

#include <cmath>

#include "assets/track_builder.h"
#include "assets/track_spec.h"

namespace redline {
namespace {

Track greebleCity(bool detail) {
  return buildTrack(loadTrackSpec(std::string(REDLINE_DATA_DIR) + "/tracks/greeble_city.toml").value(),
                    TrackBuildOptions{detail})
      .value();
}

Building lowBlock(Facade facade) {
  Building b;
  b.frame = {100, 50, 0.3};
  b.facade = facade;
  b.tiers.push_back({0, 0, 10, 6, 0, 14});  // 20 m × 12 m, four storeys of 3.5 m.
  b.detail_seed = 42;
  return b;
}

TEST(CityPlan, TowersStepBackOnTheTierBelow) {
  const Track track = greebleCity(false);
  const std::vector<Building> city = planCity(track.centerline, CitySettings{});
  int towers = 0;
  for (const Building& b : city) {
    ASSERT_FALSE(b.tiers.empty());
    for (std::size_t t = 1; t < b.tiers.size(); ++t) {
      const FrameBox& below = b.tiers[t - 1];
      const FrameBox& tier = b.tiers[t];
      EXPECT_DOUBLE_EQ(tier.z0, below.z1);  // Stands on the roof below, no gap, no overlap.
      EXPECT_LE(std::fabs(tier.u - below.u) + tier.half_u, below.half_u + 1e-9);
      EXPECT_LE(std::fabs(tier.v - below.v) + tier.half_v, below.half_v + 1e-9);
    }
    if (b.tiers.size() > 1) ++towers;
    if (b.tiers.back().z1 - b.tiers.front().z0 <= CitySettings{}.podium_above_m) {
      EXPECT_EQ(b.tiers.size(), 1u);
    }
  }
  EXPECT_GT(towers, 10);
}

TEST(CityPlan, EveryOccluderIsSolidBuildingAndTheTrackCarriesOnePerTier) {
  // A renderer culls what an occluder hides, so an occluder must never reach out of the shells.
  const Track track = greebleCity(false);
  const std::vector<Building> city = planCity(track.centerline, CitySettings{});
  const std::vector<Occluder> occluders = cityOccluders(city);
  std::size_t tiers = 0, k = 0;
  for (const Building& b : city) {
    const double c = std::cos(b.frame.angle_rad), s = std::sin(b.frame.angle_rad);
    const auto inside = [&](double x, double y, double z) {
      const double u = (x - b.frame.x) * c + (y - b.frame.y) * s, v = -(x - b.frame.x) * s + (y - b.frame.y) * c;
      for (const FrameBox& t : b.tiers) {
        if (std::fabs(u - t.u) <= t.half_u + 1e-6 && std::fabs(v - t.v) <= t.half_v + 1e-6 && z >= t.z0 - 1e-6 &&
            z <= t.z1 + 1e-6) {
          return true;
        }
      }
      return false;
    };
    for (std::size_t t = 0; t < b.tiers.size(); ++t, ++k) {
      const Occluder& o = occluders[k];
      EXPECT_DOUBLE_EQ(o.top_m, b.tiers[t].z1);
      for (int i = 0; i <= 4; ++i) {
        for (int j = 0; j <= 4; ++j) {
          for (int h = 0; h <= 4; ++h) {
            // A grid over the box: between corners 0, 1 and 3 of the footprint, bottom to top.
            const double a = i / 4.0, e = j / 4.0;
            const Vec3& p0 = o.footprint[0];
            const Vec3& p1 = o.footprint[1];
            const Vec3& p3 = o.footprint[3];
            const double x = p0.x + a * (p1.x - p0.x) + e * (p3.x - p0.x);
            const double y = p0.y + a * (p1.y - p0.y) + e * (p3.y - p0.y);
            const double z = o.bottom_m + h / 4.0 * (o.top_m - o.bottom_m);
            ASSERT_TRUE(inside(x, y, z)) << "building at " << b.frame.x << ", " << b.frame.y << " tier " << t;
          }
        }
      }
    }
    tiers += b.tiers.size();
  }
  EXPECT_EQ(occluders.size(), tiers);
  EXPECT_EQ(track.occluders.size(), tiers);
  EXPECT_GT(tiers, 100u);
}

TEST(CityPlan, OnATerrainABuildingOverADipIsNoOccluder) {
  // Two blocks with their feet at 0 m on a terrain at 0 m, with a 3 m dip under the second:
  // its shell has no floor, so from the street it can be seen under, and it must hide nothing.
  Heightfield terrain;
  terrain.samples = 41;
  terrain.cell_m = 10;  // 400 m square round the origin.
  terrain.heights_m.assign(41 * 41, 0.0f);
  Building on_ground = lowBlock(Facade::Concrete);  // At (100, 50).
  on_ground.tiers.push_back({0, 0, 5, 3, 14, 30});  // And a tower: every tier goes or none.
  Building over_dip = lowBlock(Facade::Brick);
  over_dip.frame = {-100, -50, 0.0};
  const auto at = [](double x) { return static_cast<std::size_t>(std::lround((x + 200) / 10)); };
  terrain.heights_m[at(-50) * 41 + at(-100)] = -3.0f;  // A sample right under it.
  const std::vector<Occluder> flat = cityOccluders({on_ground, over_dip});
  EXPECT_EQ(flat.size(), 3u);
  const std::vector<Occluder> hilly = cityOccluders({on_ground, over_dip}, &terrain);
  ASSERT_EQ(hilly.size(), 2u);
  for (const Occluder& o : hilly) EXPECT_GT(o.footprint[0].x, 0.0) << "the block over the dip stayed";
  // A rise under a building is no gap: the ground is above its foot there.
  terrain.heights_m[at(-50) * 41 + at(-100)] = 4.0f;
  EXPECT_EQ(cityOccluders({on_ground, over_dip}, &terrain).size(), 3u);
}

TEST(CityDetail, AFourStoreyBlockHasAFramedWindowInEveryBayOfEveryFloor) {
  const TriangleMesh mesh = cityDetail({lowBlock(Facade::Concrete)});
  // Bays of 3.2 m: 6 along each 20 m face, 3 along each 12 m face; 18 a floor, 72 in all, ten
  // triangles each. Ledges at the three upper floors (12 each), the parapet (24), and one to three
  // roof boxes (10 each).
  const std::size_t fixed = 72 * 10 + 3 * 12 + 24;
  EXPECT_GE(mesh.triangleCount(), fixed + 10);
  EXPECT_LE(mesh.triangleCount(), fixed + 30);
  EXPECT_EQ(mesh.colours.size(), mesh.vertices.size());
}

TEST(CityDetail, FromAfarAWindowIsItsPaneAloneWhereTheFramedPaneStands) {
  const Building b = lowBlock(Facade::Concrete);
  CityDetailSettings far;
  far.frames = false;
  const TriangleMesh near_mesh = cityDetail({b});
  const TriangleMesh far_mesh = cityDetail({b}, far);
  ASSERT_LT(far_mesh.triangleCount(), near_mesh.triangleCount() / 2);
  // Every far vertex is a near one: the panes (and ledges, parapet, plant) stay where they were,
  // so nothing moves when a chunk changes level.
  for (const Vec3& v : far_mesh.vertices) {
    bool found = false;
    for (const Vec3& w : near_mesh.vertices) found = found || (v.x == w.x && v.y == w.y && v.z == w.z);
    ASSERT_TRUE(found) << v.x << ", " << v.y << ", " << v.z;
  }
  // Curtain glass has no frames to leave out.
  const Building glass = lowBlock(Facade::CurtainGlass);
  EXPECT_EQ(cityDetail({glass}, far).triangleCount(), cityDetail({glass}).triangleCount());
}

TEST(CityDetail, CurtainGlassHasUnframedPanesAndNoLedges) {
  const TriangleMesh mesh = cityDetail({lowBlock(Facade::CurtainGlass)});
  // Bays of 1.8 m: 11 and 6 a face, 34 a floor, 136 panes of two triangles; the parapet; the roof.
  const std::size_t fixed = 136 * 2 + 24;
  EXPECT_GE(mesh.triangleCount(), fixed + 10);
  EXPECT_LE(mesh.triangleCount(), fixed + 30);
}

TEST(CityDetail, StaysOnItsBuildingAndIsTheSameForTheSameSeed) {
  const Building b = lowBlock(Facade::Brick);
  const TriangleMesh mesh = cityDetail({b});
  const double c = std::cos(-b.frame.angle_rad), s = std::sin(-b.frame.angle_rad);
  for (const Vec3& v : mesh.vertices) {
    // Back in the building's frame: within its footprint, grown by the ledges' overhang.
    const double dx = v.x - b.frame.x, dy = v.y - b.frame.y;
    const double u = dx * c - dy * s, w = dx * s + dy * c;
    EXPECT_LE(std::fabs(u), 10 + 0.2);
    EXPECT_LE(std::fabs(w), 6 + 0.2);
    EXPECT_GE(v.z, 0.0);
    EXPECT_LE(v.z, 14 + 4.0 + 1e-9);  // The roof plant is at most 4 m tall.
  }
  const TriangleMesh again = cityDetail({b});
  ASSERT_EQ(again.vertices.size(), mesh.vertices.size());
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) EXPECT_EQ(again.vertices[i].x, mesh.vertices[i].x);
}

TEST(CityDetail, BuiltOnlyWhenATrackIsBuiltToBeDrawn) {
  EXPECT_EQ(greebleCity(false).visual_detail.triangleCount(), 0u);
  const Track drawn = greebleCity(true);
  EXPECT_GT(drawn.visual_detail.triangleCount(), 20 * drawn.visual.triangleCount());
}

}  // namespace
}  // namespace redline
