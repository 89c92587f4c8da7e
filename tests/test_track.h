#pragma once
// The short test loop (tests/data/tracks/short_loop.toml), built once per test binary: the track
// the race, records and replay tests lap quickly.

#include <string>

#include "assets/track_builder.h"
#include "assets/track_spec.h"

namespace redline::test {

inline const Track& shortLoop() {
  static const Track track =
      buildTrack(loadTrackSpec(std::string(REDLINE_TEST_DATA_DIR) + "/tracks/short_loop.toml").value()).value();
  return track;
}

}  // namespace redline::test
