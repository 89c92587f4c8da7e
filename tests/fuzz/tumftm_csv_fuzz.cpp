// Fuzzes the TUMFTM racetrack CSV reader (assets/tumftm_csv.h) and the road made from what it
// accepts (assets/tumftm_road.h): an Error is one line; a file read is finite, in its bounds, and
// makes finite control points with positive widths.
#include <cstddef>
#include <cstdint>

#include "assets/tumftm_csv.h"
#include "assets/tumftm_road.h"
#include "fuzz_support.h"

using namespace redline;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const Result<TumftmCsv> csv = parseTumftmCsv(fuzz::asText(data, size), "fuzz/track.csv");
  if (!csv) {
    fuzz::checkOneLine(csv.error());
    return 0;
  }
  fuzz::check(csv.value().rows.size() >= kMinTumftmRows, "at least the fewest rows");
  for (const TumftmCsvRow& r : csv.value().rows) {
    fuzz::checkFinite(r.x_m, "x_m");
    fuzz::checkFinite(r.y_m, "y_m");
    fuzz::check(r.w_left_m >= kMinTumftmWidthM && r.w_left_m <= kMaxTumftmWidthM, "w_tr_left_m in bounds");
    fuzz::check(r.w_right_m >= kMinTumftmWidthM && r.w_right_m <= kMaxTumftmWidthM, "w_tr_right_m in bounds");
  }
  const RoadControls road = tumftmRoad(csv.value());
  fuzz::check(road.points.size() == road.widths_m.size(), "a width per point");
  for (std::size_t i = 0; i < road.points.size(); ++i) {
    fuzz::checkFinite(road.points[i].x, "control x");
    fuzz::checkFinite(road.points[i].y, "control y");
    fuzz::checkFinite(road.points[i].z, "control z");
    fuzz::check(road.widths_m[i] > 0, "a positive width");
  }
  return 0;
}
