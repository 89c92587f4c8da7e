#pragma once
// The track spec (data/tracks/*.toml's format, assets/track_spec.h) of an imported circuit whose
// road is a TUMFTM centreline CSV beside it: `centerline_tumftm = "NAME.csv"` in place of the
// control points, the widths per point in the CSV; road_width_m is the nominal width (what a
// reader without per-point widths, and the spec's own checks, use).

#include <string>
#include <vector>

namespace redline {

struct ImportedSpec {
  std::string name;             ///< The circuit's name, shown in menus.
  std::string centerline_file;  ///< The CSV's file name, relative to the spec.
  double road_width_m = 12;
  double wall_height_m = 5;     ///< Redline's walls: several times the car's height (report 5.1).
  int sectors = 3;
  std::vector<std::string> comments;  ///< Lines for the header (where it came from, how it closed).
};

/// The spec's TOML text.
[[nodiscard]] std::string importedSpecToml(const ImportedSpec& spec);

}  // namespace redline
