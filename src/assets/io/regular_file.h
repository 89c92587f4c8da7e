#pragma once
// Reading the files a user names (car files, track specs, replays, ghosts, settings, centerlines,
// heightmaps, meshes, records databases) without trusting what the path is.
//
// A plain std::ifstream blocks for ever in open(2) on a named pipe with no writer, reads a
// directory as an empty file and a device without end. So a path is checked with stat(2) (which
// never blocks), opened with O_NONBLOCK, and checked again with fstat(2) on the descriptor that
// is read, so that a file swapped for a pipe in between is refused as well. Every refusal is an
// Error naming the file and what it is.

#include <cstdint>
#include <filesystem>
#include <string>

#include "core/error.h"

namespace redline {

/// The largest file any loader reads whole (bytes): far above any car, track, replay or mesh
/// Redline ships or writes (the largest, a session replay of an hour at 240 Hz, is ~40 MB), and
/// low enough that a multi-gigabyte file given by mistake is an error, not an allocation.
inline constexpr std::uintmax_t kMaxReadBytes = 256ull << 20;

/// An Error when `path` is not a regular file this process can read (missing, a directory, a
/// FIFO, a socket, a device, no permission) or is larger than `max_bytes`; true otherwise. For
/// paths handed to a library that opens them itself (assimp, SQLite). `what` says what kind of
/// file was expected ("a heightmap"); `key` names the option or key the path came from.
Result<bool> checkRegularFile(const std::filesystem::path& path, const std::string& what,
                              const std::string& key = "", std::uintmax_t max_bytes = kMaxReadBytes);

/// The whole file, with the same checks, or an Error naming it.
Result<std::string> readWholeFile(const std::filesystem::path& path, const std::string& what,
                                  const std::string& key = "", std::uintmax_t max_bytes = kMaxReadBytes);

/// The first `count` bytes of a regular file of any size (fewer if it is shorter), with the same
/// checks but no limit on its size: to tell what a file is before handing it to a library.
Result<std::string> readFileStart(const std::filesystem::path& path, std::size_t count, const std::string& what,
                                  const std::string& key = "");

}  // namespace redline
