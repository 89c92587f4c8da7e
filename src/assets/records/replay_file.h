#pragma once
// The replay file (.rlr), format version 4 (1 to 3 still read); docs/design.md, "Replays", lays it out byte by byte.
// Binary and little-endian: floats travel as their bit patterns, so the inputs come back bit for
// bit and the re-simulation reproduces the state hash exactly.

#include <filesystem>
#include <string>
#include <string_view>

#include "assets/records/replay.h"
#include "core/error.h"

namespace redline {

inline constexpr char kReplayMagic[8] = {'R', 'L', 'R', 'E', 'P', 'L', 'A', 'Y'};
// 2 added `ending`, 3 `driven_by_person`, 4 race control's rules, the names, the AI and the
// player's car, and counts the inputs rather than the ticks; 5 the tick each car was retired by
// the game (a player who quit).
inline constexpr std::uint32_t kReplayFormatVersion = 5;

std::string encodeReplay(const Replay& replay);
/// `path` is only used in messages.
Result<Replay> decodeReplay(std::string_view bytes, const std::string& path);

/// Written to a temporary file and renamed into place.
Result<bool> writeReplayFile(const std::filesystem::path& path, const Replay& replay);
Result<Replay> readReplayFile(const std::filesystem::path& path);

}  // namespace redline
