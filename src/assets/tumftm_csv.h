#pragma once
// A circuit in the TUMFTM racetrack database's format (github.com/TUMFTM/racetrack-database):
//   # x_m,y_m,w_tr_right_m,w_tr_left_m[,z_m,banking_deg]
// one row per point of a reference line in driving order, the lap closing from the last row back
// to the first; the road reaches w_tr_right_m to the right of each point and w_tr_left_m to its
// left. z_m (elevation) and banking_deg (left edge up) are Redline's extension, written by the
// TORCS converter; a file without them is flat.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"

namespace redline {

struct TumftmCsvRow {
  double x_m = 0;
  double y_m = 0;
  double w_right_m = 0;  ///< Road to the right of the point (m).
  double w_left_m = 0;   ///< Road to the left of the point (m).
  double z_m = 0;
  double banking_deg = 0;
};

struct TumftmCsv {
  std::vector<TumftmCsvRow> rows;
  bool has_z = false;
  bool has_banking = false;
};

/// Fewest rows a lap is read from: fewer cannot describe a circuit's shape and widths.
inline constexpr std::size_t kMinTumftmRows = 10;
/// Most rows and the longest lap read (m): the Nordschleife is 20.8 km, Le Mans 13.6 km. Both
/// bound what the import allocates (its control points are 5 m apart).
inline constexpr std::size_t kMaxTumftmRows = 200000;
inline constexpr double kMaxTumftmLapM = 100000;
/// Each side's width (m): under 2 m no car fits; 60 m is wider than any circuit's pit straight.
inline constexpr double kMinTumftmWidthM = 2;
inline constexpr double kMaxTumftmWidthM = 60;

/// `text` as the contents of `file` (named in errors with the line and the column's name).
Result<TumftmCsv> parseTumftmCsv(std::string_view text, const std::string& file);

/// The file, opened as a regular file only (assets/io/regular_file.h).
Result<TumftmCsv> readTumftmCsv(const std::filesystem::path& file);

}  // namespace redline
