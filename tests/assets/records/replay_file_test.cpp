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
#include <utility>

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
  // Race control's rules, none at its defaults, some awkward for text (format 4).
  RaceControlSettings rules;
  rules.grid_s = 1.5;
  rules.lights = 4;
  rules.light_interval_s = 0.75;
  rules.min_hold_s = 0.1;
  rules.max_hold_s = std::nextafter(2.0, 3.0);
  rules.seed = 0x1122334455667788ULL;
  rules.ai_reaction_min_s = 0.19;
  rules.ai_reaction_max_s = 0.31;
  rules.jump_start_m = 0.25;
  rules.jump_start_penalty_s = 10;
  rules.blue_flag_gap_s = 1.1;
  rules.timing_point_spacing_m = 20;
  rules.retire_after_s = 0;
  rules.retire_progress_m = 7.5;
  rules.classified_share = 0.75;
  rules.cooldown_s = 5;
  r.race_control = rules;
  r.names = {"Zo\xc3\xab", ""};  // UTF-8, and an empty name.
  r.field_ai = ReplayAi{Difficulty::Amateur, 0.9};
  r.car_ai = {ReplayAi{}, ReplayAi{Difficulty::Novice, 0.8 - 0.015}};
  r.player = 1;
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

// The size of format 4's race and field: race control's rules (a byte, then 14 f64, an i32 and
// a u64), the player's car, the field's AI, and the per-car names and AI with their counts; and
// format 5's retire ticks with their count.
std::size_t raceBlockSize(const Replay& r) {
  std::size_t n = 1 + (r.race_control ? 14 * 8 + 4 + 8 : 0) + 4 + 9 + 4 + 4 + 9 * r.car_ai.size() + 4 + 8 * r.retire_tick.size();
  for (const std::string& name : r.names) n += 4 + name.size();
  return n;
}

// The input count follows the header: magic, version, four strings, the track hash, three
// 32-bit numbers, the rolling-start and ending bytes, a person byte per car, the race and the
// seed (docs/design.md, "Replays").
std::size_t ticksOffset(const Replay& r) {
  const std::size_t strings = 4 * 4 + r.track.size() + r.car.size() + r.car_toml.size() + r.model.size();
  return sizeof kReplayMagic + 4 + strings + 8 + 3 * 4 + 1 + 1 + static_cast<std::size_t>(r.cars) + raceBlockSize(r) + 8;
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
  ASSERT_TRUE(b.race_control);
  const RaceControlSettings& x = *b.race_control;
  const RaceControlSettings& y = *r.race_control;
  for (const auto& [got, want] : {std::pair{x.grid_s, y.grid_s}, {x.light_interval_s, y.light_interval_s},
                                  {x.min_hold_s, y.min_hold_s}, {x.max_hold_s, y.max_hold_s},
                                  {x.ai_reaction_min_s, y.ai_reaction_min_s}, {x.ai_reaction_max_s, y.ai_reaction_max_s},
                                  {x.jump_start_m, y.jump_start_m}, {x.jump_start_penalty_s, y.jump_start_penalty_s},
                                  {x.blue_flag_gap_s, y.blue_flag_gap_s}, {x.timing_point_spacing_m, y.timing_point_spacing_m},
                                  {x.retire_after_s, y.retire_after_s}, {x.retire_progress_m, y.retire_progress_m},
                                  {x.classified_share, y.classified_share}, {x.cooldown_s, y.cooldown_s}}) {
    EXPECT_EQ(std::bit_cast<std::uint64_t>(got), std::bit_cast<std::uint64_t>(want));
  }
  EXPECT_EQ(x.lights, y.lights);
  EXPECT_EQ(x.seed, y.seed);
  EXPECT_EQ(b.names, r.names);
  EXPECT_EQ(b.field_ai, r.field_ai);
  EXPECT_EQ(b.car_ai, r.car_ai);
  EXPECT_EQ(b.player, r.player);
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

// Format 5: the tick the game retired each car (a player who quit), none for a car it did not.
TEST(ReplayFile, TheGamesRetirementsRoundTripAndOneAfterTheInputsIsRefused) {
  Replay r = sampleReplay();
  r.retire_tick = {-1, 17};
  const Result<Replay> back = decodeReplay(encodeReplay(r), "retired.rlr");
  ASSERT_TRUE(back.ok()) << back.error().message();
  EXPECT_EQ(back.value().retire_tick, (std::vector<std::int64_t>{-1, 17}));
  r.retire_tick = {r.ticks(), -1};  // After the last tick: the game stopped as the player quit.
  ASSERT_TRUE(decodeReplay(encodeReplay(r), "retired.rlr").ok());
  r.retire_tick = {r.ticks() + 1, -1};
  const Result<Replay> late = decodeReplay(encodeReplay(r), "late.rlr");
  ASSERT_FALSE(late.ok());
  EXPECT_EQ(late.error().key, "retire_tick");
  EXPECT_NE(late.error().message().find("late.rlr"), std::string::npos);
  r.retire_tick = {3};  // Not one per car.
  const Result<Replay> short_list = decodeReplay(encodeReplay(r), "short.rlr");
  ASSERT_FALSE(short_list.ok());
  EXPECT_EQ(short_list.error().key, "retire_tick");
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
  ASSERT_EQ(static_cast<unsigned char>(bytes[ticks_at]), 80u);  // sampleReplay's 40 ticks of 2 cars.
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

// The bytes of `r` as format 3 wrote them (no race, the ticks counted), or format 2 (no person
// bytes either), checksummed again.
static std::string olderFormat(const Replay& r, std::uint32_t version) {
  std::string bytes = encodeReplay(r);
  const std::size_t count_at = ticksOffset(r);
  const std::uint64_t ticks = static_cast<std::uint64_t>(r.ticks());
  for (int i = 0; i < 8; ++i) bytes[count_at + static_cast<std::size_t>(i)] = static_cast<char>(ticks >> (8 * i));
  const std::size_t race_at = count_at - 8 - raceBlockSize(r);
  bytes.erase(race_at, raceBlockSize(r));
  if (version < 3) bytes.erase(race_at - static_cast<std::size_t>(r.cars), static_cast<std::size_t>(r.cars));
  putU32(bytes, sizeof kReplayMagic, version);
  const std::size_t checked = bytes.size() - 8;
  const std::uint64_t sum = contentHash(std::string_view(bytes).substr(0, checked));
  for (int i = 0; i < 8; ++i) bytes[checked + static_cast<std::size_t>(i)] = static_cast<char>(sum >> (8 * i));
  return bytes;
}

TEST(ReplayFile, AVersion2FileReadsWithNobodyDrivenByAPerson) {
  const Replay r = sampleReplay();
  const Result<Replay> back = decodeReplay(olderFormat(r, 2), "v2.rlr");
  ASSERT_TRUE(back.ok()) << back.error().message();
  EXPECT_TRUE(back.value().driven_by_person.empty());
  EXPECT_EQ(back.value().seed, r.seed);
  EXPECT_EQ(back.value().inputs.size(), r.inputs.size());
}

TEST(ReplayFile, AVersion3FileReadsWithNoRaceControlAndTheFieldsOwnNamesAndAi) {
  const Replay r = sampleReplay();
  const Result<Replay> back = decodeReplay(olderFormat(r, 3), "v3.rlr");
  ASSERT_TRUE(back.ok()) << back.error().message();
  const Replay& b = back.value();
  EXPECT_EQ(b.driven_by_person, r.driven_by_person);
  EXPECT_FALSE(b.race_control);
  EXPECT_TRUE(b.names.empty());
  EXPECT_TRUE(b.car_ai.empty());
  EXPECT_EQ(b.field_ai, ReplayAi{});
  EXPECT_EQ(b.player, 0);
  EXPECT_EQ(b.seed, r.seed);
  ASSERT_EQ(b.inputs.size(), r.inputs.size());
  for (std::size_t k = 0; k < r.inputs.size(); ++k) expectSameBits(b.inputs[k], r.inputs[k]);
}

TEST(ReplayFile, AFieldListOfAnotherLengthThanTheHeadersCarsIsRefused) {
  // The header says 2 cars; a header edited to 1 (and written with a good checksum) finds the
  // field's two names and two cars' AI after it.
  Replay r = sampleReplay();
  r.cars = 1;
  r.player = 0;
  const Result<Replay> names = decodeReplay(encodeReplay(r), "cars.rlr");
  ASSERT_FALSE(names.ok());
  EXPECT_EQ(names.error().key, "names");
  r.names.clear();
  const Result<Replay> ai = decodeReplay(encodeReplay(r), "cars.rlr");
  ASSERT_FALSE(ai.ok());
  EXPECT_EQ(ai.error().key, "car_ai");
  // None at all is the field's own (names from field_names.h, the field's AI).
  r.car_ai.clear();
  EXPECT_TRUE(decodeReplay(encodeReplay(r), "cars.rlr").ok());
}

TEST(ReplayFile, InputsThatAreNotWholeTicksOfTheHeadersCarsAreRefused) {
  const Replay r = sampleReplay();
  std::string bytes = encodeReplay(r);
  bytes[ticksOffset(r)] = 79;  // 39.5 ticks of 2 cars.
  const std::size_t checked = bytes.size() - 8;
  const std::uint64_t sum = contentHash(std::string_view(bytes).substr(0, checked));
  for (int i = 0; i < 8; ++i) bytes[checked + static_cast<std::size_t>(i)] = static_cast<char>(sum >> (8 * i));
  const Result<Replay> back = decodeReplay(bytes, "odd.rlr");
  ASSERT_FALSE(back.ok());
  EXPECT_EQ(back.error().key, "inputs");
  EXPECT_NE(back.error().expected.find("whole number of ticks"), std::string::npos) << back.error().message();
}

TEST(ReplayFile, RaceControlFiguresARaceCouldNotRunToAreRefusedByName) {
  const auto refused = [](auto edit) {
    Replay r = sampleReplay();
    edit(*r.race_control, r);
    const Result<Replay> back = decodeReplay(encodeReplay(r), "rules.rlr");
    return back.ok() ? std::string() : back.error().key;
  };
  EXPECT_EQ(refused([](RaceControlSettings& c, Replay&) { c.cooldown_s = std::nan(""); }), "race_control.cooldown_s");
  EXPECT_EQ(refused([](RaceControlSettings& c, Replay&) { c.jump_start_m = -1; }), "race_control.jump_start_m");
  EXPECT_EQ(refused([](RaceControlSettings& c, Replay&) { c.max_hold_s = c.min_hold_s / 2; }), "race_control.max_hold_s");
  EXPECT_EQ(refused([](RaceControlSettings& c, Replay&) { c.timing_point_spacing_m = 0; }), "race_control.timing_point_spacing_m");
  EXPECT_EQ(refused([](RaceControlSettings& c, Replay&) { c.lights = -1; }), "race_control.lights");
  EXPECT_EQ(refused([](RaceControlSettings&, Replay& r) { r.car_ai[1].level = static_cast<Difficulty>(7); }), "ai.level");
  EXPECT_EQ(refused([](RaceControlSettings&, Replay& r) { r.field_ai.grip_margin = 0; }), "ai.grip_margin");
  EXPECT_EQ(refused([](RaceControlSettings&, Replay& r) { r.player = 2; }), "player");
  EXPECT_EQ(refused([](RaceControlSettings&, Replay&) {}), "");
}

TEST(ReplayFile, APersonByteOtherThanZeroOrOneIsRefusedByName) {
  const Replay r = sampleReplay();
  std::string bytes = encodeReplay(r);
  bytes[ticksOffset(r) - 8 - raceBlockSize(r) - 1] = 2;  // The second car's.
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
