// The ghost file: round trip, and every kind of bad file refused with its name and what was
// expected, never a crash.

#include "assets/records/ghost_file.h"
#include "scratch_dir.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>

namespace redline {
namespace {

Ghost sampleGhost() {
  Ghost g;
  g.track = "Greeble City";
  g.track_hash = 0x0123456789abcdefULL;
  g.driver = "Zoë";
  g.car = "audi_r8";
  g.model = "sim";
  g.date = "2026-12-13T08:00:00Z";
  g.lap.lap_s = 61.25;
  for (int k = 0; k < 50; ++k) {
    LapTraceSample s;
    s.t_s = k / 60.0;
    s.distance_m = 0.5 * k;
    s.position = {100.0 + k, -200.5 + 0.25 * k, 3.0};
    const double half = 0.01 * k;
    s.orientation = {0, 0, std::sin(half), std::cos(half)};
    s.speed_kmh = 100 + k;
    s.rpm = 5000 + 10 * k;
    s.throttle = 0.5;
    s.brake = k % 2;
    s.lat_g = -0.75;
    s.long_g = 0.125;
    s.slip_angle_deg = 2.5;
    s.slip_ratio = 0.0625;
    g.lap.samples.push_back(s);
  }
  return g;
}

std::filesystem::path scratchDir() { return test::scratchDir("ghost"); }

TEST(GhostFile, RoundTripsThroughTheFile) {
  const Ghost g = sampleGhost();
  const std::filesystem::path path = ghostPathFor(scratchDir() / "ghosts", g.track);
  EXPECT_EQ(path.filename(), "greeble_city.rlg");
  ASSERT_TRUE(writeGhostFile(path, g));  // Makes the ghosts folder.
  const Result<Ghost> back = readGhostFile(path);
  ASSERT_TRUE(back) << back.error().message();
  const Ghost& b = back.value();
  EXPECT_EQ(b.track, g.track);
  EXPECT_EQ(b.track_hash, g.track_hash);
  EXPECT_EQ(b.driver, g.driver);
  EXPECT_EQ(b.car, g.car);
  EXPECT_EQ(b.model, g.model);
  EXPECT_EQ(b.date, g.date);
  EXPECT_EQ(b.lap.lap_s, g.lap.lap_s);
  ASSERT_EQ(b.lap.samples.size(), g.lap.samples.size());
  for (std::size_t i = 0; i < g.lap.samples.size(); ++i) {
    const LapTraceSample& x = g.lap.samples[i];
    const LapTraceSample& y = b.lap.samples[i];
    // The samples travel as 32-bit floats: exact for these values, to float precision otherwise.
    EXPECT_FLOAT_EQ(static_cast<float>(y.t_s), static_cast<float>(x.t_s));
    EXPECT_EQ(y.distance_m, x.distance_m);
    EXPECT_EQ(y.position.x, x.position.x);
    EXPECT_EQ(y.position.y, x.position.y);
    EXPECT_FLOAT_EQ(static_cast<float>(y.orientation[2]), static_cast<float>(x.orientation[2]));
    EXPECT_EQ(y.speed_kmh, x.speed_kmh);
    EXPECT_EQ(y.rpm, x.rpm);
    EXPECT_EQ(y.brake, x.brake);
    EXPECT_EQ(y.lat_g, x.lat_g);
    EXPECT_EQ(y.slip_ratio, x.slip_ratio);
  }
}

TEST(GhostFile, WritingReplacesTheOldFileWhole) {
  const std::filesystem::path path = scratchDir() / "replace.rlg";
  Ghost g = sampleGhost();
  ASSERT_TRUE(writeGhostFile(path, g));
  g.lap.lap_s = 59.5;
  g.lap.samples.resize(10);
  ASSERT_TRUE(writeGhostFile(path, g));
  const Result<Ghost> back = readGhostFile(path);
  ASSERT_TRUE(back);
  EXPECT_EQ(back.value().lap.lap_s, 59.5);
  EXPECT_EQ(back.value().lap.samples.size(), 10u);
  for (const auto& e : std::filesystem::directory_iterator(path.parent_path())) {
    EXPECT_EQ(e.path().string().find(".tmp"), std::string::npos) << "left behind: " << e.path();
  }
}

/// The decoder's error for `bytes`, which must be one.
Error refusal(const std::string& bytes) {
  const Result<Ghost> r = decodeGhost(bytes, "ghosts/x.rlg");
  EXPECT_FALSE(r) << "accepted a bad ghost";
  return r ? Error{} : r.error();
}

TEST(GhostFile, RefusesWhatIsNotAGhost) {
  const Error e = refusal("RLREPLAY\x01\0\0\0");
  EXPECT_EQ(e.file, "ghosts/x.rlg");
  EXPECT_EQ(e.key, "magic");
  EXPECT_NE(e.expected.find("ghost"), std::string::npos);
  EXPECT_EQ(refusal("").key, "magic");
}

TEST(GhostFile, RefusesANewerFormat) {
  std::string bytes = encodeGhost(sampleGhost());
  bytes[8] = 2;
  const Error e = refusal(bytes);
  EXPECT_EQ(e.key, "format_version");
  EXPECT_NE(e.expected.find("newer"), std::string::npos);
}

TEST(GhostFile, RefusesEveryTruncation) {
  const std::string bytes = encodeGhost(sampleGhost());
  for (std::size_t n = 0; n < bytes.size(); n += 7) {
    const Result<Ghost> r = decodeGhost(bytes.substr(0, n), "x.rlg");
    EXPECT_FALSE(r) << "accepted the first " << n << " bytes";
  }
  EXPECT_FALSE(decodeGhost(bytes + "x", "x.rlg"));  // Trailing bytes: not what was written.
}

/// The byte offset of sample `i`'s float `f` in an encoded ghost.
std::size_t sampleOffset(const std::string& bytes, std::size_t samples, std::size_t i, std::size_t f) {
  return bytes.size() - samples * 17 * 4 + (i * 17 + f) * 4;
}

TEST(GhostFile, RefusesNonFiniteAndDisorderedSamples) {
  const Ghost g = sampleGhost();
  const std::string good = encodeGhost(g);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::string bytes = good;
  std::memcpy(&bytes[sampleOffset(bytes, g.lap.samples.size(), 7, 2)], &nan, 4);
  Error e = refusal(bytes);
  EXPECT_EQ(e.key, "samples[7]");
  EXPECT_EQ(e.expected, "finite numbers");

  bytes = good;
  const float early = -1.0f;
  std::memcpy(&bytes[sampleOffset(bytes, g.lap.samples.size(), 9, 0)], &early, 4);
  EXPECT_EQ(refusal(bytes).key, "samples[9].t_s");

  bytes = good;
  const float big = 3.0f;
  std::memcpy(&bytes[sampleOffset(bytes, g.lap.samples.size(), 4, 8)], &big, 4);
  EXPECT_EQ(refusal(bytes).key, "samples[4].orientation");
}

TEST(GhostFile, RefusesADamagedCountOrLapTime) {
  Ghost g = sampleGhost();
  g.lap.lap_s = 0;
  EXPECT_EQ(refusal(encodeGhost(g)).key, "lap_s");
  g = sampleGhost();
  std::string bytes = encodeGhost(g);
  const std::size_t count_at = bytes.size() - g.lap.samples.size() * 17 * 4 - 4;
  bytes[count_at + 3] = '\x7f';  // A count of two billion samples: refused before allocating.
  EXPECT_EQ(refusal(bytes).key, "samples");
}

TEST(GhostFile, AMissingFileIsAnErrorNamingIt) {
  const Result<Ghost> r = readGhostFile(scratchDir() / "none.rlg");
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message().find("none.rlg"), std::string::npos);
}

}  // namespace
}  // namespace redline
