#include "app/cli/track_import_command.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <iostream>

#include "app/cli/result_json.h"
#include "assets/track_import/tumftm_import.h"

namespace redline {
namespace {

double tenths(double v) { return std::round(v * 10) / 10; }

int importTumftm(const TrackImportOptions& import, const CommonOptions& options) {
  const Result<TumftmImported> done =
      importTumftmTrack(TumftmImportRequest{import.file, import.out_dir, import.name, import.force});
  if (!done) {
    std::cerr << "redline: " << done.error().message() << '\n';
    return kExitBadInput;
  }
  const TumftmImported& t = done.value();
  Json j;
  j["format"] = "tumftm";
  j["name"] = t.name;
  j["spec"] = t.spec.string();
  j["files"] = {t.spec.filename().string(), t.centerline.filename().string()};
  j["rows"] = t.rows;
  j["length_m"] = tenths(t.length_m);
  j["min_width_m"] = tenths(t.min_width_m);
  j["max_width_m"] = tenths(t.max_width_m);
  if (options.json) {
    std::cout << jsonLine(j) << '\n';
  } else {
    std::cout << "imported\n" << toText(j);
  }
  return kExitOk;
}

// The importers by the file's extension (lower case). The TORCS converter's ".xml" joins here.
struct Importer {
  const char* extension;
  const char* what;
  int (*run)(const TrackImportOptions&, const CommonOptions&);
};
constexpr Importer kImporters[] = {
    {".csv", "a TUMFTM racetrack CSV", importTumftm},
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
