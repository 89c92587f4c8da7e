// A track written out by `redline track build` and read back through assimp drives the same.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "assets/mesh_export.h"
#include "assets/mesh_import.h"
#include "assets/track_builder.h"
#include "assets/track_spec.h"
#include "sim/race/race.h"
#include "test_car.h"
#include "scratch_dir.h"

namespace redline {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  return test::scratchDir("mesh/" + name);
}

Track generated() {
  return buildTrack(loadTrackSpec(std::string(REDLINE_DATA_DIR) + "/tracks/greeble_city.toml").value())
      .value();
}

}  // namespace

TEST(MeshRoundTrip, TheExportedColladaTrackDrivesWithinHalfAPercent) {
  const Track original = generated();
  const fs::path dir = scratch("greeble");
  ASSERT_TRUE(exportTrack(original, 2 * original.centerline[0].half_width_m, dir).ok());
  const Result<TrackSpec> spec = loadTrackSpec(dir / "track.toml");
  ASSERT_TRUE(spec.ok()) << spec.error().message();
  ASSERT_TRUE(spec.value().imported());
  const Result<Track> imported = buildTrack(spec.value());
  ASSERT_TRUE(imported.ok()) << imported.error().message();
  EXPECT_EQ(imported.value().collision.triangleCount(), original.collision.triangleCount());
  EXPECT_EQ(imported.value().visual.triangleCount(), original.visual.triangleCount());
  EXPECT_NEAR(imported.value().centerline.length(), original.centerline.length(), 0.01);

  const RaceResult a = runRace(original, test::shippedR8(), RaceOptions{});
  const RaceResult b = runRace(imported.value(), test::shippedR8(), RaceOptions{});
  ASSERT_TRUE(a.cars[0].best_lap_s && b.cars[0].best_lap_s);
  EXPECT_NEAR(*b.cars[0].best_lap_s, *a.cars[0].best_lap_s, 0.005 * *a.cars[0].best_lap_s);
  EXPECT_EQ(b.cars[0].wall_hits, 0);
}

TEST(MeshImport, ReadsTheObjWithItsColours) {
  const Track original = generated();
  const fs::path dir = scratch("obj");
  ASSERT_TRUE(exportTrack(original, 12, dir).ok());
  const Result<TriangleMesh> mesh = importMesh(dir / "visual.obj", Error{});
  ASSERT_TRUE(mesh.ok()) << mesh.error().message();
  EXPECT_EQ(mesh.value().triangleCount(), original.visual.triangleCount());
  EXPECT_EQ(mesh.value().colours.size(), mesh.value().vertices.size());
}

TEST(MeshImport, AMissingMeshFileNamesTheSpecLineAndKey) {
  const fs::path dir = scratch("missing");
  std::ofstream(dir / "track.toml") << "[track]\nname = \"x\"\nroad_width_m = 12\nwall_height_m = 5\n"
                                       "sectors = 3\ncollision_mesh = \"nope.dae\"\ncenterline = \"c.csv\"\n";
  std::ofstream(dir / "c.csv") << "index,x_m,y_m,z_m\n0,0,0,0\n1,100,0,0\n2,100,100,0\n3,0,100,0\n";
  const Result<TrackSpec> spec = loadTrackSpec(dir / "track.toml");
  ASSERT_TRUE(spec.ok());
  const Result<Track> track = buildTrack(spec.value());
  ASSERT_FALSE(track.ok());
  EXPECT_EQ(track.error().key, "track.collision_mesh");
  EXPECT_EQ(track.error().line, 6);
  EXPECT_NE(track.error().got.find("nope.dae"), std::string::npos);
}

TEST(MeshImport, AFileThatIsNotAMesh) {
  const fs::path dir = scratch("garbage");
  std::ofstream(dir / "bad.dae") << "this is not collada";
  const Result<TriangleMesh> mesh = importMesh(dir / "bad.dae", Error{"t.toml", 3, "track.collision_mesh", "", ""});
  ASSERT_FALSE(mesh.ok());
  EXPECT_EQ(mesh.error().key, "track.collision_mesh");
}

}  // namespace redline
