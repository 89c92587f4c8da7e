#include "assets/road_controls.h"

#include "assets/tumftm_csv.h"
#include "assets/tumftm_road.h"

namespace redline {

Result<RoadControls> roadControls(const TrackSpec& spec) {
  if (!spec.centerline_tumftm.empty()) {
    Result<TumftmCsv> csv = readTumftmCsv(spec.centerline_tumftm);
    if (!csv) {
      Error e = csv.error();
      // A file that cannot be opened at all: say which spec key named it.
      if (e.line == 0) {
        e.got = "'" + spec.centerline_tumftm.string() + "' (track.centerline_tumftm in " + spec.file + "): " + e.got;
      }
      return e;
    }
    return tumftmRoad(csv.value());
  }
  RoadControls c;
  c.points = spec.points;
  c.widths_m = spec.widths_m.empty() ? std::vector<double>(spec.points.size(), spec.road_width_m) : spec.widths_m;
  c.banking_deg = spec.banking_deg;
  return c;
}

}  // namespace redline
