#include "assets/mesh_export.h"

#include <cstdio>
#include <fstream>
#include <sstream>
#include <system_error>

namespace redline {
namespace {

Result<bool> writeAtomically(const std::filesystem::path& path, const std::string& text) {
  const std::filesystem::path tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << text;
    if (!out) return Error{tmp.string(), 0, "", "a writable file", "a write error"};
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) return Error{path.string(), 0, "", "a writable file", ec.message()};
  return true;
}

std::string number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4f", v);
  return buffer;
}

std::string collada(const TriangleMesh& mesh, const std::string& name) {
  std::ostringstream x;
  x << "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n"
    << "<COLLADA xmlns=\"http://www.collada.org/2005/11/COLLADASchema\" version=\"1.4.1\">\n"
    << "  <asset><contributor><authoring_tool>Redline</authoring_tool></contributor>"
    << "<unit name=\"meter\" meter=\"1\"/><up_axis>Z_UP</up_axis></asset>\n"
    << "  <library_geometries>\n    <geometry id=\"" << name << "\" name=\"" << name << "\"><mesh>\n"
    << "      <source id=\"" << name << "-positions\"><float_array id=\"" << name
    << "-positions-array\" count=\"" << 3 * mesh.vertices.size() << "\">";
  for (const Vec3& v : mesh.vertices) x << number(v.x) << ' ' << number(v.y) << ' ' << number(v.z) << ' ';
  x << "</float_array>\n        <technique_common><accessor source=\"#" << name
    << "-positions-array\" count=\"" << mesh.vertices.size()
    << "\" stride=\"3\"><param name=\"X\" type=\"float\"/><param name=\"Y\" type=\"float\"/>"
    << "<param name=\"Z\" type=\"float\"/></accessor></technique_common></source>\n"
    << "      <vertices id=\"" << name << "-vertices\"><input semantic=\"POSITION\" source=\"#" << name
    << "-positions\"/></vertices>\n      <triangles count=\"" << mesh.triangles.size()
    << "\"><input semantic=\"VERTEX\" source=\"#" << name << "-vertices\" offset=\"0\"/><p>";
  for (const auto& t : mesh.triangles) x << t[0] << ' ' << t[1] << ' ' << t[2] << ' ';
  x << "</p></triangles>\n    </mesh></geometry>\n  </library_geometries>\n"
    << "  <library_visual_scenes><visual_scene id=\"scene\"><node id=\"" << name
    << "-node\"><instance_geometry url=\"#" << name << "\"/></node></visual_scene>"
    << "</library_visual_scenes>\n  <scene><instance_visual_scene url=\"#scene\"/></scene>\n"
    << "</COLLADA>\n";
  return x.str();
}

std::string obj(const TriangleMesh& mesh, const std::string& name) {
  std::ostringstream o;
  o << "# Redline track visual mesh: metres, z up; vertex colours after the position.\no " << name << "\n";
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const Vec3& v = mesh.vertices[i];
    o << "v " << number(v.x) << ' ' << number(v.y) << ' ' << number(v.z);
    if (i < mesh.colours.size()) {
      o << ' ' << number(mesh.colours[i][0]) << ' ' << number(mesh.colours[i][1]) << ' '
        << number(mesh.colours[i][2]);
    }
    o << '\n';
  }
  for (const auto& t : mesh.triangles) o << "f " << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << '\n';
  return o.str();
}

std::string csv(const Centerline& line) {
  std::ostringstream c;
  c << "index,x_m,y_m,z_m,distance_m,half_width_m\n";
  for (int i = 0; i < line.size(); ++i) {
    const CenterlinePoint& p = line[i];
    c << i << ',' << number(p.position.x) << ',' << number(p.position.y) << ','
      << number(p.position.z) << ',' << number(p.distance_m) << ',' << number(p.half_width_m) << '\n';
  }
  return c.str();
}

std::string spec(const Track& track, double road_width_m) {
  std::ostringstream t;
  t << "# Written by redline track build: the meshes and centerline beside this file.\n"
    << "# The road's half width at each point is centerline.csv's; road_width_m is its start line's.\n"
    << "[track]\nname = \"" << track.name << "\"\nroad_width_m = " << road_width_m
    << "\nwall_height_m = " << track.wall_height_m << "\nsectors = " << track.sectors
    << "\ncollision_mesh = \"collision.dae\"\nvisual_mesh = \"visual.obj\"\ncenterline = \"centerline.csv\"\n";
  return t.str();
}

}  // namespace

Result<bool> exportTrack(const Track& track, double road_width_m, const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return Error{dir.string(), 0, "--out", "a directory that can be created", ec.message()};
  for (const auto& [file, text] :
       {std::pair{dir / "collision.dae", collada(track.collision, "collision")},
        std::pair{dir / "visual.obj", obj(track.visual, "visual")},
        std::pair{dir / "centerline.csv", csv(track.centerline)},
        std::pair{dir / "track.toml", spec(track, road_width_m)}}) {
    const Result<bool> written = writeAtomically(file, text);
    if (!written) return written.error();
  }
  return true;
}

}  // namespace redline
