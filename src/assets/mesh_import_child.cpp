#include "assets/mesh_import_child.h"

#include <assimp/DefaultIOSystem.h>
#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <fcntl.h>
#include <poll.h>
#include <pthread.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <utility>
#include <vector>

// ASan reserves terabytes of shadow memory, so under it the child gets no address-space limit.
// gcc says so with __SANITIZE_ADDRESS__, clang with __has_feature (clang 14 defines no macro, and
// an ASan child under RLIMIT_AS deadlocks reporting its first failed allocation).
#if defined(__SANITIZE_ADDRESS__)
#define REDLINE_UNDER_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define REDLINE_UNDER_ASAN 1
#endif
#endif

namespace redline {
namespace {

// The stack assimp reads on in the child (bytes): its readers recurse over the file's structure
// (3DS chunks, Collada elements, glTF nodes). The structure check refuses deep glTF and Collada
// files before this; this much stack, reserved but only touched as used, leaves the rest room.
constexpr std::size_t kImportStackBytes = 256u << 20;

// assimp's own file access opens whatever a model names beside it (an OBJ's mtllib, a glTF's
// buffers, a Collada file's images) with fopen, which blocks for ever on a FIFO. This one opens
// regular files only, and asks whether one exists by stat(2) (DefaultIOSystem::Exists fopens it).
class RegularFilesOnly : public Assimp::DefaultIOSystem {
 public:
  bool Exists(const char* file) const override { return regular(file); }
  Assimp::IOStream* Open(const char* file, const char* mode) override {
    if (!regular(file)) return nullptr;
    return Assimp::DefaultIOSystem::Open(file, mode);
  }

 private:
  static bool regular(const char* file) {
    struct stat st {};
    return ::stat(file, &st) == 0 && S_ISREG(st.st_mode);
  }
};

// Every mesh under the root, node transforms applied, merged into `out`. Depth first with an
// explicit stack, so that the depth of the file's tree costs heap, not this thread's stack.
void collect(const aiScene& scene, TriangleMesh& out) {
  std::vector<std::pair<const aiNode*, aiMatrix4x4>> pending{{scene.mRootNode, aiMatrix4x4()}};
  while (!pending.empty()) {
    const auto [node, parent] = pending.back();
    pending.pop_back();
    const aiMatrix4x4 transform = parent * node->mTransformation;
    for (unsigned m = 0; m < node->mNumMeshes; ++m) {
      if (node->mMeshes[m] >= scene.mNumMeshes) continue;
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
        const unsigned a = face.mIndices[0], b = face.mIndices[1], c = face.mIndices[2];
        if (a >= mesh.mNumVertices || b >= mesh.mNumVertices || c >= mesh.mNumVertices) continue;
        out.triangles.push_back({base + a, base + b, base + c});
      }
    }
    // Children pushed last first, so they are visited in the file's order.
    for (unsigned c = node->mNumChildren; c-- > 0;) pending.emplace_back(node->mChildren[c], transform);
  }
  // Colours came in only from the first coloured mesh on: pad the ones before it.
  if (!out.colours.empty() && out.colours.size() < out.vertices.size()) {
    out.colours.insert(out.colours.begin(), out.vertices.size() - out.colours.size(), {0.5f, 0.5f, 0.5f});
  }
}

// What the child sends: a status byte, then either assimp's message or the mesh's three arrays,
// each a u64 count and the elements' bytes (the same machine on both ends of the pipe).
enum : std::uint8_t { kMeshFollows = 0, kAssimpError = 1 };

template <class T>
void append(std::string& out, const std::vector<T>& v) {
  const std::uint64_t n = v.size();
  out.append(reinterpret_cast<const char*>(&n), sizeof n);
  out.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
}

template <class T>
bool take(std::string_view& in, std::vector<T>& v) {
  std::uint64_t n = 0;
  if (in.size() < sizeof n) return false;
  std::memcpy(&n, in.data(), sizeof n);
  in.remove_prefix(sizeof n);
  if (n > in.size() / sizeof(T)) return false;
  v.resize(static_cast<std::size_t>(n));
  if (n > 0) std::memcpy(v.data(), in.data(), v.size() * sizeof(T));  // An empty vector's data() may be null.
  in.remove_prefix(v.size() * sizeof(T));
  return true;
}

struct ChildJob {
  const std::filesystem::path* file;
  std::string reply;
};

void* readAndEncode(void* arg) {
  auto* job = static_cast<ChildJob*>(arg);
  Assimp::Importer importer;
  importer.SetIOHandler(new RegularFilesOnly);  // The importer owns and deletes it.
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  const aiScene* scene = importer.ReadFile(job->file->string(), aiProcess_Triangulate);
  if (scene == nullptr || scene->mRootNode == nullptr) {
    job->reply = static_cast<char>(kAssimpError);
    job->reply += importer.GetErrorString();
    return nullptr;
  }
  TriangleMesh mesh;
  collect(*scene, mesh);
  job->reply = static_cast<char>(kMeshFollows);
  append(job->reply, mesh.vertices);
  append(job->reply, mesh.triangles);
  append(job->reply, mesh.colours);
  return nullptr;
}

[[noreturn]] void runChild(const std::filesystem::path& file, const MeshImportLimits& limits, int out_fd) {
  // Nothing the child prints is the user's: assimp's errors come back through the pipe, and a
  // crash report (a sanitizer's, in a test build) would break the one-line error.
  if (const int null_fd = ::open("/dev/null", O_WRONLY | O_CLOEXEC); null_fd >= 0) {
    ::dup2(null_fd, STDOUT_FILENO);
    ::dup2(null_fd, STDERR_FILENO);
  }
  const rlimit cpu{static_cast<rlim_t>(limits.cpu_s), static_cast<rlim_t>(limits.cpu_s)};
  setrlimit(RLIMIT_CPU, &cpu);
#if !defined(REDLINE_UNDER_ASAN)
  const rlimit as{static_cast<rlim_t>(limits.address_space_bytes), static_cast<rlim_t>(limits.address_space_bytes)};
  setrlimit(RLIMIT_AS, &as);
#endif
  ChildJob job{&file, {}};
  pthread_attr_t attr;
  pthread_t thread;
  const bool made = pthread_attr_init(&attr) == 0 && pthread_attr_setstacksize(&attr, kImportStackBytes) == 0 &&
                    pthread_create(&thread, &attr, readAndEncode, &job) == 0;
  if (made) {
    pthread_join(thread, nullptr);
  } else {
    readAndEncode(&job);
  }
  std::string_view left = job.reply;
  while (!left.empty()) {
    const ssize_t n = ::write(out_fd, left.data(), left.size());
    if (n <= 0) {
      if (n < 0 && errno == EINTR) continue;
      _exit(3);
    }
    left.remove_prefix(static_cast<std::size_t>(n));
  }
  // _exit: the parent's atexit handlers, buffers and (under ASan) leak check are the parent's.
  _exit(0);
}

std::string howItEnded(int status, bool timed_out, const MeshImportLimits& limits) {
  if (timed_out) return "assimp still reading after " + std::to_string(limits.wall_s) + " s";
  if (WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    if (sig == SIGXCPU) return "assimp still reading after " + std::to_string(limits.cpu_s) + " s of CPU time";
    return std::string("assimp crashed reading it (") + strsignal(sig) + ")";
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) != 0) {
    return "assimp could not finish reading it (exit " + std::to_string(WEXITSTATUS(status)) + ", out of memory?)";
  }
  return "assimp's reader ended without a mesh";
}

}  // namespace

Result<TriangleMesh> importInChild(const std::filesystem::path& file, const MeshImportLimits& limits) {
  const Error fail{file.string(), 0, "", "a mesh assimp can read (.dae, .obj, .3ds, .gltf, .glb)", ""};
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) return Error{fail.file, 0, "", fail.expected, "no pipe to read it through"};
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    return Error{fail.file, 0, "", fail.expected, "no process to read it in"};
  }
  if (pid == 0) {
    ::close(fds[0]);
    runChild(file, limits, fds[1]);
  }
  ::close(fds[1]);

  // Read while the child writes (a pipe holds 64 KiB), until it closes its end or time is up.
  std::string reply;
  bool timed_out = false;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(limits.wall_s);
  char buffer[1 << 16];
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) {
      timed_out = true;
      break;
    }
    pollfd p{fds[0], POLLIN, 0};
    const int ready = ::poll(&p, 1, static_cast<int>(left.count()));
    if (ready < 0 && errno == EINTR) continue;
    if (ready <= 0) {
      timed_out = ready == 0;
      break;
    }
    const ssize_t n = ::read(fds[0], buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    reply.append(buffer, static_cast<std::size_t>(n));
  }
  ::close(fds[0]);
  if (timed_out) ::kill(pid, SIGKILL);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }

  const bool clean = !timed_out && WIFEXITED(status) && WEXITSTATUS(status) == 0;
  if (!clean || reply.empty()) return Error{fail.file, 0, "", fail.expected, howItEnded(status, timed_out, limits)};
  std::string_view in(reply);
  const auto kind = static_cast<std::uint8_t>(in.front());
  in.remove_prefix(1);
  if (kind == kAssimpError) {
    // assimp reports its reader's std::bad_alloc by the exception's name alone.
    std::string why(in);
    if (why.find("bad_alloc") != std::string::npos) {
      why = "assimp ran out of memory reading it (over " + std::to_string(limits.address_space_bytes >> 30) + " GiB)";
    }
    return Error{fail.file, 0, "", fail.expected, why};
  }
  TriangleMesh mesh;
  if (kind != kMeshFollows || !take(in, mesh.vertices) || !take(in, mesh.triangles) || !take(in, mesh.colours) ||
      !in.empty()) {
    return Error{fail.file, 0, "", fail.expected, "a reply from assimp's reader that does not add up"};
  }
  return mesh;
}

}  // namespace redline
