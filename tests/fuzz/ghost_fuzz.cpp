// Fuzzes the ghost decoder (assets/records/ghost_file.h) on bytes held in memory.
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "assets/records/ghost_file.h"
#include "fuzz_support.h"

using namespace redline;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes = fuzz::asText(data, size);
  const Result<Ghost> decoded = decodeGhost(bytes, "fuzz/track.rlg");
  if (!decoded) {
    fuzz::checkOneLine(decoded.error());
    return 0;
  }
  const Ghost& g = decoded.value();
  fuzz::check(!g.track.empty(), "a track name");
  fuzz::check(std::isfinite(g.lap.lap_s) && g.lap.lap_s > 0, "lap_s > 0");
  fuzz::check(g.lap.samples.size() >= 2 && g.lap.samples.size() <= kMaxGhostSamples, "2 to kMaxGhostSamples samples");
  for (std::size_t i = 0; i < g.lap.samples.size(); ++i) {
    const LapTraceSample& s = g.lap.samples[i];
    fuzz::checkFinite(s.t_s, "t_s");
    fuzz::checkFinite(s.position.x + s.position.y + s.position.z, "position");
    if (i > 0) fuzz::check(s.t_s >= g.lap.samples[i - 1].t_s, "samples in time order");
  }
  // The ghost's fields are floats and strings read as written: encoding what was decoded must
  // give back the very bytes, or the game would rewrite a ghost it only read.
  fuzz::check(encodeGhost(g) == bytes, "a decoded ghost re-encodes to the same bytes");
  return 0;
}
