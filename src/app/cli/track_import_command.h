#pragma once
// `redline track import FILE --out DIR [--name N] [--force] [--json]`: a track from another
// format, written as DIR/N.toml and its data beside it. The format is the file's extension:
//   .csv  a TUMFTM racetrack-database centre line with widths (assets/track_import/tumftm_import.h)
// (a TORCS track .xml is converted under assets/track_import/torcs_*; it joins the table in
// track_import_command.cpp).

#include <string>

#include "app/cli/common_options.h"

namespace redline {

struct TrackImportOptions {
  std::string file;
  std::string out_dir;
  std::string name;  ///< Empty: the file's stem.
  bool force = false;
};

int runTrackImport(const TrackImportOptions& import, const CommonOptions& options);

}  // namespace redline
