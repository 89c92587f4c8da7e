// Fuzzes the TORCS track import (assets/track_import/torcs_import.h) on the XML text: reading it,
// resolving its profile, planning, closing and sampling the lap. Any input is either an Error of
// one line or a closed centreline of finite numbers, evenly spaced, with positive widths.
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "assets/track_import/torcs_import.h"
#include "fuzz_support.h"

using namespace redline;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const Result<TorcsTrackXml> xml = parseTorcsTrackXml(fuzz::asText(data, size), "fuzz/track.xml");
  if (!xml) {
    fuzz::checkOneLine(xml.error());
    return 0;
  }
  const Result<TorcsConvertedTrack> track = convertTorcsTrack(xml.value());
  if (!track) {
    fuzz::checkOneLine(track.error());
    return 0;
  }
  const std::vector<TumftmCsvRow>& rows = track.value().rows;
  const TorcsImportReport& r = track.value().report;
  fuzz::check(rows.size() >= 8 && static_cast<int>(rows.size()) == r.points, "at least 8 points, as reported");
  fuzz::check(r.spacing_m <= 2.0 + 1e-9, "points at most 2 m apart");
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const TumftmCsvRow& a = rows[i];
    fuzz::checkFinite(a.x_m, "x_m");
    fuzz::checkFinite(a.y_m, "y_m");
    fuzz::checkFinite(a.z_m, "z_m");
    fuzz::checkFinite(a.banking_deg, "banking_deg");
    fuzz::check(a.w_left_m > 0 && a.w_right_m > 0, "positive widths");
    const TumftmCsvRow& b = rows[(i + 1) % rows.size()];
    // Evenly spaced along the lap, the last point to the first too: a chord is at most its arc,
    // plus what closing the lap moved it (at most 5 m over the lap's points).
    fuzz::check(std::hypot(b.x_m - a.x_m, b.y_m - a.y_m) <= r.spacing_m + 5.0 / static_cast<double>(rows.size()) + 1e-6,
                "consecutive points no farther apart than the spacing", std::to_string(i));
  }
  return 0;
}
