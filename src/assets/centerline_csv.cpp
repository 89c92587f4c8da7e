#include "assets/centerline_csv.h"

#include <cmath>
#include <sstream>
#include <string>

#include "assets/io/regular_file.h"
#include "assets/world_bounds.h"

namespace redline {

namespace {

// The sixth field of a line (half_width_m), if it is there and a width a road can have.
bool halfWidthOf(const std::string& line, double& half_width_m) {
  std::istringstream fields(line);
  std::string cell;
  for (int k = 0; k < 6; ++k) {
    if (!std::getline(fields, cell, ',')) return false;
  }
  try {
    std::size_t used = 0;
    half_width_m = std::stod(cell, &used);
    return used == cell.size() && std::isfinite(half_width_m) && half_width_m > 0 && half_width_m < 50;
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace

Result<std::vector<Vec3>> readCenterlineCsv(const std::filesystem::path& file, const Error& where,
                                            std::vector<double>* half_widths_m) {
  bool every_width = true;
  if (half_widths_m) half_widths_m->clear();
  const Result<std::string> text = readWholeFile(file, "a centerline CSV (index,x_m,y_m,z_m,...)");
  if (!text) {
    Error e = where;
    e.expected = "a readable centerline CSV (index,x_m,y_m,z_m,...)";
    e.got = "'" + file.string() + "', " + text.error().got;
    return e;
  }
  std::istringstream in(text.value());
  std::vector<Vec3> points;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();  // Written on Windows (CRLF).
    if (number == 1 || line.empty()) continue;  // The header.
    std::istringstream fields(line);
    std::string cell;
    double v[4] = {0, 0, 0, 0};
    int k = 0;
    bool ok = true;
    while (k < 4 && std::getline(fields, cell, ',')) {
      try {
        std::size_t used = 0;
        v[k] = std::stod(cell, &used);
        ok = ok && used == cell.size() && std::isfinite(v[k]);
        // Coordinates within the world's bounds (the index, k = 0, is only counted).
        if (k > 0 && std::fabs(v[k]) > kWorldHalfExtentM) {
          return Error{file.string(), number, "", std::string("coordinates ") + kWorldBoundsText, "'" + cell + "'"};
        }
      } catch (const std::exception&) {
        ok = false;
      }
      ++k;
    }
    if (!ok || k < 4) {
      return Error{file.string(), number, "", "index,x_m,y_m,z_m numbers on every line", "'" + line + "'"};
    }
    points.push_back({v[1], v[2], v[3]});
    double half = 0;
    if (half_widths_m && every_width && halfWidthOf(line, half)) {
      half_widths_m->push_back(half);
    } else {
      every_width = false;
    }
  }
  if (half_widths_m && !every_width) half_widths_m->clear();
  if (points.size() < 4) {
    return Error{file.string(), number, "", "at least 4 centerline points",
                 std::to_string(points.size())};
  }
  return points;
}

}  // namespace redline
