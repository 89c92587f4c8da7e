// `redline track import` through the binary: a TUMFTM circuit imported, then its spec read by
// `track info` and driven a lap; bad files and a second import exit 2 with one line.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <iterator>
#include <fstream>
#include <nlohmann/json.hpp>

#include "app/run_redline.h"

namespace redline {
namespace {

namespace fs = std::filesystem;

fs::path scratch() { return test::scratch("track_import_cli_test"); }

test::CommandRun redline(const std::string& args) { return test::runRedline(scratch(), args); }

const std::string kBrandsHatch = (fs::path(REDLINE_DATA_DIR) / "tracks" / "tumftm" / "BrandsHatch.csv").string();

}  // namespace

TEST(TrackImportCli, AnImportedCircuitIsATrackThatDrivesAndCountsALap) {
  const fs::path out = scratch() / "imported";
  const test::CommandRun r = redline("track import " + kBrandsHatch + " --out " + out.string() + " --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["format"], "tumftm");
  EXPECT_EQ(j["name"], "BrandsHatch");
  const std::string spec = (out / "BrandsHatch.toml").string();
  EXPECT_EQ(j["spec"], spec);
  EXPECT_LT(j["min_width_m"].get<double>(), j["max_width_m"].get<double>());
  EXPECT_EQ(j["bridges"], 0);

  const test::CommandRun info = redline("track info " + spec + " --json");
  ASSERT_EQ(info.code, 0) << info.err;
  EXPECT_EQ(nlohmann::json::parse(info.out)["centerline_points"], 1000);

  const test::CommandRun drive = redline("drive --track " + spec + " --laps 1 --json");
  ASSERT_EQ(drive.code, 0) << drive.err;
  const auto d = nlohmann::json::parse(drive.out);
  EXPECT_EQ(d["laps"].size(), 1u);
  EXPECT_TRUE(d["finished"].get<bool>());
  EXPECT_EQ(d["wall_hits"], 0);
}

// A centreline without z that crosses itself (as Suzuka's does in the database) is imported with
// its later pass on a bridge, and laps (issue 18, item 3).
TEST(TrackImportCli, ACrossingWithoutElevationsImportsOnABridgeAndLaps) {
  const fs::path out = scratch() / "crossing";
  const std::string csv = (fs::path(REDLINE_TEST_DATA_DIR) / "tracks" / "crossing_2d.csv").string();
  const test::CommandRun r = redline("track import " + csv + " --out " + out.string() + " --force --json");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["bridges"], 1);
  const test::CommandRun drive = redline("drive --track " + (out / "crossing_2d.toml").string() + " --laps 1 --json");
  ASSERT_EQ(drive.code, 0) << drive.err;
  const auto d = nlohmann::json::parse(drive.out);
  EXPECT_EQ(d["laps"].size(), 1u);
  EXPECT_EQ(d["wall_hits"], 0);
  EXPECT_EQ(d["wrong_way_events"], 0);
}

TEST(TrackImportCli, ASecondImportNeedsForce) {
  const fs::path out = scratch() / "twice";
  ASSERT_EQ(redline("track import " + kBrandsHatch + " --out " + out.string()).code, 0);
  const test::CommandRun again = redline("track import " + kBrandsHatch + " --out " + out.string());
  EXPECT_EQ(again.code, 2);
  EXPECT_EQ(test::lines(again.err), 1) << again.err;
  EXPECT_NE(again.err.find("--force"), std::string::npos) << again.err;
  EXPECT_EQ(redline("track import " + kBrandsHatch + " --out " + out.string() + " --force").code, 0);
}

TEST(TrackImportCli, ABadFileIsExitTwoNamingFileLineAndColumn) {
  const fs::path bad = scratch() / "bad.csv";
  std::ofstream(bad) << "# x_m,y_m,w_tr_right_m,w_tr_left_m\r\n0,0,5,5\r\n1,0,5,inf\r\n";
  const test::CommandRun r = redline("track import " + bad.string() + " --out " + (scratch() / "bad_out").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(test::lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find(bad.string() + ":3"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("w_tr_left_m"), std::string::npos) << r.err;
}

TEST(TrackImportCli, AnUnknownKindOfFileIsExitTwoSayingWhatIsAccepted) {
  const fs::path other = scratch() / "track.gpx";
  std::ofstream(other) << "<gpx/>\n";
  const test::CommandRun r = redline("track import " + other.string() + " --out " + (scratch() / "x").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(test::lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find(".csv"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(".xml"), std::string::npos) << r.err;
}

// A TORCS track (tests/data/torcs/rectangle.xml: four 100 m straights, four 90-degree bends of
// 50 m radius, 10 m wide, 5 % grade on the first straight) imported, then driven a lap.
TEST(TrackImportCli, ATorcsTrackImportsAndDrivesALap) {
  const fs::path out = scratch() / "torcs";
  const std::string xml = std::string(REDLINE_TEST_DATA_DIR) + "/torcs/rectangle.xml";
  const test::CommandRun r = redline("track import " + xml + " --out " + out.string() + " --name rect --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["format"], "torcs");
  EXPECT_EQ(j["name"], "rect");
  // 4 × 100 m + 2π × 50 m, as TORCS builds it; the built centerline is the spline through it.
  EXPECT_NEAR(j["torcs_length_m"].get<double>(), 400 + 2 * M_PI * 50, 0.1);
  EXPECT_NEAR(j["length_m"].get<double>(), 400 + 2 * M_PI * 50, 5.0);
  EXPECT_NEAR(j["min_width_m"].get<double>(), 10.0, 0.1);
  const std::string spec = (out / "rect.toml").string();
  const test::CommandRun drive = redline("drive --track " + spec + " --laps 1 --json");
  ASSERT_EQ(drive.code, 0) << drive.err;
  const auto d = nlohmann::json::parse(drive.out);
  EXPECT_EQ(d["laps"].size(), 1u);
  // Again without --force: refused, the files kept.
  const test::CommandRun again = redline("track import " + xml + " --out " + out.string() + " --name rect");
  EXPECT_EQ(again.code, 2);
  EXPECT_TRUE(fs::exists(spec));
}

// A TORCS file that converts but does not build (the rectangle 99 m wide: each bend's radius of
// 50 m is inside the road) over an earlier import with --force: the earlier files stay as they
// were, and nothing else is left in DIR.
TEST(TrackImportCli, ATorcsTrackThatDoesNotBuildLeavesTheEarlierImportAsItWas) {
  const fs::path out = scratch() / "torcs_keep";
  const std::string good = std::string(REDLINE_TEST_DATA_DIR) + "/torcs/rectangle.xml";
  ASSERT_EQ(redline("track import " + good + " --out " + out.string() + " --name rect").code, 0);
  const auto read = [](const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  const std::string spec_before = read(out / "rect.toml"), csv_before = read(out / "rect.csv");
  std::string wide = read(good);
  const std::string width = "name=\"width\" unit=\"m\" val=\"10.0\"";
  ASSERT_NE(wide.find(width), std::string::npos);
  wide.replace(wide.find(width), width.size(), "name=\"width\" unit=\"m\" val=\"99.0\"");
  const fs::path bad = scratch() / "wide.xml";
  std::ofstream(bad, std::ios::binary) << wide;
  const test::CommandRun r = redline("track import " + bad.string() + " --out " + out.string() + " --name rect --force");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_EQ(test::lines(r.err), 1) << r.err;
  EXPECT_EQ(read(out / "rect.toml"), spec_before);
  EXPECT_EQ(read(out / "rect.csv"), csv_before);
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(out)) ++entries;
  EXPECT_EQ(entries, 2);
}

TEST(TrackImportCli, ABadTorcsFileIsExitTwoInOneLineAndWritesNothing) {
  const fs::path out = scratch() / "torcs_bad";
  const std::string xml = std::string(REDLINE_TEST_DATA_DIR) + "/torcs/bad_negative_radius.xml";
  const test::CommandRun r = redline("track import " + xml + " --out " + out.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(test::lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("bad_negative_radius.xml"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out / "bad_negative_radius.toml"));
}

}  // namespace redline
