#pragma once
// `redline track import FILE.csv --out DIR`: a TUMFTM racetrack CSV (assets/tumftm_csv.h) turned
// into a Redline track: DIR/NAME.csv, a copy of the file, and DIR/NAME.toml, a spec naming it
// with `centerline_tumftm`, built by the procedural builder as any spec is. The file is read,
// checked and built before anything is written, so a bad file leaves DIR as it was.

#include <filesystem>
#include <string>

#include "core/error.h"
#include "sim/track/centerline.h"

namespace redline {

struct TumftmImportRequest {
  std::filesystem::path csv;
  std::filesystem::path out_dir;
  std::string name;    ///< File name stem and the track's name; empty: the CSV's stem.
  bool force = false;  ///< Overwrite DIR/NAME.toml and DIR/NAME.csv if they are there.
};

struct TumftmImported {
  std::string name;
  std::filesystem::path spec;        ///< DIR/NAME.toml
  std::filesystem::path centerline;  ///< DIR/NAME.csv
  int rows = 0;                      ///< In the file.
  double length_m = 0;               ///< Of the built centre line.
  double min_width_m = 0;            ///< Of the built road.
  double max_width_m = 0;
  int bridges = 0;                   ///< Where the road passes over itself (road_crossings.h).
};

/// A name usable as a file name stem: letters, digits, '.', '_', '-', not starting with '.'.
[[nodiscard]] bool isTrackFileStem(const std::string& name);

/// The imported track's name: `requested`, or the source file's stem; an Error (--name) where it
/// is not a file name stem. Every importer's.
[[nodiscard]] Result<std::string> importedTrackName(const std::filesystem::path& source, const std::string& requested);

/// The narrowest and widest road along `line` (m, full widths).
struct RoadWidthRange {
  double min_m = 0;
  double max_m = 0;
};
[[nodiscard]] RoadWidthRange roadWidthRange(const Centerline& line);

/// Errors name the file, line and column (a bad CSV), the option (--name, --out, --force) or the
/// spec key the builder refused.
[[nodiscard]] Result<TumftmImported> importTumftmTrack(const TumftmImportRequest& request);

}  // namespace redline
