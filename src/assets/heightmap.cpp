#include "assets/heightmap.h"

#include <string>

#include "assets/io/regular_file.h"

namespace redline {

Result<Heightfield> loadHeightmap(const HeightmapSpec& spec, const Error& where) {
  Error e = where;
  const std::size_t bytes_per = spec.bits == 16 ? 2 : 1;
  const std::size_t expected = static_cast<std::size_t>(spec.samples) * spec.samples * bytes_per;
  // Read through the regular-file check, so that a FIFO is refused rather than waited on and a
  // file that stat(2) sees but this process may not read is an error, not a crash.
  const Result<std::string> read = readWholeFile(spec.file, "a RAW heightmap file", e.key);
  if (!read) {
    e.expected = "a readable RAW heightmap file";
    e.got = "'" + spec.file.string() + "', " + read.error().got;
    return e;
  }
  const std::string& raw_bytes = read.value();
  if (raw_bytes.size() != expected) {
    e.expected = "a heightmap of " + std::to_string(spec.samples) + " x " + std::to_string(spec.samples) +
                 " " + std::to_string(spec.bits) + "-bit samples (" + std::to_string(expected) + " bytes)";
    e.got = "'" + spec.file.string() + "' of " + std::to_string(raw_bytes.size()) + " bytes";
    return e;
  }
  const auto* raw = reinterpret_cast<const unsigned char*>(raw_bytes.data());
  Heightfield field;
  field.samples = spec.samples;
  field.cell_m = spec.cell_m;
  field.heights_m.resize(static_cast<std::size_t>(spec.samples) * spec.samples);
  const double full = spec.bits == 16 ? 65535.0 : 255.0;
  for (std::size_t i = 0; i < field.heights_m.size(); ++i) {
    const double value = bytes_per == 2 ? raw[2 * i] | (raw[2 * i + 1] << 8) : raw[i];
    field.heights_m[i] = static_cast<float>(value / full * spec.height_m);
  }
  return field;
}

}  // namespace redline
