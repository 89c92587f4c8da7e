// The TORCS tracks installed on this machine (Debian's torcs-data, /usr/share/games/torcs/tracks),
// each imported and its CSV read back into the sim's Centerline: the lap closes as TORCS builds it,
// the road does not fold at a bend or cross itself except over a bridge (a figure of eight). Their
// licences differ from Redline's, so none is in the repository; where TORCS is not installed
// there is nothing to check and the test says it skipped. Prints one line per track (the figures
// for README's table).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "assets/track_import/polyline_crossings.h"
#include "assets/track_import/torcs_import.h"
#include "assets/track_import/tumftm_test_csv.h"
#include "sim/track/centerline.h"

namespace redline {
namespace {

constexpr double kDeg = std::numbers::pi / 180;
// A pass over another this much higher is a bridge (the import raises one to 6 m clear;
// TORCS's own bridges are lower: wheel-2 crosses over itself 10 m up).
constexpr double kBridgeClearanceM = 4.0;

std::vector<std::filesystem::path> installedTracks() {
  std::vector<std::filesystem::path> out;
  const std::filesystem::path root = "/usr/share/games/torcs/tracks";
  std::error_code ec;
  if (!std::filesystem::is_directory(root, ec)) return out;
  for (const auto& category : std::filesystem::directory_iterator(root, ec)) {
    for (const auto& track : std::filesystem::directory_iterator(category.path(), ec)) {
      const std::filesystem::path xml = track.path() / (track.path().filename().string() + ".xml");
      if (std::filesystem::is_regular_file(xml, ec)) out.push_back(xml);
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

TEST(TorcsInstalledTracks, ImportCloseAndMakeARoadThatDoesNotCrossItself) {
  const std::vector<std::filesystem::path> tracks = installedTracks();
  if (tracks.empty()) GTEST_SKIP() << "no TORCS tracks installed (/usr/share/games/torcs/tracks)";
  const std::filesystem::path out = std::filesystem::temp_directory_path() / "redline_torcs_installed";
  std::printf("%-22s %9s %8s %9s %6s %8s %6s %6s %9s %s\n", "track", "length_m", "gap_m", "dhead_deg", "dz_m",
              "elev_m", "bank", "turns", "minR/hw", "crossings (dz m)");
  for (const std::filesystem::path& xml : tracks) {
    const std::string name = xml.parent_path().parent_path().filename().string() + "-" + xml.stem().string();
    const Result<ImportedTrackFiles> files = importTorcsTrack(xml, out, name);
    ASSERT_TRUE(files.ok()) << files.error().message();
    const TorcsImportReport& r = files.value().report;
    EXPECT_LT(r.closure.gap_m, 1.0) << name;  // TORCS's own tracks close to centimetres.
    EXPECT_LT(std::fabs(r.closure.heading_error_rad), 0.1 * kDeg) << name;

    const test::TumftmCsv csv = test::readTumftmCsv(files.value().centerline);
    ASSERT_EQ(csv.bad_line, 0) << name;
    ASSERT_EQ(static_cast<int>(csv.rows.size()), r.points) << name;
    std::vector<Vec3> points;
    std::vector<double> banking;
    double half = 1e9;
    for (const TumftmCsvRow& row : csv.rows) {
      points.push_back({row.x_m, row.y_m, row.z_m});
      banking.push_back(row.banking_deg * kDeg);
      half = std::min(half, row.w_left_m);
    }
    const Centerline line(points, half, banking);
    // TORCS's length is the plan view's; the Centerline's is along the road, up and down hills.
    double plan_m = 0, along_m = 0;
    for (std::size_t i = 0; i < points.size(); ++i) {
      const Vec3& a = points[i];
      const Vec3& b = points[(i + 1) % points.size()];
      plan_m += std::hypot(b.x - a.x, b.y - a.y);
      along_m += std::sqrt((b.x - a.x) * (b.x - a.x) + (b.y - a.y) * (b.y - a.y) + (b.z - a.z) * (b.z - a.z));
    }
    // Chords are shorter than the arcs they cut, by spacing² / (24 r²) of their length: 0.5 % round
    // a 6 m hairpin at 2 m spacing, a few tenths of a metre on a dirt track's lap.
    EXPECT_NEAR(plan_m, r.length_m, 5e-4 * r.length_m) << name;
    EXPECT_NEAR(line.length(), along_m, 1e-6 * along_m) << name;
    double max_k = 0;
    for (int i = 0; i < line.size(); ++i) max_k = std::max(max_k, std::fabs(line[i].curvature));
    // The tightest bend's radius in half widths: below 1 the inner edge folds over itself.
    const double min_radius_in_half_widths = 1 / (max_k * half);
    EXPECT_GT(min_radius_in_half_widths, 1 / 0.95) << name;  // What track_builder refuses.

    const std::vector<test::PolylineCrossing> crossings = test::polylineCrossings(points);
    std::string listed;
    for (const test::PolylineCrossing& c : crossings) listed += " " + std::to_string(c.dz_m).substr(0, 5);
    if (r.closure.turns == 0) {
      EXPECT_FALSE(crossings.empty()) << name << ": a figure of eight crosses itself";
    }
    for (const test::PolylineCrossing& c : crossings) {
      EXPECT_GE(c.dz_m, kBridgeClearanceM) << name << ": crosses itself at points " << c.a << " and " << c.b;
    }
    std::printf("%-22s %9.2f %8.3f %9.5f %6.3f %8.2f %6.1f %6d %9.2f %s\n", name.c_str(), r.length_m, r.closure.gap_m,
                r.closure.heading_error_rad / kDeg, r.closure.z_gap_m, r.elevation_range_m, r.max_abs_banking_deg,
                r.closure.turns, min_radius_in_half_widths, listed.c_str());
  }
  std::filesystem::remove_all(out);
}

}  // namespace
}  // namespace redline
