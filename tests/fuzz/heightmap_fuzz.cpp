// Fuzzes the RAW heightmap reader (assets/heightmap.h), which reads only from a path.
// Input: byte 0 picks the format (bit 0: 16-bit, else 8-bit; bit 1: fit the samples to the
// data, so the read path is reached, rather than take byte 1 as samples - 2 and let the size
// be checked); the rest is the file. The spec's values are within the track spec's own bounds.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "assets/heightmap.h"
#include "fuzz_support.h"

using namespace redline;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 2) return 0;
  static fuzz::ScratchFile file("heightmap.raw");
  HeightmapSpec spec;
  spec.bits = (data[0] & 1) != 0 ? 16 : 8;
  spec.cell_m = 4;
  spec.height_m = 50;
  std::string_view raw = fuzz::asText(data + 2, size - 2);
  const std::size_t bytes_per = spec.bits == 16 ? 2 : 1;
  if ((data[0] & 2) != 0) {
    const auto side = static_cast<std::size_t>(std::sqrt(static_cast<double>(raw.size() / bytes_per)));
    spec.samples = static_cast<int>(std::max<std::size_t>(side, 2));
    raw = raw.substr(0, std::min(raw.size(), static_cast<std::size_t>(spec.samples) * spec.samples * bytes_per));
  } else {
    spec.samples = data[1] + 2;
  }
  spec.file = file.write(raw);
  const Error where{"fuzz/track.toml", 9, "track.terrain.heightmap", "", ""};
  const Result<Heightfield> field = loadHeightmap(spec, where);
  if (!field) {
    fuzz::checkOneLine(field.error());
    return 0;
  }
  const Heightfield& h = field.value();
  fuzz::check(h.samples == spec.samples, "the samples asked for");
  fuzz::check(h.heights_m.size() == static_cast<std::size_t>(h.samples) * h.samples, "samples² heights");
  const auto top = static_cast<float>(spec.height_m);
  for (float z : h.heights_m) fuzz::check(std::isfinite(z) && z >= 0 && z <= top, "heights in [0, height_m]");
  return 0;
}
