#pragma once
// A track spec (data/tracks/*.toml): a closed spline through control points (or a TUMFTM
// centreline CSV), the road's width (one, or one per point) and the walls' height (report 5.1: several times the car's height). Or, instead of the points,
// a collision mesh, an optional visual mesh and a centerline made elsewhere (report 8.3–8.4),
// named relative to the spec.

#include <filesystem>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/vec3.h"
#include "assets/city_generator.h"
#include "assets/heightmap.h"
#include "sim/world/surface.h"

namespace redline {

struct TrackSpec {
  std::string file;           ///< Where it was read from (for messages).
  int points_line = 0;        ///< Line of the points array (for messages).
  std::string name;
  std::vector<Vec3> points;   ///< Control points in driving order; z is elevation (m).
  std::vector<double> banking_deg;  ///< Per control point, left edge up; empty for a flat road.
  /// The road's width per control point (m), interpolated along the spline between them; empty:
  /// road_width_m all the way round.
  std::vector<double> widths_m;
  /// One width for the whole lap (m); beside a TUMFTM file only its nominal width; 0 for widths_m.
  double road_width_m = 12;
  double wall_height_m = 5;
  /// Run-off between each road edge and its wall (m), of `runoff_surface`; 0: the walls at the
  /// road's edges, as every shipped track has them. Built tracks only (not a collision_mesh).
  double runoff_m = 0;
  Surface runoff_surface = Surface::Grass;
  int sectors = 3;
  bool city = false;          ///< A procedural city fills the infield ([track.city]).
  CitySettings city_settings;
  bool terrain = false;       ///< A heightmap is the ground ([track.terrain]); the road follows it.
  HeightmapSpec heightmap;
  int heightmap_line = 0;

  // A track made in another tool: meshes and centerline (empty when built from points).
  std::filesystem::path collision_mesh;
  std::filesystem::path visual_mesh;
  std::filesystem::path centerline_csv;
  int collision_mesh_line = 0;
  int visual_mesh_line = 0;
  int centerline_line = 0;

  /// Or the road's centre and widths from a TUMFTM racetrack CSV (assets/tumftm_csv.h), built
  /// as the points are; empty when the spec gives points.
  std::filesystem::path centerline_tumftm;
  int centerline_tumftm_line = 0;

  [[nodiscard]] bool imported() const { return !collision_mesh.empty(); }
};

Result<TrackSpec> loadTrackSpec(const std::filesystem::path& path);
Result<TrackSpec> parseTrackSpec(std::string_view text, const std::string& path);

}  // namespace redline
