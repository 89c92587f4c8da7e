#include "assets/mesh_import.h"

#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <pthread.h>

#include <cmath>
#include <utility>
#include <vector>

#include "assets/io/regular_file.h"
#include "assets/mesh_structure_check.h"
#include "assets/world_bounds.h"

namespace redline {
namespace {

// The stack assimp reads on (bytes). Its readers recurse over the file's structure (3DS chunks,
// Collada elements, glTF nodes); the structure check refuses the deep glTF and Collada files,
// and this much stack, reserved but only touched as used, leaves the rest of its recursion room.
constexpr std::size_t kImportStackBytes = 256u << 20;

struct ImportJob {
  const std::filesystem::path* file = nullptr;
  Assimp::Importer* importer = nullptr;
  const aiScene* scene = nullptr;
};

void* runImport(void* arg) {
  auto* job = static_cast<ImportJob*>(arg);
  job->importer->SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  job->scene = job->importer->ReadFile(job->file->string(), aiProcess_Triangulate);
  return nullptr;
}

// ReadFile on a thread of its own with a large stack; on this thread if one cannot be made.
const aiScene* readOnLargeStack(const std::filesystem::path& file, Assimp::Importer& importer) {
  ImportJob job{&file, &importer, nullptr};
  pthread_attr_t attr;
  pthread_t thread;
  const bool made = pthread_attr_init(&attr) == 0 && pthread_attr_setstacksize(&attr, kImportStackBytes) == 0 &&
                    pthread_create(&thread, &attr, runImport, &job) == 0;
  pthread_attr_destroy(&attr);
  if (made) {
    pthread_join(thread, nullptr);
  } else {
    runImport(&job);
  }
  return job.scene;
}

// Every mesh under `root`, node transforms applied, merged into `out`. Depth first with an
// explicit stack, so that the depth of the file's tree costs heap, not this thread's stack.
void collect(const aiScene& scene, const aiNode& root, TriangleMesh& out) {
  std::vector<std::pair<const aiNode*, aiMatrix4x4>> pending{{&root, aiMatrix4x4()}};
  while (!pending.empty()) {
    const auto [node, parent] = pending.back();
    pending.pop_back();
    const aiMatrix4x4 transform = parent * node->mTransformation;
    for (unsigned m = 0; m < node->mNumMeshes; ++m) {
      const aiMesh& mesh = *scene.mMeshes[node->mMeshes[m]];
      const auto base = static_cast<std::uint32_t>(out.vertices.size());
      const bool coloured = mesh.HasVertexColors(0);
      for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
        const aiVector3D p = transform * mesh.mVertices[v];
        out.vertices.push_back({p.x, p.y, p.z});
        if (coloured) {
          const aiColor4D c = mesh.mColors[0][v];
          out.colours.push_back({c.r, c.g, c.b});
        } else if (!out.colours.empty()) {
          out.colours.push_back({0.5f, 0.5f, 0.5f});
        }
      }
      for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
        const aiFace& face = mesh.mFaces[f];
        if (face.mNumIndices != 3) continue;  // Points and lines left by triangulation.
        out.triangles.push_back({base + face.mIndices[0], base + face.mIndices[1], base + face.mIndices[2]});
      }
    }
    // Children pushed last first, so they are visited in the file's order as the recursion did.
    for (unsigned c = node->mNumChildren; c-- > 0;) pending.emplace_back(node->mChildren[c], transform);
  }
}

}  // namespace

Result<TriangleMesh> importMesh(const std::filesystem::path& file, const Error& where) {
  Error error = where;
  const std::string expected = "a mesh file (.dae, .obj, .3ds, .gltf, .glb)";
  const Result<std::string> bytes = readWholeFile(file, expected);
  if (!bytes) {
    error.expected = "a readable " + expected.substr(2);
    error.got = "'" + file.string() + "', " + bytes.error().got;
    return error;
  }
  const Result<bool> structure = checkMeshStructure(file.string(), file.extension().string(), bytes.value(), where);
  if (!structure) return structure.error();

  Assimp::Importer importer;
  const aiScene* scene = readOnLargeStack(file, importer);
  if (scene == nullptr || scene->mRootNode == nullptr) {
    error.expected = "a mesh assimp can read (.dae, .obj, .3ds, .gltf, .glb)";
    error.got = "'" + file.string() + "': " + importer.GetErrorString();
    return error;
  }
  TriangleMesh mesh;
  collect(*scene, *scene->mRootNode, mesh);
  if (mesh.triangles.empty()) {
    error.expected = "a mesh with triangles";
    error.got = "'" + file.string() + "' with none";
    return error;
  }
  // NaN, infinite or far-off vertices would reach Bullet's tree and the renderer's bounds.
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const Vec3& v = mesh.vertices[i];
    for (const double c : {v.x, v.y, v.z}) {
      if (!std::isfinite(c) || std::fabs(c) > kWorldHalfExtentM) {
        error.expected = std::string("vertices with finite coordinates ") + kWorldBoundsText;
        error.got = "'" + file.string() + "' vertex " + std::to_string(i) + " at (" + std::to_string(v.x) + ", " +
                    std::to_string(v.y) + ", " + std::to_string(v.z) + ")";
        return error;
      }
    }
  }
  return mesh;
}

}  // namespace redline
