#pragma once
// assimp run where it cannot take the game down. It is a large C++ parser of formats with counts,
// strides and offsets it trusts: in a mutation run, Collada files with a stride of 2^32 - 1 or an
// accessor count of 0 crashed it (SIGSEGV), others made it allocate 4 GiB, and a glTF with a
// fractional component type never finished. So it reads in a child process (fork), under a CPU
// time and address-space limit, and sends the merged mesh back through a pipe; whatever happens
// to the child — a signal, the limits, a hang — comes back as an Error.

#include <filesystem>
#include <string>

#include "core/error.h"
#include "sim/world/triangle_mesh.h"

namespace redline {

struct MeshImportLimits {
  /// CPU time the child may use (s): assimp reads a 100 MB OBJ in about 10 s here; a mesh near
  /// the 256 MiB file limit that takes longer is refused with a message saying so.
  int cpu_s = 30;
  int wall_s = 45;  ///< Wall time before the child is killed (s), for a child that waits on no CPU.
  unsigned long long address_space_bytes = 4ull << 30;  ///< Not set under ASan, whose shadow needs terabytes.
};

/// The file's meshes merged (node transforms applied), or an Error whose `got` says what went
/// wrong: assimp's own message, or how the child ended.
Result<TriangleMesh> importInChild(const std::filesystem::path& file, const MeshImportLimits& limits = {});

}  // namespace redline
