#include "assets/mesh_structure_check.h"

#include <gtest/gtest.h>

#include <string>

namespace redline {

TEST(MeshStructureCheck, XmlDepthCountsOpenElementsOnly) {
  EXPECT_EQ(xmlElementDepth("<?xml version=\"1.0\"?><a><b/><c><d></d></c></a>"), 3);
  EXPECT_EQ(xmlElementDepth("<a><!-- <b><c> --><![CDATA[<x><y>]]></a>"), 1);
  EXPECT_EQ(xmlElementDepth("<a title=\"1 > 0\"><b></b></a>"), 2);
  std::string deep;
  for (int i = 0; i < 1000; ++i) deep += "<node>";
  EXPECT_EQ(xmlElementDepth(deep), 1000);
}

TEST(MeshStructureCheck, GltfDepthFollowsChildren) {
  EXPECT_EQ(gltfNodeDepth(R"({"nodes":[{"children":[1,2]},{"children":[3]},{},{}]})").value(), 3);
  EXPECT_EQ(gltfNodeDepth(R"({"asset":{}})").value(), 0);
  EXPECT_EQ(gltfNodeDepth(R"({"nodes":[{"children":[1]},{"children":[0]}]})").value(), -1) << "a cycle";
  EXPECT_EQ(gltfNodeDepth(R"({"nodes":[{"children":[7]}]})").value(), -1) << "a missing child";
  EXPECT_FALSE(gltfNodeDepth("not json"));
}

TEST(MeshStructureCheck, DeepFilesAreRefusedWithTheirDepth) {
  std::string chain = R"({"nodes":[)";
  for (int i = 0; i < 300; ++i) chain += R"({"children":[)" + std::to_string(i + 1) + "]},";
  chain += "{}]}";
  const Result<bool> r = checkMeshStructure("deep.gltf", ".gltf", chain, Error{"t.toml", 4, "track.collision_mesh", "", ""});
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().file, "t.toml");
  EXPECT_NE(r.error().got.find("301"), std::string::npos) << r.error().message();
  EXPECT_TRUE(checkMeshStructure("flat.obj", ".obj", "v 0 0 0", Error{}));
}

TEST(MeshStructureCheck, AGlbHeaderIsChecked) {
  EXPECT_FALSE(glbJsonChunk("glTF"));
  std::string glb = "glTF";
  glb += std::string("\x02\x00\x00\x00", 4) + std::string("\x00\x00\x00\x00", 4);
  glb += std::string("\x02\x00\x00\x00", 4) + "JSON" + "{}";
  const Result<std::string_view> json = glbJsonChunk(glb);
  ASSERT_TRUE(json) << json.error().message();
  EXPECT_EQ(json.value(), "{}");
  glb[12] = '\x7f';  // A chunk longer than the file.
  EXPECT_FALSE(glbJsonChunk(glb));
}

}  // namespace redline
