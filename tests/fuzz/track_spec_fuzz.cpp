// Fuzzes the track spec reader (assets/track_spec.h) on TOML held in memory. The meshes,
// centerline and heightmap it names are not read here: they have harnesses of their own.
#include <cstddef>
#include <cstdint>

#include "assets/track_spec.h"
#include "fuzz_support.h"

using namespace redline;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const Result<TrackSpec> spec = parseTrackSpec(fuzz::asText(data, size), "fuzz/track.toml");
  if (!spec) {
    fuzz::checkOneLine(spec.error());
    return 0;
  }
  const TrackSpec& t = spec.value();
  fuzz::check(t.road_width_m > 0 && t.road_width_m < 100, "road width in (0, 100)");
  fuzz::check(t.wall_height_m > 0 && t.wall_height_m < 50, "wall height in (0, 50)");
  fuzz::check(t.sectors >= 2 && t.sectors <= 20, "sectors in [2, 20]");
  if (t.imported()) {
    fuzz::check(!t.centerline_csv.empty(), "an imported track names its centerline");
  } else {
    fuzz::check(t.points.size() >= 4, "at least 4 control points");
    for (const Vec3& p : t.points) {
      fuzz::checkFinite(p.x, "points x");
      fuzz::checkFinite(p.y, "points y");
      fuzz::checkFinite(p.z, "points z");
    }
    fuzz::check(t.banking_deg.empty() || t.banking_deg.size() == t.points.size(), "one banking per point");
  }
  if (t.terrain) {
    fuzz::check(t.heightmap.samples >= 2 && t.heightmap.samples <= 8193, "heightmap samples in range");
    fuzz::check(t.heightmap.bits == 8 || t.heightmap.bits == 16, "heightmap bits 8 or 16");
    fuzz::check(t.heightmap.cell_m > 0 && std::isfinite(t.heightmap.cell_m), "cell_m > 0");
    fuzz::check(t.heightmap.height_m > 0 && std::isfinite(t.heightmap.height_m), "height_m > 0");
  }
  if (t.city) {
    fuzz::check(t.city_settings.max_height_m >= t.city_settings.min_height_m, "city heights in order");
  }
  return 0;
}
