#include "assets/track_import/torcs_import.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

#include "assets/track_import/polyline_crossings.h"
#include "assets/track_import/tumftm_test_csv.h"
#include "sim/track/centerline.h"

namespace redline {
namespace {

constexpr double kPi = std::numbers::pi;
const std::string kDir = std::string(REDLINE_TEST_DATA_DIR) + "/torcs/";

std::filesystem::path freshDir(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("redline_torcs_" + name + "_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
  std::filesystem::remove_all(dir);
  return dir;
}

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(TorcsImport, WritesTheRectanglesCsvAndSpec) {
  const std::filesystem::path out = freshDir("rect") / "made" / "here";  // Made if missing.
  const Result<ImportedTrackFiles> files = importTorcsTrack(kDir + "rectangle.xml", out, "rect");
  ASSERT_TRUE(files.ok()) << files.error().message();
  EXPECT_EQ(files.value().centerline, out / "rect.csv");
  EXPECT_EQ(files.value().spec, out / "rect.toml");
  const TorcsImportReport& r = files.value().report;
  EXPECT_EQ(r.track_name, "Test Rectangle");
  EXPECT_EQ(r.segments, 8);
  EXPECT_NEAR(r.length_m, 400 + 100 * kPi, 1e-9);
  EXPECT_EQ(r.points, static_cast<int>(std::ceil((400 + 100 * kPi) / 2)));
  EXPECT_LE(r.spacing_m, 2.0);
  EXPECT_LT(r.closure.gap_m, 1e-9);
  EXPECT_NEAR(r.elevation_range_m, 5 + 0.05 * 25 * kPi, 1e-9);
  EXPECT_NEAR(r.max_abs_banking_deg, 6, 1e-9);

  const test::TumftmCsv csv = test::readTumftmCsv(files.value().centerline);
  EXPECT_EQ(csv.header, "# x_m,y_m,w_tr_right_m,w_tr_left_m,z_m,banking_deg");
  EXPECT_EQ(csv.bad_line, 0);
  ASSERT_EQ(static_cast<int>(csv.rows.size()), r.points);
  double x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9, z0 = 1e9;
  for (const TumftmCsvRow& row : csv.rows) {
    EXPECT_DOUBLE_EQ(row.w_right_m, 5);
    EXPECT_DOUBLE_EQ(row.w_left_m, 5);
    x0 = std::min(x0, row.x_m), x1 = std::max(x1, row.x_m);
    y0 = std::min(y0, row.y_m), y1 = std::max(y1, row.y_m);
    z0 = std::min(z0, row.z_m);
  }
  // Placed: the 200 m square centred on the origin (to the points' spacing), the lowest at 0.
  EXPECT_NEAR(x0, -100, 0.01);
  EXPECT_NEAR(x1, 100, 0.01);
  EXPECT_NEAR(y0, -100, 0.01);
  EXPECT_NEAR(y1, 100, 0.01);
  EXPECT_DOUBLE_EQ(z0, 0);
  // The start line is the first point: on the first straight, heading +x, 50 m from its middle.
  EXPECT_NEAR(csv.rows[0].x_m, -50, 1e-3);
  EXPECT_NEAR(csv.rows[0].y_m, 100, 1e-3);
  EXPECT_NEAR(csv.rows[1].y_m, 100, 1e-3);
  EXPECT_GT(csv.rows[1].x_m, csv.rows[0].x_m);
  EXPECT_NEAR(csv.rows[25].z_m, 0.05 * 25 * r.spacing_m, 1e-3);  // 5 %.

  const std::string spec = slurp(files.value().spec);
  EXPECT_NE(spec.find("[track]\n"), std::string::npos);
  EXPECT_NE(spec.find("name = \"Test Rectangle\"\n"), std::string::npos) << spec;
  EXPECT_NE(spec.find("centerline_tumftm = \"rect.csv\"\n"), std::string::npos) << spec;
  EXPECT_NE(spec.find("road_width_m = 10.000"), std::string::npos) << spec;
  EXPECT_NE(spec.find("sectors = 3\n"), std::string::npos) << spec;
  std::filesystem::remove_all(out.parent_path().parent_path());
}

TEST(TorcsImport, TheRectanglesCsvIsACenterlineThatDoesNotCrossItself) {
  const std::filesystem::path out = freshDir("rect_line");
  const Result<ImportedTrackFiles> files = importTorcsTrack(kDir + "rectangle.xml", out, "rect");
  ASSERT_TRUE(files.ok()) << files.error().message();
  const test::TumftmCsv csv = test::readTumftmCsv(files.value().centerline);
  std::vector<Vec3> points;
  std::vector<double> banking;
  for (const TumftmCsvRow& row : csv.rows) {
    points.push_back({row.x_m, row.y_m, row.z_m});
    banking.push_back(row.banking_deg * kPi / 180);
  }
  const Centerline line(points, 5, banking);
  double max_k = 0;
  for (int i = 0; i < line.size(); ++i) max_k = std::max(max_k, std::fabs(line[i].curvature));
  EXPECT_NEAR(max_k, 1.0 / 50, 0.1 / 50);  // The turns' radius, 50 m.
  EXPECT_TRUE(test::polylineCrossings(points).empty());
  // And a figure of eight does cross: the rectangle's points with two sides swapped.
  std::vector<Vec3> eight = points;
  std::reverse(eight.begin() + static_cast<long>(eight.size() / 4), eight.begin() + static_cast<long>(3 * eight.size() / 4));
  EXPECT_FALSE(test::polylineCrossings(eight).empty());
  std::filesystem::remove_all(out);
}

TEST(TorcsImport, CsvRoundTripsTheConvertedPoints) {
  const Result<TorcsTrackXml> xml = loadTorcsTrackXml(kDir + "spiral.xml");
  ASSERT_TRUE(xml.ok());
  const Result<TorcsConvertedTrack> converted = convertTorcsTrack(xml.value());
  ASSERT_TRUE(converted.ok()) << converted.error().message();
  const std::filesystem::path out = freshDir("spiral");
  const Result<ImportedTrackFiles> files = importTorcsTrack(kDir + "spiral.xml", out, "spiral");
  ASSERT_TRUE(files.ok()) << files.error().message();
  const test::TumftmCsv csv = test::readTumftmCsv(files.value().centerline);
  const std::vector<TumftmCsvRow>& rows = converted.value().rows;
  ASSERT_EQ(csv.rows.size(), rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_NEAR(csv.rows[i].x_m, rows[i].x_m, 5e-4);
    EXPECT_NEAR(csv.rows[i].y_m, rows[i].y_m, 5e-4);
    EXPECT_NEAR(csv.rows[i].w_left_m, 4, 5e-4);
    EXPECT_NEAR(csv.rows[i].z_m, 0, 5e-4);
  }
  std::filesystem::remove_all(out);
}

TEST(TorcsImport, RefusesAnUnclosedTrackAndWritesNothing) {
  const std::filesystem::path out = freshDir("unclosed");
  const Result<ImportedTrackFiles> files = importTorcsTrack(kDir + "bad_unclosed.xml", out, "x");
  ASSERT_FALSE(files.ok());
  EXPECT_EQ(files.error().key, "Main Track/Track Segments");
  EXPECT_NE(files.error().message().find("bad_unclosed.xml:22:"), std::string::npos) << files.error().message();
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(TorcsImport, PassesOnTheReadersErrors) {
  const Result<ImportedTrackFiles> files = importTorcsTrack(kDir + "bad_negative_radius.xml", freshDir("neg"), "x");
  ASSERT_FALSE(files.ok());
  EXPECT_EQ(files.error().key, "Main Track/Track Segments/t1/radius");
}

std::string straights(int count, double lg_m, int steps) {
  std::string xml = "<params><section name=\"Main Track\"><section name=\"Track Segments\">\n";
  for (int i = 0; i < count; ++i) {
    xml += "<section name=\"s" + std::to_string(i) + "\"><attstr name=\"type\" val=\"str\"/><attnum name=\"lg\" val=\"" +
           std::to_string(lg_m) + "\"/><attnum name=\"profil steps\" val=\"" + std::to_string(steps) + "\"/></section>\n";
  }
  return xml + "</section></section></params>";
}

TEST(TorcsImport, RefusesALapTooShortOrOfTooManySteps) {
  const Result<TorcsTrackXml> short_lap = parseTorcsTrackXml(straights(1, 10, 1), "short.xml");
  ASSERT_TRUE(short_lap.ok()) << short_lap.error().message();
  const Result<TorcsConvertedTrack> a = convertTorcsTrack(short_lap.value());
  ASSERT_FALSE(a.ok());
  EXPECT_EQ(a.error().expected, "a lap 50 m to 100 km long");
  EXPECT_EQ(a.error().line, 1);
  const Result<TorcsTrackXml> stepped = parseTorcsTrackXml(straights(201, 1, 10000), "steps.xml");
  ASSERT_TRUE(stepped.ok()) << stepped.error().message();
  const Result<TorcsConvertedTrack> b = convertTorcsTrack(stepped.value());
  ASSERT_FALSE(b.ok());
  EXPECT_EQ(b.error().got, "2010000");
}

TEST(TorcsImport, RefusesANameThatIsNotAFileStem) {
  for (const std::string name : {"", "../up", "a/b", ".hidden", "sp ace"}) {
    const Result<ImportedTrackFiles> files = importTorcsTrack(kDir + "rectangle.xml", freshDir("name"), name);
    ASSERT_FALSE(files.ok()) << name;
    EXPECT_EQ(files.error().key, "name");
  }
}

}  // namespace
}  // namespace redline
