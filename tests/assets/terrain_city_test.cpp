#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "assets/city_generator.h"
#include "assets/heightmap.h"
#include "assets/track_builder.h"
#include "assets/track_spec.h"
#include "scratch_dir.h"

namespace redline {
namespace {

namespace fs = std::filesystem;

Track shipped(const std::string& name) {
  return buildTrack(loadTrackSpec(std::string(REDLINE_DATA_DIR) + "/tracks/" + name + ".toml").value())
      .value();
}

fs::path writeRaw(const std::string& name, std::size_t bytes) {
  const fs::path dir = test::scratchDir("terrain");
  std::ofstream(dir / name, std::ios::binary) << std::string(bytes, '\x80');
  return dir / name;
}

}  // namespace

TEST(Heightmap, ReadsSixteenAndEightBitRaw) {
  const Result<Heightfield> h16 = loadHeightmap({writeRaw("a.raw", 9 * 9 * 2), 9, 16, 5, 100}, Error{});
  ASSERT_TRUE(h16.ok()) << h16.error().message();
  EXPECT_NEAR(h16.value().heightAt(0, 0), 0x8080 / 65535.0 * 100, 1e-3);
  const Result<Heightfield> h8 = loadHeightmap({writeRaw("b.raw", 9 * 9), 9, 8, 5, 100}, Error{});
  ASSERT_TRUE(h8.ok());
  EXPECT_NEAR(h8.value().heightAt(3, -7), 128 / 255.0 * 100, 1e-3);
  EXPECT_NEAR(h8.value().halfExtentM(), 20, 1e-12);
}

TEST(Heightmap, AFileOfTheWrongSizeSaysTheSizeExpected) {
  const Result<Heightfield> h =
      loadHeightmap({writeRaw("c.raw", 1000), 257, 16, 10, 60}, Error{"t.toml", 7, "track.terrain.heightmap", "", ""});
  ASSERT_FALSE(h.ok());
  EXPECT_EQ(h.error().key, "track.terrain.heightmap");
  EXPECT_EQ(h.error().line, 7);
  EXPECT_NE(h.error().expected.find("132098 bytes"), std::string::npos);
  EXPECT_NE(h.error().got.find("1000 bytes"), std::string::npos);
}

TEST(HillCircuit, TheRoadFollowsTheTerrainAndNeverSinksIntoIt) {
  const Track track = shipped("hill_circuit");
  ASSERT_FALSE(track.terrain.empty());
  double low = 1e9, high = -1e9;
  for (int i = 0; i < track.centerline.size(); ++i) {
    const CenterlinePoint& p = track.centerline[i];
    EXPECT_GE(p.position.z, track.terrain.heightAt(p.position.x, p.position.y));
    low = std::min(low, p.position.z);
    high = std::max(high, p.position.z);
    const CenterlinePoint& q = track.centerline[i + 1];
    const double grade = (q.position.z - p.position.z) / std::hypot(q.position.x - p.position.x, q.position.y - p.position.y);
    EXPECT_LT(std::fabs(grade), 0.08) << "at point " << i;
  }
  EXPECT_GT(high - low, 15);  // Really hilly.
  // The terrain is drawn with the road.
  EXPECT_GT(track.visual.triangleCount(), 2u * 256 * 256);
}

TEST(City, FillsTheInfieldClearOfTheRoadTheSameForTheSameSeed) {
  const Track track = shipped("greeble_city");
  CitySettings settings;
  int buildings = 0;
  const TriangleMesh city = generateCity(track.centerline, settings, &buildings);
  EXPECT_GT(buildings, 100);
  std::size_t tiers = 0;
  for (const Building& b : planCity(track.centerline, settings)) tiers += b.tiers.size();
  EXPECT_GT(tiers, static_cast<std::size_t>(buildings));  // Some towers stand on podiums.
  EXPECT_EQ(city.triangleCount(), tiers * 10);
  for (const Vec3& v : city.vertices) {
    EXPECT_TRUE(insideLap(track.centerline, v.x, v.y));
    const int i = track.centerline.nearest(v);
    const Vec3& p = track.centerline[i].position;
    EXPECT_GT(std::hypot(v.x - p.x, v.y - p.y), track.centerline[i].half_width_m + 5);
  }
  EXPECT_EQ(generateCity(track.centerline, settings).vertices.size(), city.vertices.size());
  settings.seed = 7;
  int other = 0;
  const TriangleMesh different = generateCity(track.centerline, settings, &other);
  EXPECT_NE(different.vertices.front().x, city.vertices.front().x);
}

}  // namespace redline
