// The AI laps the tracks that pass over themselves (issue 18, item 3): data/tracks/figure_eight.toml
// (points with z, a 7 m bridge) and tests/data/tracks/crossing_2d.toml (a TUMFTM file without
// elevations that the import raises), as `redline drive` runs them.

#include <gtest/gtest.h>

#include <string>

#include "assets/track_builder.h"
#include "assets/track_spec.h"
#include "sim/race/race.h"
#include "test_car.h"

namespace redline {
namespace {

void lapsOver(const std::string& spec_path) {
  const Result<TrackSpec> spec = loadTrackSpec(spec_path);
  ASSERT_TRUE(spec.ok()) << spec.error().message();
  const Result<Track> track = buildTrack(spec.value());
  ASSERT_TRUE(track.ok()) << track.error().message();
  RaceOptions options;
  options.laps = 2;
  const RaceResult r = runRace(track.value(), test::shippedR8(), options);
  ASSERT_EQ(r.cars.size(), 1u);
  EXPECT_TRUE(r.cars[0].finished);
  EXPECT_EQ(r.cars[0].laps.size(), 2u);
  EXPECT_EQ(r.cars[0].wall_hits, 0);
  EXPECT_EQ(r.cars[0].resets, 0);
  EXPECT_EQ(r.cars[0].wrong_way_events, 0);
}

TEST(CrossingRace, TheAiLapsTheFigureEightOverAndUnderItsBridge) {
  lapsOver(std::string(REDLINE_DATA_DIR) + "/tracks/figure_eight.toml");
}

TEST(CrossingRace, TheAiLapsARaisedTwoDimensionalCrossing) {
  lapsOver(std::string(REDLINE_TEST_DATA_DIR) + "/tracks/crossing_2d.toml");
}

}  // namespace
}  // namespace redline
