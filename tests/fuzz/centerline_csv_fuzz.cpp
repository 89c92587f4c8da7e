// Fuzzes the imported track's centerline reader (assets/centerline_csv.h), which reads only
// from a path: the input is written to a scratch file first.
#include <cstddef>
#include <cstdint>

#include "assets/centerline_csv.h"
#include "fuzz_support.h"

using namespace redline;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static fuzz::ScratchFile file("centerline.csv");
  const Error where{"fuzz/track.toml", 7, "track.centerline", "", ""};
  const Result<std::vector<Vec3>> points = readCenterlineCsv(file.write(fuzz::asText(data, size)), where);
  if (!points) {
    fuzz::checkOneLine(points.error());
    return 0;
  }
  fuzz::check(points.value().size() >= 4, "at least 4 centerline points");
  for (const Vec3& p : points.value()) {
    fuzz::checkFinite(p.x, "x_m");
    fuzz::checkFinite(p.y, "y_m");
    fuzz::checkFinite(p.z, "z_m");
  }
  return 0;
}
