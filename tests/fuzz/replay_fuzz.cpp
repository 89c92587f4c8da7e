// Fuzzes the replay decoder (assets/records/replay_file.h) on bytes held in memory.
// Every input is decoded twice: as it is, and with its last 8 bytes replaced by the checksum of
// the rest, so that the fuzzer gets past the checksum into the fields and inputs behind it.
#include <bit>
#include <cstddef>
#include <cstdint>
#include <string>

#include "assets/records/content_hash.h"
#include "assets/records/replay_file.h"
#include "fuzz_support.h"

using namespace redline;

namespace {

bool sameInput(const DriverInput& a, const DriverInput& b) {
  return std::bit_cast<std::uint32_t>(a.steer) == std::bit_cast<std::uint32_t>(b.steer) &&
         std::bit_cast<std::uint32_t>(a.throttle) == std::bit_cast<std::uint32_t>(b.throttle) &&
         std::bit_cast<std::uint32_t>(a.brake) == std::bit_cast<std::uint32_t>(b.brake) &&
         std::bit_cast<std::uint32_t>(a.clutch) == std::bit_cast<std::uint32_t>(b.clutch) &&
         a.handbrake == b.handbrake && a.gear == b.gear;
}

bool sameLapTimes(const Replay& a, const Replay& b) {
  if (a.lap_times_s.size() != b.lap_times_s.size()) return false;
  for (std::size_t car = 0; car < a.lap_times_s.size(); ++car) {
    const auto& x = a.lap_times_s[car];
    const auto& y = b.lap_times_s[car];
    if (x.size() != y.size()) return false;
    for (std::size_t k = 0; k < x.size(); ++k) {
      if (std::bit_cast<std::uint64_t>(x[k]) != std::bit_cast<std::uint64_t>(y[k])) return false;
    }
  }
  return true;
}

void decodeAndCheck(std::string_view bytes) {
  const Result<Replay> decoded = decodeReplay(bytes, "fuzz/run.rlr");
  if (!decoded) {
    fuzz::checkOneLine(decoded.error());
    return;
  }
  const Replay& r = decoded.value();
  fuzz::check(r.cars >= 1 && r.cars <= 64, "cars in [1, 64]");
  fuzz::check(r.laps >= 1 && r.laps <= 1000, "laps in [1, 1000]");
  fuzz::check(r.tick_hz >= 1, "tick_hz >= 1");
  fuzz::check(r.inputs.size() % static_cast<std::size_t>(r.cars) == 0, "whole ticks of inputs");
  fuzz::check(r.lap_times_s.size() == static_cast<std::size_t>(r.cars), "one lap list per car");
  for (const auto& laps : r.lap_times_s) fuzz::check(laps.size() <= static_cast<std::size_t>(r.laps), "at most laps lap times");
  for (const DriverInput& in : r.inputs) fuzz::check(in.gear <= GearRequest::Neutral, "a known gear request");
  // What was decoded must survive its own encoding: the recorder writes what the reader reads.
  const Result<Replay> again = decodeReplay(encodeReplay(r), "fuzz/again.rlr");
  if (!again) fuzz::fail("a decoded replay re-encodes to a readable one", again.error().message());
  const Replay& a = again.value();
  fuzz::check(a.track == r.track && a.track_hash == r.track_hash && a.car == r.car && a.car_toml == r.car_toml &&
                  a.model == r.model && a.laps == r.laps && a.cars == r.cars && a.tick_hz == r.tick_hz &&
                  a.rolling_start == r.rolling_start && a.seed == r.seed && a.state_hash == r.state_hash,
              "the re-encoded replay's header is the same");
  // The writer writes the newest format, in which a version 1 file's unknown ending is a race run
  // to its end (replay_file.cpp's encodeReplay).
  const ReplayEnding ending = r.ending == ReplayEnding::Unknown ? ReplayEnding::RaceOver : r.ending;
  fuzz::check(a.ending == ending, "the re-encoded replay ends the same way");
  fuzz::check(a.inputs.size() == r.inputs.size(), "the re-encoded replay has the same inputs");
  for (std::size_t k = 0; k < r.inputs.size(); ++k) {
    if (!sameInput(a.inputs[k], r.inputs[k])) fuzz::fail("inputs round-trip bit for bit", "input " + std::to_string(k));
  }
  fuzz::check(sameLapTimes(a, r), "lap times round-trip bit for bit");
  // Format 4's race and field.
  fuzz::check(a.driven_by_person.size() == static_cast<std::size_t>(a.cars) || r.driven_by_person.empty(),
              "a person byte per car");
  fuzz::check(a.names == r.names && a.car_ai == r.car_ai && a.field_ai == r.field_ai && a.player == r.player,
              "the names, the AI and the player's car round-trip");
  fuzz::check(r.player >= 0 && r.player < r.cars, "the player's car is one of the field");
  fuzz::check(r.names.empty() || r.names.size() == static_cast<std::size_t>(r.cars), "no names or one per car");
  fuzz::check(a.retire_tick == r.retire_tick, "the game's retirements round-trip");
  fuzz::check(r.retire_tick.empty() || r.retire_tick.size() == static_cast<std::size_t>(r.cars), "no retirements or one per car");
  for (const std::int64_t t : r.retire_tick) fuzz::check(t >= -1 && t <= r.ticks(), "a retirement within the replay's ticks");
  fuzz::check(a.race_control.has_value() == r.race_control.has_value(), "race control round-trips");
  if (a.race_control && r.race_control) {
    const RaceControlSettings& x = *a.race_control;
    const RaceControlSettings& y = *r.race_control;
    const auto same = [](double p, double q) { return std::bit_cast<std::uint64_t>(p) == std::bit_cast<std::uint64_t>(q); };
    fuzz::check(same(x.grid_s, y.grid_s) && x.lights == y.lights && same(x.light_interval_s, y.light_interval_s) &&
                    same(x.min_hold_s, y.min_hold_s) && same(x.max_hold_s, y.max_hold_s) && x.seed == y.seed &&
                    same(x.ai_reaction_min_s, y.ai_reaction_min_s) && same(x.ai_reaction_max_s, y.ai_reaction_max_s) &&
                    same(x.jump_start_m, y.jump_start_m) && same(x.jump_start_penalty_s, y.jump_start_penalty_s) &&
                    same(x.blue_flag_gap_s, y.blue_flag_gap_s) && same(x.timing_point_spacing_m, y.timing_point_spacing_m) &&
                    same(x.retire_after_s, y.retire_after_s) && same(x.retire_progress_m, y.retire_progress_m) &&
                    same(x.classified_share, y.classified_share) && same(x.cooldown_s, y.cooldown_s),
                "race control's rules round-trip bit for bit");
    fuzz::check(y.min_hold_s <= y.max_hold_s && y.timing_point_spacing_m > 0, "race control's rules a race can run to");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes = fuzz::asText(data, size);
  decodeAndCheck(bytes);
  if (size >= 8) {
    std::string fixed(bytes);
    std::uint64_t sum = contentHash(std::string_view(fixed).substr(0, size - 8));
    for (std::size_t i = 0; i < 8; ++i, sum >>= 8) fixed[size - 8 + i] = static_cast<char>(sum & 0xff);
    decodeAndCheck(fixed);
  }
  return 0;
}
