// The rollover soak's bounded stage for CI (issue 16): 50 of `redline test soak-rollover`'s
// random keyboard steering sequences on the shipped tracks, on each model, roll no car. The full
// 1000 are scripts/soak-rollover (figures in README.md). Before the track meshes' inner edges were
// smoothed (src/sim/world/internal_edges.h) this stage rolled cars on both models.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "app/cli/car_selection.h"
#include "app/cli/soak_rollover.h"
#include "assets/data_paths.h"

namespace redline {
namespace {

TEST(SoakRollover, KeyboardSequencesAreRampedAndRepeatable) {
  const std::vector<float> a = keyboardSteerSequence(7, 240, 3.0);
  const std::vector<float> b = keyboardSteerSequence(7, 240, 3.0);
  ASSERT_EQ(a.size(), 720u);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, keyboardSteerSequence(8, 240, 3.0));
  // Never past full lock, and never faster than the ramp's return rate (5/s: 1/48 a tick).
  double largest = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_LE(std::fabs(a[i]), 1.0f);
    largest = std::max(largest, std::fabs(static_cast<double>(a[i])));
    if (i > 0) {
      EXPECT_LE(std::fabs(a[i] - a[i - 1]), 5.0 / 240 + 1e-6);
    }
  }
  EXPECT_GT(largest, 0.0);
}

class SoakRolloverModels : public ::testing::TestWithParam<const char*> {};

TEST_P(SoakRolloverModels, FiftySequencesRollNoCar) {
  CommonOptions options;
  options.model = GetParam();
  const std::optional<ModelAndCar> selected = loadModelAndCarOrReport(options);
  ASSERT_TRUE(selected);
  std::vector<Track> tracks;
  for (const std::string& name : shippedTracks()) tracks.push_back(loadSelectedTrack(name).value());
  const Json j = runSoakRollover(50, 16, shippedTracks(), tracks, selected->car, selected->model);
  EXPECT_EQ(j["sequences"], 50);
  EXPECT_EQ(j["rollovers"], 0) << j["rolled_sequences"].dump();
  EXPECT_EQ(j["nan_resets"], 0);
}

// `--only K` runs the full soak's sequence K (the same start and keys, since every sequence's
// draws are still made), and `--trace` gets a header and one line a tick with every column.
TEST(SoakRollover, OnlyRunsTheFullSoaksSequenceAndTracesItsTicks) {
  CommonOptions options;
  options.model = "classic";
  const std::optional<ModelAndCar> selected = loadModelAndCarOrReport(options);
  ASSERT_TRUE(selected);
  std::vector<Track> tracks;
  for (const std::string& name : shippedTracks()) tracks.push_back(loadSelectedTrack(name).value());
  const Json all = runSoakRollover(6, 16, shippedTracks(), tracks, selected->car, selected->model);
  const int worst = all["worst_lift"]["sequence"];
  ASSERT_GT(all["max_wheel_lift_mm"].get<double>(), 0.0) << "the case needs a sequence that lifts a wheel";
  std::ostringstream trace;
  const Json one = runSoakRollover(6, 16, shippedTracks(), tracks, selected->car, selected->model, worst, &trace);
  EXPECT_EQ(one["only"], worst);
  EXPECT_EQ(one["worst_lift"], all["worst_lift"]);
  EXPECT_EQ(one["max_wheel_lift_mm"], all["max_wheel_lift_mm"]);
  std::istringstream lines(trace.str());
  std::string line;
  ASSERT_TRUE(std::getline(lines, line));
  const auto columns = std::count(line.begin(), line.end(), ',');
  EXPECT_EQ(line.rfind("tick,", 0), 0u);
  int ticks = 0;
  while (std::getline(lines, line)) {
    EXPECT_EQ(std::count(line.begin(), line.end(), ','), columns) << line;
    EXPECT_EQ(line.rfind(std::to_string(ticks) + ",", 0), 0u) << line;
    ++ticks;
  }
  EXPECT_EQ(ticks, 5 * 240);  // 3 s of keys and 2 s straight at 240 Hz.
}

INSTANTIATE_TEST_SUITE_P(BothModels, SoakRolloverModels, ::testing::Values("sim", "classic"));

}  // namespace
}  // namespace redline
