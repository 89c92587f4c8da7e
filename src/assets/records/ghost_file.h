#pragma once
// The ghost file (.rlg), format version 1: the best lap driven on one track on this machine, as
// sampled poses and telemetry channels (docs/design.md, "Ghosts", says why poses and not the
// lap's inputs). One file per track under $XDG_DATA_HOME/redline/ghosts/, replaced atomically
// when a faster lap is driven.
//
// Layout, little-endian: "RLGHOST\0"; u32 format version; strings (u32 length + bytes) track,
// driver, car, model, date; u64 track_hash; f64 lap_s; u32 sample count; then per sample 17
// f32: t_s, distance_m, position x y z, orientation x y z w, speed_kmh, rpm, throttle, brake,
// lat_g, long_g, slip_angle_deg, slip_ratio.

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include "core/error.h"
#include "sim/race/lap_trace.h"

namespace redline {

inline constexpr char kGhostMagic[8] = {'R', 'L', 'G', 'H', 'O', 'S', 'T', '\0'};
inline constexpr std::uint32_t kGhostFormatVersion = 1;
/// More samples than an hour-long lap at 60 Hz is a damaged count.
inline constexpr std::uint32_t kMaxGhostSamples = 60u * 60u * 60u;

struct Ghost {
  std::string track;             ///< The track's name.
  std::uint64_t track_hash = 0;  ///< contentHash of the track spec the lap was driven on.
  std::string driver;
  std::string car;
  std::string model;
  std::string date;              ///< ISO 8601 UTC.
  LapTrace lap;                  ///< lap.lap_s > 0; samples in time order.
};

std::string encodeGhost(const Ghost& ghost);
/// `path` is only used in messages.
Result<Ghost> decodeGhost(std::string_view bytes, const std::string& path);

/// Written to a temporary file and renamed into place; makes the folder if needed.
Result<bool> writeGhostFile(const std::filesystem::path& path, const Ghost& ghost);
Result<Ghost> readGhostFile(const std::filesystem::path& path);

/// `dir`/<track name in lower case, letters and digits, the rest '_'>.rlg.
std::filesystem::path ghostPathFor(const std::filesystem::path& dir, const std::string& track);
/// $XDG_DATA_HOME/redline/ghosts (beside records.db); empty where records.db has no default.
std::filesystem::path defaultGhostDir();

}  // namespace redline
