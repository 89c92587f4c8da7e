#include "assets/track_import/torcs_import.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <system_error>

#include "assets/records/atomic_write.h"
#include "assets/track_import/imported_spec_writer.h"
#include "assets/track_import/torcs_centreline.h"
#include "assets/track_import/torcs_profile.h"
#include "assets/track_import/torcs_segments.h"
#include "assets/world_bounds.h"

namespace redline {
namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;
// No circuit is longer than the Nordschleife's 20.8 km by much; 100 km is the world's width
// (assets/world_bounds.h), and bounds the points written (50 000 at 2 m).
constexpr double kMaxLapLengthM = 100000.0;
// No circuit is shorter; a lap of a few metres is a file's mistake, not a road.
constexpr double kMinLapLengthM = 50.0;
// The fewest points a centreline may have (a spec's spline needs four).
constexpr int kMinPoints = 8;
// Profile steps of the whole lap: TORCS's tracks have a few thousand (spring: 22 km in 8 m steps).
// The bound keeps a file of a million tiny segments of 10000 steps each from asking for billions.
constexpr long long kMaxSteps = 2000000;

/// Centres the plan view's bounding box on the origin and puts the lowest point at z = 0.
void place(std::vector<TorcsCentrelinePoint>& points) {
  double x0 = points[0].x_m, x1 = x0, y0 = points[0].y_m, y1 = y0, z0 = points[0].z_m;
  for (const TorcsCentrelinePoint& p : points) {
    x0 = std::min(x0, p.x_m);
    x1 = std::max(x1, p.x_m);
    y0 = std::min(y0, p.y_m);
    y1 = std::max(y1, p.y_m);
    z0 = std::min(z0, p.z_m);
  }
  const double cx = (x0 + x1) / 2, cy = (y0 + y1) / 2;
  for (TorcsCentrelinePoint& p : points) {
    p.x_m -= cx;
    p.y_m -= cy;
    p.z_m -= z0;
  }
}

bool validName(const std::string& name) {
  if (name.empty() || name.front() == '.' || name.size() > 200) return false;
  return std::all_of(name.begin(), name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '.' || c == '_' || c == '-';
  });
}

std::string fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

}  // namespace

Result<TorcsConvertedTrack> convertTorcsTrack(const TorcsTrackXml& track, const TorcsImportSettings& settings) {
  const std::vector<TorcsSegmentProfile> profiles = resolveTorcsProfiles(track);
  double nominal = 0;
  long long steps = 0;
  for (const TorcsSegmentProfile& p : profiles) {
    nominal += p.nominal_length_m;
    steps += p.steps;
  }
  if (nominal > kMaxLapLengthM || nominal < kMinLapLengthM) {
    return Error{track.file, track.segments_line, track.segments_key, "a lap 50 m to 100 km long",
                 fixed(nominal, 1) + " m"};
  }
  if (steps > kMaxSteps) {
    return Error{track.file, track.segments_line, track.segments_key,
                 "at most " + std::to_string(kMaxSteps) + " profile steps in the lap (longer profil steps length)",
                 std::to_string(steps)};
  }
  const std::vector<TorcsSegmentPlan> plans = planTorcsSegments(track, profiles);
  const double length = torcsLapLength(plans);
  const int count = std::max(kMinPoints, static_cast<int>(std::ceil(length / settings.max_spacing_m)));
  Result<std::vector<TorcsCentrelinePoint>> closed =
      closeTorcsLap(plans, count, settings.closure, track.file, track.segments_line, track.segments_key);
  if (!closed) return closed.error();
  std::vector<TorcsCentrelinePoint>& points = closed.value();
  place(points);

  TorcsConvertedTrack out;
  TorcsImportReport& r = out.report;
  r.track_name = track.name;
  r.segments = static_cast<int>(track.segments.size());
  r.length_m = length;
  r.points = count;
  r.spacing_m = length / count;
  r.closure = measureTorcsClosure(plans);
  out.rows.reserve(points.size());
  for (const TorcsCentrelinePoint& p : points) {
    if (std::fabs(p.x_m) > kWorldHalfExtentM || std::fabs(p.y_m) > kWorldHalfExtentM) {
      return Error{track.file, track.segments_line, track.segments_key,
                   std::string("a road ") + kWorldBoundsText + " once centred", fixed(p.x_m, 0) + ", " + fixed(p.y_m, 0)};
    }
    r.elevation_range_m = std::max(r.elevation_range_m, p.z_m);  // The lowest is at 0.
    r.max_abs_banking_deg = std::max(r.max_abs_banking_deg, std::fabs(p.banking_rad) * kRadToDeg);
    out.rows.push_back({p.x_m, p.y_m, p.width_m / 2, p.width_m / 2, p.z_m, p.banking_rad * kRadToDeg});
  }
  return out;
}

Result<ImportedTrackFiles> importTorcsTrack(const std::filesystem::path& xml, const std::filesystem::path& out_dir,
                                            const std::string& name, const TorcsImportSettings& settings) {
  if (!validName(name)) {
    return Error{"", 0, "name", "a file name of letters, digits, '.', '_' or '-' (not starting with '.')", name};
  }
  const Result<TorcsTrackXml> track = loadTorcsTrackXml(xml);
  if (!track) return track.error();
  const Result<TorcsConvertedTrack> converted = convertTorcsTrack(track.value(), settings);
  if (!converted) return converted.error();
  const TorcsImportReport& r = converted.value().report;

  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec) return Error{out_dir.string(), 0, "--out", "a directory that can be made and written to", ec.message()};
  ImportedTrackFiles files;
  files.centerline = out_dir / (name + ".csv");
  files.spec = out_dir / (name + ".toml");
  files.report = r;

  ImportedSpec spec;
  spec.name = r.track_name;
  spec.centerline_file = files.centerline.filename().string();
  spec.road_width_m = track.value().width_m;
  spec.comments = {
      r.track_name + ": imported from the TORCS track " + xml.filename().string() + " (redline track import).",
      "Centreline: " + spec.centerline_file + ", " + std::to_string(r.points) + " points every " +
          fixed(r.spacing_m, 3) + " m; " + fixed(r.length_m, 1) + " m round, as TORCS builds its " +
          std::to_string(r.segments) + " segments.",
      "As built the lap missed its start by " + fixed(r.closure.gap_m, 3) + " m, " +
          fixed(r.closure.z_gap_m, 3) + " m in height and " + fixed(r.closure.heading_error_rad * kRadToDeg, 4) +
          " deg in heading; spread evenly over the lap.",
      "Elevation range " + fixed(r.elevation_range_m, 1) + " m; banking up to " + fixed(r.max_abs_banking_deg, 1) +
          " deg. Driven in TORCS's direction; the start line is the first point.",
  };
  if (Result<bool> w = writeFileAtomically(files.centerline, tumftmCsvText(converted.value().rows), "--out"); !w) {
    return w.error();
  }
  if (Result<bool> w = writeFileAtomically(files.spec, importedSpecToml(spec), "--out"); !w) return w.error();
  return files;
}

}  // namespace redline
