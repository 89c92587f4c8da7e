// `redline track laptime`, run as a user runs it: the JSON keys of the lap-time simulation and
// its exit codes.

#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "app/run_redline.h"

namespace redline {
namespace {

using test::CommandRun;

CommandRun redline(const std::string& args) {
  return test::runRedline(test::scratch("track_laptime_command_test"), args);
}

TEST(TrackLaptimeCli, GreebleCityGivesTheLapTimeKeys) {
  const CommandRun r = redline("track laptime greeble_city --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key : {"lap_time_s", "line", "max_speed_kmh", "min_speed_kmh"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["line"], "racing");
  EXPECT_NEAR(j["edge_margin_m"].get<double>(), 1.904 / 2, 0.001);  // Half the R8's body width.
  EXPECT_GT(j["lap_time_s"].get<double>(), 0);
  EXPECT_GT(j["max_speed_kmh"].get<double>(), j["min_speed_kmh"].get<double>());
  // A lap is its length over its mean speed.
  EXPECT_NEAR(j["mean_speed_kmh"].get<double>() / 3.6 * j["lap_time_s"].get<double>(),
              j["length_m"].get<double>(), 0.01 * j["length_m"].get<double>());
}

TEST(TrackLaptimeCli, TheCentreLineIsNoFasterThanTheRacingLine) {
  const CommandRun racing = redline("track laptime greeble_city --line racing --json");
  const CommandRun centre = redline("track laptime greeble_city --line centre --json");
  ASSERT_EQ(racing.code, 0) << racing.err;
  ASSERT_EQ(centre.code, 0) << centre.err;
  const auto r = nlohmann::json::parse(racing.out), c = nlohmann::json::parse(centre.out);
  EXPECT_EQ(c["line"], "centre");
  EXPECT_LT(r["lap_time_s"].get<double>(), c["lap_time_s"].get<double>());
}

TEST(TrackLaptimeCli, TheTraceHasARowPerPointEndingAtTheLapTime) {
  const std::filesystem::path csv = test::scratch("track_laptime_command_test") / "trace.csv";
  const CommandRun r = redline("track laptime greeble_city --trace " + csv.string() + " --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string text = test::slurp(csv);
  EXPECT_EQ(text.rfind("distance_m,time_s,speed_kmh,gear,rpm,lat_g,long_g,curvature_1pm,limit\n", 0), 0u);
  EXPECT_EQ(test::lines(text), 1001);  // Header and the centerline's 1000 points.
  const std::string last = text.substr(text.rfind('\n', text.size() - 2) + 1);
  const double last_time_s = std::stod(last.substr(last.find(',') + 1));
  const double lap_s = nlohmann::json::parse(r.out)["lap_time_s"].get<double>();
  EXPECT_GT(last_time_s, 0.98 * lap_s);
  EXPECT_LT(last_time_s, lap_s);
  EXPECT_EQ(redline("track laptime greeble_city --trace /nonexistent/dir/t.csv").code, 2);
}

TEST(TrackLaptimeCli, BadInputIsExitTwoWithOneLine) {
  const CommandRun unknown = redline("track laptime nosuchtrack --json");
  EXPECT_EQ(unknown.code, 2);
  EXPECT_EQ(test::lines(unknown.err), 1) << unknown.err;
  EXPECT_NE(unknown.err.find("--track"), std::string::npos) << unknown.err;
  const CommandRun line = redline("track laptime greeble_city --line diagonal --json");
  EXPECT_EQ(line.code, 2);
  EXPECT_NE(line.err.find("--line"), std::string::npos) << line.err;
  const CommandRun margin = redline("track laptime greeble_city --edge-margin-m -1 --json");
  EXPECT_EQ(margin.code, 2);
  EXPECT_NE(margin.err.find("--edge-margin-m"), std::string::npos) << margin.err;
  EXPECT_EQ(redline("track laptime greeble_city --model hovercraft --json").code, 2);
  EXPECT_EQ(redline("track laptime greeble_city --car nosuchcar --json").code, 2);
}

}  // namespace
}  // namespace redline
