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

// A TORCS track: converted and written (torcs_import.h), then built from what was written, as
// `play` and `drive` will build it; a track that does not build takes its files away again.
int importTorcs(const TrackImportOptions& import, const CommonOptions& options) {
  const std::filesystem::path xml(import.file);
  const std::string name = import.name.empty() ? xml.stem().string() : import.name;
  if (!isTrackFileStem(name)) {
    return refuse(Error{"", 0, "--name", "a name of letters, digits, '.', '_' or '-', not starting with '.'", "'" + name + "'"});
  }
  const std::filesystem::path out(import.out_dir);
  std::error_code ec;
  for (const std::filesystem::path& p : {out / (name + ".toml"), out / (name + ".csv")}) {
    if (!import.force && std::filesystem::exists(p, ec)) {
      return refuse(Error{p.string(), 0, "--force", "no file there already (--force to overwrite it)", "an existing file"});
    }
  }
  const Result<ImportedTrackFiles> written = importTorcsTrack(xml, out, name);
  if (!written) return refuse(written.error());
  const ImportedTrackFiles& files = written.value();
  const Result<TrackSpec> spec = loadTrackSpec(files.spec);
  const Result<Track> track = spec ? buildTrack(spec.value()) : Result<Track>(spec.error());
  if (!track) {
    std::filesystem::remove(files.spec, ec);
    std::filesystem::remove(files.centerline, ec);
    return refuse(track.error());
  }
  const Centerline& line = track.value().centerline;
  double min_width_m = 1e9, max_width_m = 0;
  for (int i = 0; i < line.size(); ++i) {
    min_width_m = std::min(min_width_m, 2 * line[i].half_width_m);
    max_width_m = std::max(max_width_m, 2 * line[i].half_width_m);
  }
  const TorcsImportReport& r = files.report;
  Json j = importJson({"torcs", name, files.spec, files.centerline, r.points, line.length(), min_width_m, max_width_m,
                           findCrossings(line, max_width_m).bridges()});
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
