#include "assets/track_import/tumftm_import.h"

#include <algorithm>
#include <system_error>

#include "assets/io/regular_file.h"
#include "assets/records/atomic_write.h"
#include "assets/road_crossings.h"
#include "assets/track_builder.h"
#include "assets/track_spec.h"
#include "assets/tumftm_csv.h"

namespace redline {
namespace {

constexpr double kWallHeightM = 5;  // As the shipped tracks: several times the car's height (report 5.1).
constexpr int kSectors = 3;

std::string specText(const std::string& name, const std::filesystem::path& source, const std::string& csv_file) {
  std::string t;
  t += "# Imported by redline track import from " + source.filename().string() + "\n";
  t += "# (a TUMFTM racetrack-database CSV: centre line and per-point widths, in " + csv_file + ").\n";
  t += "[track]\n";
  t += "name = \"" + name + "\"\n";
  t += "centerline_tumftm = \"" + csv_file + "\"\n";
  t += "wall_height_m = " + std::to_string(static_cast<int>(kWallHeightM)) + "\n";
  t += "sectors = " + std::to_string(kSectors) + "\n";
  return t;
}

}  // namespace

bool isTrackFileStem(const std::string& name) {
  if (name.empty() || name.front() == '.' || name.size() > 100) return false;
  return std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' || c == '_' ||
           c == '-';
  });
}

Result<std::string> importedTrackName(const std::filesystem::path& source, const std::string& requested) {
  const std::string name = requested.empty() ? source.stem().string() : requested;
  if (!isTrackFileStem(name)) {
    return Error{"", 0, "--name", "a name of letters, digits, '.', '_' or '-', not starting with '.'", "'" + name + "'"};
  }
  return name;
}

RoadWidthRange roadWidthRange(const Centerline& line) {
  RoadWidthRange r{1e9, 0};
  for (int i = 0; i < line.size(); ++i) {
    r.min_m = std::min(r.min_m, 2 * line[i].half_width_m);
    r.max_m = std::max(r.max_m, 2 * line[i].half_width_m);
  }
  return r;
}

Result<TumftmImported> importTumftmTrack(const TumftmImportRequest& request) {
  const Result<std::string> named = importedTrackName(request.csv, request.name);
  if (!named) return named.error();
  const std::string& name = named.value();
  const Result<std::string> text = readWholeFile(request.csv, "a TUMFTM track CSV (x_m,y_m,w_tr_right_m,w_tr_left_m)");
  if (!text) return text.error();
  const Result<TumftmCsv> csv = parseTumftmCsv(text.value(), request.csv.string());
  if (!csv) return csv.error();

  // Built from the source where it is, before anything is written.
  TrackSpec spec;
  spec.file = request.csv.string();
  spec.name = name;
  spec.road_width_m = 0;
  spec.wall_height_m = kWallHeightM;
  spec.sectors = kSectors;
  spec.centerline_tumftm = request.csv;
  const Result<Track> track = buildTrack(spec);
  if (!track) return track.error();

  TumftmImported out;
  out.name = name;
  out.spec = request.out_dir / (name + ".toml");
  out.centerline = request.out_dir / (name + ".csv");
  out.rows = static_cast<int>(csv.value().rows.size());
  const Centerline& line = track.value().centerline;
  out.length_m = line.length();
  const RoadWidthRange widths = roadWidthRange(line);
  out.min_width_m = widths.min_m;
  out.max_width_m = widths.max_m;
  out.bridges = findCrossings(line, out.max_width_m).bridges();

  std::error_code ec;
  std::filesystem::create_directories(request.out_dir, ec);
  if (ec) return Error{request.out_dir.string(), 0, "--out", "a directory that can be created", ec.message()};
  for (const std::filesystem::path& p : {out.spec, out.centerline}) {
    // Importing a CSV already in DIR under its own name: the copy is the file itself.
    if (p == out.centerline && std::filesystem::equivalent(p, request.csv, ec)) continue;
    if (!request.force && std::filesystem::exists(p, ec)) {
      return Error{p.string(), 0, "--force", "no file there already (--force to overwrite it)", "an existing file"};
    }
  }
  if (!std::filesystem::equivalent(out.centerline, request.csv, ec)) {
    const Result<bool> copied = writeFileAtomically(out.centerline, text.value(), "--out");
    if (!copied) return copied.error();
  }
  const Result<bool> written = writeFileAtomically(out.spec, specText(name, request.csv, out.centerline.filename().string()), "--out");
  if (!written) return written.error();
  return out;
}

}  // namespace redline
