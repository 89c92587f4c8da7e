#include "assets/track_import/torcs_track_xml.h"

#include <gtest/gtest.h>

#include <numbers>

#include "assets/track_import/torcs_units.h"

namespace redline {
namespace {

const std::string kDir = std::string(REDLINE_TEST_DATA_DIR) + "/torcs/";
constexpr double kDeg = std::numbers::pi / 180;

TEST(TorcsUnits, ConvertsAsTorcsDoes) {
  EXPECT_DOUBLE_EQ(*torcsToSi(100, "ft", TorcsQuantity::Length), 30.4801);  // TORCS's foot.
  EXPECT_DOUBLE_EQ(*torcsToSi(2, "km", TorcsQuantity::Length), 2000);
  EXPECT_DOUBLE_EQ(*torcsToSi(7, "", TorcsQuantity::Length), 7);
  EXPECT_DOUBLE_EQ(*torcsToSi(90, "deg", TorcsQuantity::Angle), std::numbers::pi / 2);
  EXPECT_DOUBLE_EQ(*torcsToSi(1.5, "rad", TorcsQuantity::Angle), 1.5);
  EXPECT_DOUBLE_EQ(*torcsToSi(4, "%", TorcsQuantity::Angle), 0.04);
  EXPECT_DOUBLE_EQ(*torcsToSi(5, "%", TorcsQuantity::Fraction), 0.05);
  EXPECT_FALSE(torcsToSi(90, "m", TorcsQuantity::Angle));
  EXPECT_FALSE(torcsToSi(90, "deg", TorcsQuantity::Length));
  EXPECT_FALSE(torcsToSi(3, "m", TorcsQuantity::Count));
}

TEST(TorcsTrackXml, ReadsTheRectangleThroughItsDoctypeAndEntities) {
  const Result<TorcsTrackXml> t = loadTorcsTrackXml(kDir + "rectangle.xml");
  ASSERT_TRUE(t.ok()) << t.error().message();
  const TorcsTrackXml& track = t.value();
  EXPECT_EQ(track.name, "Test Rectangle");
  EXPECT_DOUBLE_EQ(track.width_m, 10);
  EXPECT_EQ(track.segments_key, "Main Track/Track Segments");
  ASSERT_EQ(track.segments.size(), 8u);
  const TorcsSegmentXml& s1 = track.segments[0];
  EXPECT_EQ(s1.name, "s1");
  EXPECT_EQ(s1.type, TorcsSegmentType::Straight);
  EXPECT_DOUBLE_EQ(s1.lg_m->si, 100);
  EXPECT_DOUBLE_EQ(s1.grade->si, 0.05);
  EXPECT_FALSE(s1.radius_m);
  const TorcsSegmentXml& t1 = track.segments[1];
  EXPECT_EQ(t1.type, TorcsSegmentType::Right);
  EXPECT_DOUBLE_EQ(t1.radius_m->si, 50);
  EXPECT_FALSE(t1.end_radius_m);
  EXPECT_DOUBLE_EQ(t1.arc_rad->si, 90 * kDeg);
  EXPECT_DOUBLE_EQ(t1.banking_end_rad->si, 6 * kDeg);
  EXPECT_FALSE(t1.banking_start_rad);
  EXPECT_EQ(t1.key, "Main Track/Track Segments/t1");
  EXPECT_GT(t1.radius_m->line, t1.line);  // Lines are the file's.
  EXPECT_DOUBLE_EQ(track.segments[4].z_end_m->si, 0);
}

TEST(TorcsTrackXml, ReadsFeet) {
  const Result<TorcsTrackXml> t = loadTorcsTrackXml(kDir + "rectangle_ft.xml");
  ASSERT_TRUE(t.ok()) << t.error().message();
  EXPECT_DOUBLE_EQ(t.value().width_m, 30 * 0.304801);
  EXPECT_DOUBLE_EQ(t.value().segments[0].lg_m->si, 30.4801);
  EXPECT_DOUBLE_EQ(t.value().segments[1].radius_m->si, 50 * 0.304801);
  EXPECT_EQ(t.value().name, "rectangle_ft");  // No Header: the file's stem.
}

TEST(TorcsTrackXml, ReadsVersionThreesSegmentList) {
  const char* xml = R"(<params><section name="Main Track"><attnum name="width" val="20"/>
    <section name="segments"><section name="a"><attstr name="type" val="str"/><attnum name="lg" val="5"/>
    </section></section></section></params>)";
  const Result<TorcsTrackXml> t = parseTorcsTrackXml(xml, "v3.xml");
  ASSERT_TRUE(t.ok()) << t.error().message();
  EXPECT_EQ(t.value().segments_key, "Main Track/segments");
  EXPECT_DOUBLE_EQ(t.value().segments[0].lg_m->si, 5);
}

struct BadFile {
  const char* file;
  int line;
  const char* key;
  const char* expected;  ///< A part of what the message says was expected.
};

class TorcsBadFiles : public ::testing::TestWithParam<BadFile> {};

TEST_P(TorcsBadFiles, NameFileLineAndField) {
  const BadFile& bad = GetParam();
  const Result<TorcsTrackXml> t = loadTorcsTrackXml(kDir + bad.file);
  ASSERT_FALSE(t.ok());
  const Error& e = t.error();
  EXPECT_EQ(e.file, kDir + bad.file);
  EXPECT_EQ(e.line, bad.line) << e.message();
  EXPECT_EQ(e.key, bad.key) << e.message();
  EXPECT_NE(e.expected.find(bad.expected), std::string::npos) << e.message();
  EXPECT_EQ(e.message().find('\n'), std::string::npos);
}

INSTANTIATE_TEST_SUITE_P(
    Files, TorcsBadFiles,
    ::testing::Values(
        BadFile{"bad_missing_type.xml", 8, "Main Track/Track Segments/s2/type", "a segment type"},
        BadFile{"bad_negative_radius.xml", 10, "Main Track/Track Segments/t1/radius", "a radius in (0, 100000] m"},
        BadFile{"bad_unknown_type.xml", 9, "Main Track/Track Segments/s2/type", "str, lft or rgt"},
        BadFile{"bad_arc_unit.xml", 10, "Main Track/Track Segments/t1/arc", "a unit of angle"},
        BadFile{"bad_length_text.xml", 9, "Main Track/Track Segments/s1/lg", "a number"},
        BadFile{"bad_malformed.xml", 12, "", "well-formed XML"}));

TEST(TorcsTrackXml, RefusesWhatIsNotATorcsTrack) {
  EXPECT_EQ(parseTorcsTrackXml("<track/>", "x.xml").error().expected, "a TORCS parameter file (<params> at the top)");
  const Result<TorcsTrackXml> no_main = parseTorcsTrackXml("<params>\n<section name=\"Header\"/></params>", "x.xml");
  EXPECT_EQ(no_main.error().key, "Main Track");
  const Result<TorcsTrackXml> no_list =
      parseTorcsTrackXml("<params><section name=\"Main Track\"/></params>", "x.xml");
  EXPECT_EQ(no_list.error().key, "Main Track/Track Segments");
  const Result<TorcsTrackXml> empty = parseTorcsTrackXml(
      "<params><section name=\"Main Track\"><section name=\"Track Segments\"/></section></params>", "x.xml");
  EXPECT_EQ(empty.error().expected, "at least one segment");
  const Result<TorcsTrackXml> missing = loadTorcsTrackXml(kDir + "no_such_track.xml");
  EXPECT_FALSE(missing.ok());
}

TEST(TorcsTrackXml, RefusesARoadAsWideAsASpecRefuses) {
  const char* xml = R"(<params><section name="Main Track"><attnum name="width" unit="m" val="100"/>
    <section name="Track Segments"><section name="a"><attstr name="type" val="str"/>
    <attnum name="lg" val="100"/></section></section></section></params>)";
  const Result<TorcsTrackXml> t = parseTorcsTrackXml(xml, "x.xml");
  ASSERT_FALSE(t.ok());
  EXPECT_EQ(t.error().key, "Main Track/width");
  EXPECT_EQ(t.error().expected, "a width in (0, 100) m");
  EXPECT_EQ(t.error().got, "100 m");
}

TEST(TorcsTrackXml, RefusesAStringWhereANumberGoes) {
  const char* xml = R"(<params><section name="Main Track">
    <section name="Track Segments"><section name="a"><attstr name="type" val="str"/>
    <attstr name="lg" val="100"/></section></section></section></params>)";
  const Result<TorcsTrackXml> t = parseTorcsTrackXml(xml, "x.xml");
  ASSERT_FALSE(t.ok());
  EXPECT_EQ(t.error().key, "Main Track/Track Segments/a/lg");
  EXPECT_EQ(t.error().line, 3);
}

}  // namespace
}  // namespace redline
