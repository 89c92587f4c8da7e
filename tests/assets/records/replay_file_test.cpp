#include "assets/records/replay_file.h"
#include "assets/records/content_hash.h"
#include "scratch_dir.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

namespace redline {
namespace {

Replay sampleReplay() {
  Replay r;
  r.track = "greeble_city";
  r.track_hash = 0x0123456789abcdefULL;
  r.car = "audi_r8";
  r.car_toml = "[car]\nname = \"x\"\n";
  r.model = "classic";
  r.laps = 3;
  r.cars = 2;
  r.tick_hz = 240;
  r.rolling_start = false;
  r.seed = 0xfedcba9876543210ULL;
  r.driven_by_person = {true, false};
  // Values a text format would round or lose: negative zero, a denormal, a quiet NaN with a
  // payload, the float just above 0.1, and every gear request and handbrake state.
  const float nan_payload = std::bit_cast<float>(0x7fc01234u);
  const float awkward[] = {0.0f, -0.0f, std::numeric_limits<float>::denorm_min(), nan_payload,
                           std::nextafter(0.1f, 1.0f), 1.0f, -1.0f, 0.333333343f};
  for (int tick = 0; tick < 40; ++tick) {
    for (int car = 0; car < r.cars; ++car) {
      DriverInput in;
      in.steer = awkward[(tick + car) % 8];
      in.throttle = tick < 20 ? 1.0f : awkward[tick % 8];  // Held, then changing every tick.
      in.brake = awkward[(tick / 5) % 8];
      in.clutch = car == 0 ? 0.0f : awkward[(tick * 3) % 8];
      in.handbrake = tick % 7 == 0;
      in.gear = static_cast<GearRequest>(tick % 6);
      r.inputs.push_back(in);
    }
  }
  r.state_hash = 0xa673ea34e3e6e7dbULL;
  r.lap_times_s = {{103.44166666666666, 102.9375}, {std::nextafter(104.0, 0.0)}};
  return r;
}

void expectSameBits(const DriverInput& a, const DriverInput& b) {
  EXPECT_EQ(std::bit_cast<std::uint32_t>(a.steer), std::bit_cast<std::uint32_t>(b.steer));
  EXPECT_EQ(std::bit_cast<std::uint32_t>(a.throttle), std::bit_cast<std::uint32_t>(b.throttle));
  EXPECT_EQ(std::bit_cast<std::uint32_t>(a.brake), std::bit_cast<std::uint32_t>(b.brake));
  EXPECT_EQ(std::bit_cast<std::uint32_t>(a.clutch), std::bit_cast<std::uint32_t>(b.clutch));
  EXPECT_EQ(a.handbrake, b.handbrake);
  EXPECT_EQ(a.gear, b.gear);
}

// The tick count follows the header: magic, version, four strings, the track hash, three
// 32-bit numbers, the rolling-start and ending bytes, a person byte per car and the seed
// (docs/design.md, "Replays").
std::size_t ticksOffset(const Replay& r) {
  const std::size_t strings = 4 * 4 + r.track.size() + r.car.size() + r.car_toml.size() + r.model.size();
  return sizeof kReplayMagic + 4 + strings + 8 + 3 * 4 + 1 + 1 + static_cast<std::size_t>(r.cars) + 8;
}

void putU32(std::string& bytes, std::size_t at, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) bytes[at + static_cast<std::size_t>(i)] = static_cast<char>(v >> (8 * i));
}

}  // namespace

TEST(ReplayFile, EveryFieldAndEveryInputBitRoundTrips) {
  const Replay r = sampleReplay();
  const Result<Replay> back = decodeReplay(encodeReplay(r), "mem.rlr");
  ASSERT_TRUE(back.ok()) << back.error().message();
  const Replay& b = back.value();
  EXPECT_EQ(b.track, r.track);
  EXPECT_EQ(b.track_hash, r.track_hash);
  EXPECT_EQ(b.car, r.car);
  EXPECT_EQ(b.car_toml, r.car_toml);
  EXPECT_EQ(b.model, r.model);
  EXPECT_EQ(b.laps, r.laps);
  EXPECT_EQ(b.cars, r.cars);
  EXPECT_EQ(b.tick_hz, r.tick_hz);
  EXPECT_EQ(b.rolling_start, r.rolling_start);
  EXPECT_EQ(b.seed, r.seed);
  EXPECT_EQ(b.driven_by_person, r.driven_by_person);
  EXPECT_EQ(b.state_hash, r.state_hash);
  ASSERT_EQ(b.lap_times_s.size(), r.lap_times_s.size());
  for (std::size_t i = 0; i < r.lap_times_s.size(); ++i) {
    ASSERT_EQ(b.lap_times_s[i].size(), r.lap_times_s[i].size());
    for (std::size_t k = 0; k < r.lap_times_s[i].size(); ++k) {
      EXPECT_EQ(std::bit_cast<std::uint64_t>(b.lap_times_s[i][k]),
                std::bit_cast<std::uint64_t>(r.lap_times_s[i][k]));
    }
  }
  ASSERT_EQ(b.inputs.size(), r.inputs.size());
  for (std::size_t k = 0; k < r.inputs.size(); ++k) expectSameBits(b.inputs[k], r.inputs[k]);
}

TEST(ReplayFile, HeldPedalsCostOneByteATick) {
  Replay r = sampleReplay();
  const std::size_t with_changes = encodeReplay(r).size();
  for (DriverInput& in : r.inputs) in = DriverInput{0.25f, 1.0f, 0.0f, 0.0f, false, GearRequest::None};
  const std::size_t held = encodeReplay(r).size();
  EXPECT_LT(held, with_changes);
  // One flags byte per car per tick, and the two floats that differ from the defaults once per
  // car, on its first tick.
  Replay empty = r;
  empty.inputs.clear();
  EXPECT_EQ(held - encodeReplay(empty).size(), r.inputs.size() + 2 * 2 * 4);
}

TEST(ReplayFile, EveryTruncationIsAnErrorThatSaysSo) {
  const std::string bytes = encodeReplay(sampleReplay());
  for (std::size_t n = 0; n < bytes.size(); ++n) {
    const Result<Replay> r = decodeReplay(std::string_view(bytes).substr(0, n), "cut.rlr");
    ASSERT_FALSE(r.ok()) << "a replay cut to " << n << " of " << bytes.size() << " bytes was accepted";
    EXPECT_EQ(r.error().file, "cut.rlr");
    if (n >= sizeof kReplayMagic + 4) {
      EXPECT_NE(r.error().got.find("truncated"), std::string::npos) << n << ": " << r.error().message();
    }
  }
}

TEST(ReplayFile, GarbageIsNotAReplay) {
  const Result<Replay> r = decodeReplay("this is a text file, not a replay\n", "notes.txt");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().key, "magic");
  EXPECT_NE(r.error().message().find("notes.txt"), std::string::npos);
  EXPECT_NE(r.error().message().find("RLREPLAY"), std::string::npos);
}

TEST(ReplayFile, ANewerFormatVersionIsRefusedByName) {
  std::string bytes = encodeReplay(sampleReplay());
  putU32(bytes, sizeof kReplayMagic, kReplayFormatVersion + 1);
  const Result<Replay> r = decodeReplay(bytes, "new.rlr");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().key, "format_version");
  EXPECT_EQ(r.error().got, std::to_string(kReplayFormatVersion + 1));
}

TEST(ReplayFile, AnyFlippedByteIsFound) {
  const std::string good = encodeReplay(sampleReplay());
  for (std::size_t at = 0; at < good.size(); ++at) {
    std::string bad = good;
    bad[at] = static_cast<char>(bad[at] ^ 0x10);
    EXPECT_FALSE(decodeReplay(bad, "flip.rlr").ok()) << "byte " << at << " flipped was not found";
  }
}

TEST(ReplayFile, ACountLargerThanTheFileIsRefusedBeforeAllocating) {
  const Replay r = sampleReplay();
  std::string bytes = encodeReplay(r);
  const std::size_t ticks_at = ticksOffset(r);
  ASSERT_EQ(static_cast<unsigned char>(bytes[ticks_at]), 40u);  // sampleReplay's 40 ticks.
  for (int i = 0; i < 8; ++i) bytes[ticks_at + static_cast<std::size_t>(i)] = static_cast<char>(0xff);
  const Result<Replay> back = decodeReplay(bytes, "huge.rlr");
  ASSERT_FALSE(back.ok());
  EXPECT_EQ(back.error().key, "inputs");
}

TEST(ReplayFile, WritesAtomicallyAndReadsBack) {
  const std::filesystem::path dir = test::scratchDir("replay");
  const std::filesystem::path file = dir / "run.rlr";
  std::ofstream(file) << "what was here before";
  ASSERT_TRUE(writeReplayFile(file, sampleReplay()).ok());
  const Result<Replay> back = readReplayFile(file);
  ASSERT_TRUE(back.ok()) << back.error().message();
  EXPECT_EQ(back.value().inputs.size(), sampleReplay().inputs.size());
  // Nothing but the file itself is left behind.
  int entries = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++entries;
  EXPECT_EQ(entries, 1);
  EXPECT_FALSE(readReplayFile(dir / "missing.rlr").ok());
  EXPECT_FALSE(writeReplayFile(dir / "no" / "such" / "dir.rlr", sampleReplay()).ok());
  std::filesystem::remove_all(dir);
}

}  // namespace redline

namespace redline {

TEST(ReplayFile, AVersion2FileReadsWithNobodyDrivenByAPerson) {
  // Format 2 had no person bytes: take them out, say version 2 and checksum it again.
  const Replay r = sampleReplay();
  std::string bytes = encodeReplay(r);
  const std::size_t persons_at = ticksOffset(r) - 8 - static_cast<std::size_t>(r.cars);
  bytes.erase(persons_at, static_cast<std::size_t>(r.cars));
  putU32(bytes, sizeof kReplayMagic, 2);
  const std::size_t checked = bytes.size() - 8;
  const std::uint64_t sum = contentHash(std::string_view(bytes).substr(0, checked));
  for (int i = 0; i < 8; ++i) bytes[checked + static_cast<std::size_t>(i)] = static_cast<char>(sum >> (8 * i));
  const Result<Replay> back = decodeReplay(bytes, "v2.rlr");
  ASSERT_TRUE(back.ok()) << back.error().message();
  EXPECT_TRUE(back.value().driven_by_person.empty());
  EXPECT_EQ(back.value().seed, r.seed);
  EXPECT_EQ(back.value().inputs.size(), r.inputs.size());
}

TEST(ReplayFile, APersonByteOtherThanZeroOrOneIsRefusedByName) {
  const Replay r = sampleReplay();
  std::string bytes = encodeReplay(r);
  bytes[ticksOffset(r) - 8 - 1] = 2;  // The second car's.
  const Result<Replay> back = decodeReplay(bytes, "person.rlr");
  ASSERT_FALSE(back.ok());
  EXPECT_EQ(back.error().key, "driven_by_person");
}

TEST(ReplayFile, AFileEndingInsideItsFormatVersionIsRefusedWithoutReadingPastIt) {
  // "RLREPLAY" and three bytes: the reader looked for format 2's ending byte by the version it
  // read from past the end of the bytes (the replay fuzzer's heap-buffer-overflow).
  const std::string bytes = std::string(kReplayMagic, sizeof kReplayMagic) + "tes";
  const Result<Replay> r = decodeReplay(bytes, "short.rlr");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().key, "format_version");
}

}  // namespace redline
