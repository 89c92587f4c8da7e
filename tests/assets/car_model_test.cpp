#include "assets/car_model.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "assets/car_loader.h"
#include "scratch_dir.h"

namespace redline {
namespace {

namespace fs = std::filesystem;

// A folder with the shipped car's file plus `visual` appended, and a one-triangle OBJ beside it.
fs::path carWithModel(const std::string& name, const std::string& visual) {
  const fs::path dir = test::scratchDir("car_model/" + name);
  std::ifstream in(std::string(REDLINE_DATA_DIR) + "/cars/audi_r8.toml");
  std::ostringstream text;
  text << in.rdbuf() << "\n[visual]\n" << visual << "\n";
  std::ofstream(dir / "car.toml") << text.str();
  std::ofstream(dir / "body.obj") << "v 1 2 3\nv 2 2 3\nv 1 3 3\nf 1 2 3\n";
  return dir / "car.toml";
}

TEST(CarModel, TheCarFileNamesAModelBesideIt) {
  const fs::path file = carWithModel("plain", "model = \"body.obj\"");
  const Result<CarSettings> car = loadCarFile(file);
  ASSERT_TRUE(car.ok()) << car.error().message();
  EXPECT_EQ(fs::path(car.value().visual.path), fs::absolute(file.parent_path() / "body.obj"));
  EXPECT_FALSE(car.value().visual.gltf_axes);
  const Result<TriangleMesh> mesh = loadCarModel(car.value().visual);
  ASSERT_TRUE(mesh.ok()) << mesh.error().message();
  ASSERT_EQ(mesh.value().triangleCount(), 1u);
  EXPECT_DOUBLE_EQ(mesh.value().vertices[0].x, 1);
  EXPECT_DOUBLE_EQ(mesh.value().vertices[0].z, 3);
  EXPECT_EQ(mesh.value().colours.size(), mesh.value().vertices.size());
}

TEST(CarModel, GltfAxesScaleAndOffsetPutItInTheCarFrame) {
  const fs::path file = carWithModel("gltf", "model = \"body.obj\"\naxes = \"gltf\"\nscale = 0.5\noffset_m = [0, 0, -1]");
  const Result<CarSettings> car = loadCarFile(file);
  ASSERT_TRUE(car.ok()) << car.error().message();
  const Result<TriangleMesh> mesh = loadCarModel(car.value().visual);
  ASSERT_TRUE(mesh.ok()) << mesh.error().message();
  // (1, 2, 3) with y up and z forward is x = −1, forward 3, up 2; halved; then 1 m down.
  const Vec3& v = mesh.value().vertices[0];
  EXPECT_DOUBLE_EQ(v.x, -0.5);
  EXPECT_DOUBLE_EQ(v.y, 1.5);
  EXPECT_DOUBLE_EQ(v.z, 0.0);
}

TEST(CarModel, AMissingModelOrBadAxesIsAnErrorNamingTheKey) {
  const Result<CarSettings> missing = loadCarFile(carWithModel("missing", "model = \"nowhere.glb\""));
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message().find("visual.model"), std::string::npos) << missing.error().message();
  EXPECT_NE(missing.error().message().find("nowhere.glb"), std::string::npos);
  const Result<CarSettings> axes = loadCarFile(carWithModel("axes", "model = \"body.obj\"\naxes = \"sideways\""));
  ASSERT_FALSE(axes.ok());
  EXPECT_NE(axes.error().message().find("visual.axes"), std::string::npos) << axes.error().message();
}

TEST(CarModel, AFileAssimpCannotReadIsAnErrorNamingIt) {
  const fs::path file = carWithModel("junk", "model = \"body.obj\"");
  std::ofstream(file.parent_path() / "body.obj") << "this is not a mesh\n";
  const Result<CarSettings> car = loadCarFile(file);
  ASSERT_TRUE(car.ok());
  const Result<TriangleMesh> mesh = loadCarModel(car.value().visual);
  ASSERT_FALSE(mesh.ok());
  EXPECT_NE(mesh.error().message().find("body.obj"), std::string::npos) << mesh.error().message();
}

}  // namespace
}  // namespace redline
