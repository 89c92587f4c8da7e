#include "assets/track_spec.h"

#include <toml++/toml.h>

#include "assets/io/regular_file.h"
#include "assets/toml_table_reader.h"
#include "assets/world_bounds.h"

namespace redline {

Result<TrackSpec> parseTrackSpec(std::string_view text, const std::string& path) {
  toml::table root;
  if (auto error = parseToml(text, path, root)) return *error;
  ConfigFile file{path, std::nullopt};
  TomlTableReader top(file, &root, "", 1);
  TomlTableReader t = top.table("track");
  TrackSpec spec;
  spec.file = path;
  spec.name = t.string("name", {});
  // One width, or widths per point: widths_m beside the points, never with road_width_m (one of
  // them would be ignored); a TUMFTM file's own, where road_width_m may stand as the circuit's
  // nominal width (as the TORCS converter writes it) but the road is the file's.
  if (t.has("widths_m")) {
    if (t.has("road_width_m")) t.fail("road_width_m", "no road_width_m with widths_m (the widths are per point)");
    spec.road_width_m = 0;
  } else if (t.has("centerline_tumftm") && !t.has("road_width_m")) {
    spec.road_width_m = 0;
  } else {
    spec.road_width_m = t.number("road_width_m", Bounds::open(0, 100), "m");
  }
  spec.wall_height_m = t.number("wall_height_m", Bounds::open(0, 50), "m");
  spec.sectors = t.integer("sectors", 2, 20);
  if (t.has("runoff_m")) {
    if (t.has("collision_mesh")) t.fail("runoff_m", "no runoff_m with collision_mesh (the mesh gives the walls)");
    spec.runoff_m = t.number("runoff_m", Bounds::closed(0, 50), "m");
  }
  if (t.has("runoff_surface")) {
    if (!t.has("runoff_m")) t.fail("runoff_surface", "runoff_surface only beside runoff_m");
    const std::string name = t.string("runoff_surface", {"grass", "gravel"});
    if (const auto surface = surfaceNamed(name)) spec.runoff_surface = *surface;
  }
  const std::filesystem::path dir = std::filesystem::path(path).parent_path();
  if (t.has("collision_mesh")) {
    spec.collision_mesh_line = t.lineOf("collision_mesh");
    spec.collision_mesh = dir / t.string("collision_mesh", {});
    spec.centerline_line = t.lineOf("centerline");
    spec.centerline_csv = dir / t.string("centerline", {});
    if (t.has("visual_mesh")) {
      spec.visual_mesh_line = t.lineOf("visual_mesh");
      spec.visual_mesh = dir / t.string("visual_mesh", {});
    }
  } else if (t.has("centerline_tumftm")) {
    spec.centerline_tumftm_line = t.lineOf("centerline_tumftm");
    spec.centerline_tumftm = dir / t.string("centerline_tumftm", {});
    if (t.has("points")) t.fail("points", "no points with centerline_tumftm (the file gives the road)");
  } else {
    spec.points_line = t.lineOf("points");
    spec.points = t.points("points", 4, Bounds::closed(-kWorldHalfExtentM, kWorldHalfExtentM));
    if (t.has("banking_deg")) {
      spec.banking_deg = t.numbers("banking_deg", 1, Bounds::closed(-30, 30), "degrees, left edge up");
      if (spec.banking_deg.size() != spec.points.size()) {
        t.fail("banking_deg", "one banking per point (" + std::to_string(spec.points.size()) + ")",
               std::to_string(spec.banking_deg.size()));
      }
    }
    if (t.has("widths_m")) {
      spec.widths_m = t.numbers("widths_m", 1, Bounds::open(0, 100), "m");
      if (spec.widths_m.size() != spec.points.size()) {
        t.fail("widths_m", "one width per point (" + std::to_string(spec.points.size()) + ")",
               std::to_string(spec.widths_m.size()));
      }
    }
  }
  if (t.has("terrain")) {
    TomlTableReader h = t.table("terrain");
    spec.terrain = true;
    spec.heightmap_line = h.lineOf("heightmap");
    spec.heightmap.file = dir / h.string("heightmap", {});
    // 2049² samples make 8.4 million terrain triangles, as many as a GPU draws at a frame rate;
    // 8193² would be 134 million, gigabytes before the first frame.
    spec.heightmap.samples = h.integer("samples", 2, 2049);
    spec.heightmap.bits = h.integer("bits", 8, 16);
    if (spec.heightmap.bits != 8 && spec.heightmap.bits != 16) h.fail("bits", "8 or 16");
    // The terrain's span, (samples - 1) x cell_m, is checked against the world's bounds below.
    spec.heightmap.cell_m = h.number("cell_m", Bounds::openClosed(0, 1000), "m");
    // Everest stands 8.8 km above the sea; no circuit's ground rises 10 km.
    spec.heightmap.height_m = h.number("height_m", Bounds::openClosed(0, 10000), "m");
    if (0.5 * (spec.heightmap.samples - 1) * spec.heightmap.cell_m > kWorldHalfExtentM) {
      h.fail("cell_m", std::string("a terrain that reaches at most ") + kWorldBoundsText + " ((samples - 1) x cell_m / 2)");
    }
    h.finish();
  }
  if (t.has("city")) {
    TomlTableReader c = t.table("city");
    spec.city = true;
    CitySettings& s = spec.city_settings;
    s.seed = static_cast<std::uint64_t>(c.integer("seed", 0, 2000000000));
    s.block_m = c.number("block_m", Bounds::closed(5, 500), "m");
    // The tallest building standing, the Burj Khalifa, is 828 m.
    s.min_height_m = c.number("min_height_m", Bounds::openClosed(0, 1000), "m");
    s.max_height_m = c.number("max_height_m", Bounds::openClosed(0, 1000), "m");
    if (s.max_height_m < s.min_height_m) c.fail("max_height_m", "a height >= min_height_m");
    c.finish();
  }
  t.finish();
  top.finish();
  if (file.error) return *file.error;
  return spec;
}

Result<TrackSpec> loadTrackSpec(const std::filesystem::path& path) {
  const Result<std::string> text = readWholeFile(path, "a readable track spec (data/tracks/NAME.toml or a path)");
  if (!text) return text.error();
  return parseTrackSpec(text.value(), path.string());
}

}  // namespace redline
