#include "app/cli/track_import_command.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <iostream>

#include "app/cli/result_json.h"
#include "assets/road_crossings.h"
#include "assets/track_builder.h"
#include "assets/track_import/torcs_import.h"
#include "assets/track_import/tumftm_import.h"
#include "assets/track_spec.h"

namespace redline {
namespace {

double tenths(double v) { return std::round(v * 10) / 10; }

int refuse(const Error& e) {
  std::cerr << "redline: " << e.message() << '\n';
  return kExitBadInput;
}

// What every import reports: the files written and the road they make.
struct ImportedTrack {
  const char* format;
  std::string name;
  std::filesystem::path spec, centerline;
  int rows = 0;
  double length_m = 0, min_width_m = 0, max_width_m = 0;
  int bridges = 0;  ///< Where the road passes over itself.
};

Json importJson(const ImportedTrack& t) {
  Json j;
  j["format"] = t.format;
  j["name"] = t.name;
  j["spec"] = t.spec.string();
  j["files"] = {t.spec.filename().string(), t.centerline.filename().string()};
  j["rows"] = t.rows;
  j["length_m"] = tenths(t.length_m);
  j["min_width_m"] = tenths(t.min_width_m);
  j["max_width_m"] = tenths(t.max_width_m);
  j["bridges"] = t.bridges;
  return j;
}

int printImport(const Json& j, const CommonOptions& options) {
  if (options.json) {
    std::cout << jsonLine(j) << '\n';
  } else {
    std::cout << "imported\n" << toText(j);
  }
  return kExitOk;
}

int importTumftm(const TrackImportOptions& import, const CommonOptions& options) {
  const Result<TumftmImported> done =
      importTumftmTrack(TumftmImportRequest{import.file, import.out_dir, import.name, import.force});
  if (!done) return refuse(done.error());
  const TumftmImported& t = done.value();
  return printImport(importJson({"tumftm", t.name, t.spec, t.centerline, t.rows, t.length_m, t.min_width_m, t.max_width_m,
                                 t.bridges}),
                     options);
}

// A TORCS track: converted and written into a staging folder beside DIR/NAME.*, built from
// there as `play` and `drive` will build it, and only then moved into place. A track that does
// not build leaves DIR as it was, files overwritten by --force included.
int importTorcs(const TrackImportOptions& import, const CommonOptions& options) {
  namespace fs = std::filesystem;
  const fs::path xml(import.file);
  const Result<std::string> named = importedTrackName(xml, import.name);
  if (!named) return refuse(named.error());
  const std::string& name = named.value();
  const fs::path out(import.out_dir);
  const fs::path spec_path = out / (name + ".toml"), csv_path = out / (name + ".csv");
  std::error_code ec;
  for (const fs::path& p : {spec_path, csv_path}) {
    if (!import.force && fs::exists(p, ec)) {
      return refuse(Error{p.string(), 0, "--force", "no file there already (--force to overwrite it)", "an existing file"});
    }
  }
  const fs::path staging = out / ("." + name + ".import");
  fs::remove_all(staging, ec);
  const auto fail = [&](const Error& e) {
    fs::remove_all(staging, ec);
    return refuse(e);
  };
  const Result<ImportedTrackFiles> written = importTorcsTrack(xml, staging, name);
  if (!written) return fail(written.error());
  const ImportedTrackFiles& files = written.value();
  const Result<TrackSpec> spec = loadTrackSpec(files.spec);
  if (!spec) return fail(spec.error());
  const Result<Track> track = buildTrack(spec.value());
  if (!track) return fail(track.error());
  for (const auto& [from, to] : {std::pair{files.centerline, csv_path}, std::pair{files.spec, spec_path}}) {
    fs::rename(from, to, ec);
    if (ec) return fail(Error{to.string(), 0, "--out", "a file that can be written", ec.message()});
  }
  fs::remove_all(staging, ec);
  const Centerline& line = track.value().centerline;
  const RoadWidthRange widths = roadWidthRange(line);
  const TorcsImportReport& r = files.report;
  Json j = importJson({"torcs", name, spec_path, csv_path, r.points, line.length(), widths.min_m, widths.max_m,
                       findCrossings(line, widths.max_m).bridges()});
  j["torcs_name"] = r.track_name;
  j["segments"] = r.segments;
  j["torcs_length_m"] = tenths(r.length_m);
  j["elevation_range_m"] = tenths(r.elevation_range_m);
  return printImport(j, options);
}

// The importers by the file's extension (lower case).
struct Importer {
  const char* extension;
  const char* what;
  int (*run)(const TrackImportOptions&, const CommonOptions&);
};
constexpr Importer kImporters[] = {
    {".csv", "a TUMFTM racetrack CSV", importTumftm},
    {".xml", "a TORCS track XML", importTorcs},
};

}  // namespace

int runTrackImport(const TrackImportOptions& import, const CommonOptions& options) {
  std::string ext = std::filesystem::path(import.file).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  std::string accepted;
  for (const Importer& i : kImporters) {
    if (ext == i.extension) return i.run(import, options);
    accepted += std::string(accepted.empty() ? "" : " or ") + i.extension + " (" + i.what + ")";
  }
  const Error e{import.file, 0, "", "a track file ending " + accepted, ext.empty() ? "no extension" : "'" + ext + "'"};
  std::cerr << "redline: " << e.message() << '\n';
  return kExitBadInput;
}

}  // namespace redline
