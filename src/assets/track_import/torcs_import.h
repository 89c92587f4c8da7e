#pragma once
// A TORCS track XML turned into a Redline track: NAME.csv, its centreline in the TUMFTM format
// with height and banking (tumftm_csv_writer.h), and NAME.toml, a spec naming it
// (imported_spec_writer.h). What `redline track import FILE.xml --out DIR` does.
//
//   read (torcs_track_xml.h) → heights (torcs_profile.h) → plan (torcs_segments.h)
//   → close the lap (torcs_lap_closure.h) → evenly spaced points → place → write.
//
// Placed: the plan view centred on the origin (the middle of its bounding box), the road's lowest
// point at z = 0 (as TORCS itself normalises its tracks); the start line stays the first point.
// Width: TORCS's road is one width all round (the main track's, both sides of the centreline);
// a segment with its own "width" has it there (not a TORCS 1.3 key; Speed Dreams-style files).

#include <filesystem>
#include <string>
#include <vector>

#include "assets/track_import/torcs_lap_closure.h"
#include "assets/track_import/torcs_track_xml.h"
#include "assets/track_import/tumftm_csv_writer.h"
#include "core/error.h"

namespace redline {

struct TorcsImportSettings {
  double max_spacing_m = 2.0;  ///< Between consecutive points (they are evenly spaced, this or less).
  TorcsClosureLimits closure;
};

/// What the import found, for the user and for tests.
struct TorcsImportReport {
  std::string track_name;  ///< TORCS's (Header/name).
  int segments = 0;
  double length_m = 0;     ///< The centreline's, as TORCS builds it.
  int points = 0;
  double spacing_m = 0;
  TorcsClosure closure;    ///< The lap's miss as built, before it was closed.
  double elevation_range_m = 0;  ///< Highest point minus lowest (the lowest is placed at 0).
  double max_abs_banking_deg = 0;
};

struct TorcsConvertedTrack {
  std::vector<TumftmCsvRow> rows;
  TorcsImportReport report;
};

/// The track's points, closed and placed, or an Error naming the file, line and field.
[[nodiscard]] Result<TorcsConvertedTrack> convertTorcsTrack(const TorcsTrackXml& track,
                                                            const TorcsImportSettings& settings = {});

struct ImportedTrackFiles {
  std::filesystem::path spec;        ///< out_dir/NAME.toml
  std::filesystem::path centerline;  ///< out_dir/NAME.csv
  TorcsImportReport report;
};

/// Reads `xml`, writes out_dir/NAME.csv and out_dir/NAME.toml (making out_dir if needed). `name`
/// is a file name stem: letters, digits, '.', '_', '-', not starting with '.'.
[[nodiscard]] Result<ImportedTrackFiles> importTorcsTrack(const std::filesystem::path& xml,
                                                          const std::filesystem::path& out_dir,
                                                          const std::string& name,
                                                          const TorcsImportSettings& settings = {});

}  // namespace redline
