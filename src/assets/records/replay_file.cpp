#include "assets/records/replay_file.h"

#include <bit>
#include <cmath>
#include <cstring>

#include "assets/io/regular_file.h"
#include "assets/records/atomic_write.h"
#include "assets/records/binary_codec.h"
#include "assets/records/content_hash.h"

namespace redline {
namespace {

using codec::Reader;
using codec::Writer;

// Limits a decoder trusts before it allocates: the CLI's own ranges for laps and cars, and a
// string no car or track file comes near (binary_codec.h).
constexpr int kMaxCars = 64;
constexpr int kMaxLaps = 1000;

// One byte per car per tick says which of the input's floats changed since that car's previous
// tick; only those follow, as their 32-bit patterns. The handbrake and gear request are so small
// they live in the same byte. An AI or a player holds a pedal for long stretches, so most ticks
// cost one to three floats, not four.
constexpr std::uint8_t kSteerChanged = 1u << 0;
constexpr std::uint8_t kThrottleChanged = 1u << 1;
constexpr std::uint8_t kBrakeChanged = 1u << 2;
constexpr std::uint8_t kClutchChanged = 1u << 3;
constexpr std::uint8_t kHandbrake = 1u << 4;
constexpr int kGearShift = 5;  // Bits 5..7: the GearRequest (0..5).
constexpr std::uint8_t kMaxGearRequest = static_cast<std::uint8_t>(GearRequest::Neutral);

std::uint32_t bitsOf(float v) { return std::bit_cast<std::uint32_t>(v); }

void writeInputs(Writer& w, const Replay& r) {
  std::vector<DriverInput> previous(static_cast<std::size_t>(r.cars));
  // Whole ticks only: the tick count written before these is what the reader goes by.
  const std::size_t count = static_cast<std::size_t>(r.ticks()) * previous.size();
  for (std::size_t k = 0; k < count; ++k) {
    const DriverInput& in = r.inputs[k];
    DriverInput& was = previous[k % previous.size()];
    std::uint8_t flags = static_cast<std::uint8_t>(static_cast<std::uint8_t>(in.gear) << kGearShift);
    if (bitsOf(in.steer) != bitsOf(was.steer)) flags |= kSteerChanged;
    if (bitsOf(in.throttle) != bitsOf(was.throttle)) flags |= kThrottleChanged;
    if (bitsOf(in.brake) != bitsOf(was.brake)) flags |= kBrakeChanged;
    if (bitsOf(in.clutch) != bitsOf(was.clutch)) flags |= kClutchChanged;
    if (in.handbrake) flags |= kHandbrake;
    w.u8(flags);
    if (flags & kSteerChanged) w.u32(bitsOf(in.steer));
    if (flags & kThrottleChanged) w.u32(bitsOf(in.throttle));
    if (flags & kBrakeChanged) w.u32(bitsOf(in.brake));
    if (flags & kClutchChanged) w.u32(bitsOf(in.clutch));
    was = in;
  }
}

void readInputs(Reader& rd, Replay& r, std::uint64_t ticks) {
  // Every input takes at least its flags byte: a count the file cannot hold is a damaged or
  // truncated file, found before allocating for it (and before the product can overflow).
  const std::uint64_t count = ticks <= rd.remaining() ? ticks * static_cast<std::uint64_t>(r.cars) : ticks;
  if (count > rd.remaining()) {
    rd.fail("inputs", std::to_string(count) + " inputs (at least as many bytes) after byte " +
                          std::to_string(rd.offset()),
            std::to_string(rd.remaining()) + " bytes left (truncated)");
    return;
  }
  r.inputs.resize(static_cast<std::size_t>(count));
  std::vector<DriverInput> previous(static_cast<std::size_t>(r.cars));
  for (std::size_t k = 0; k < r.inputs.size() && rd.ok(); ++k) {
    DriverInput in = previous[k % previous.size()];
    const std::uint8_t flags = rd.u8("inputs");
    const std::uint8_t gear = static_cast<std::uint8_t>(flags >> kGearShift);
    if (gear > kMaxGearRequest) {
      rd.fail("inputs", "a gear request from 0 to 5", std::to_string(gear) + " at tick " +
                                                          std::to_string(k / previous.size()));
    }
    in.gear = static_cast<GearRequest>(gear);
    in.handbrake = (flags & kHandbrake) != 0;
    if (flags & kSteerChanged) in.steer = std::bit_cast<float>(rd.u32("inputs"));
    if (flags & kThrottleChanged) in.throttle = std::bit_cast<float>(rd.u32("inputs"));
    if (flags & kBrakeChanged) in.brake = std::bit_cast<float>(rd.u32("inputs"));
    if (flags & kClutchChanged) in.clutch = std::bit_cast<float>(rd.u32("inputs"));
    r.inputs[k] = in;
    previous[k % previous.size()] = in;
  }
}

// Format 4's race: race control's rules, then who drove at what level. Each figure as its bit
// pattern, so the rules come back exactly as the race was run to them.
void writeRaceControl(Writer& w, const std::optional<RaceControlSettings>& rules) {
  w.u8(rules ? 1 : 0);
  if (!rules) return;
  const RaceControlSettings& c = *rules;
  w.f64(c.grid_s);
  w.i32(c.lights);
  for (double v : {c.light_interval_s, c.min_hold_s, c.max_hold_s}) w.f64(v);
  w.u64(c.seed);
  for (double v : {c.ai_reaction_min_s, c.ai_reaction_max_s, c.jump_start_m, c.jump_start_penalty_s,
                   c.blue_flag_gap_s, c.timing_point_spacing_m, c.retire_after_s, c.retire_progress_m,
                   c.classified_share, c.cooldown_s}) {
    w.f64(v);
  }
}

// A time or distance of race control's: finite and not negative (a NaN would hang the lights or
// never retire a car), below a bound no race comes near.
double readFigure(Reader& rd, const char* key, double hi) {
  const double v = rd.f64(key);
  if (rd.ok() && !(v >= 0 && v <= hi)) {
    rd.fail(key, "a number from 0 to " + std::to_string(static_cast<long long>(hi)), std::to_string(v));
  }
  return v;
}

std::optional<RaceControlSettings> readRaceControl(Reader& rd) {
  const std::uint8_t has = rd.u8("race_control");
  if (rd.ok() && has > 1) rd.fail("race_control", "0 (no race control) or 1", std::to_string(has));
  if (has != 1) return std::nullopt;
  RaceControlSettings c;
  constexpr double kLongS = 3600, kFarM = 1e5;
  c.grid_s = readFigure(rd, "race_control.grid_s", kLongS);
  c.lights = rd.i32("race_control.lights", 0, 100);
  c.light_interval_s = readFigure(rd, "race_control.light_interval_s", kLongS);
  c.min_hold_s = readFigure(rd, "race_control.min_hold_s", kLongS);
  c.max_hold_s = readFigure(rd, "race_control.max_hold_s", kLongS);
  if (rd.ok() && c.max_hold_s < c.min_hold_s) {
    rd.fail("race_control.max_hold_s", "at least min_hold_s (" + std::to_string(c.min_hold_s) + ")",
            std::to_string(c.max_hold_s));
  }
  c.seed = rd.u64("race_control.seed");
  c.ai_reaction_min_s = readFigure(rd, "race_control.ai_reaction_min_s", kLongS);
  c.ai_reaction_max_s = readFigure(rd, "race_control.ai_reaction_max_s", kLongS);
  if (rd.ok() && c.ai_reaction_max_s < c.ai_reaction_min_s) {
    rd.fail("race_control.ai_reaction_max_s", "at least ai_reaction_min_s (" + std::to_string(c.ai_reaction_min_s) + ")",
            std::to_string(c.ai_reaction_max_s));
  }
  c.jump_start_m = readFigure(rd, "race_control.jump_start_m", kFarM);
  c.jump_start_penalty_s = readFigure(rd, "race_control.jump_start_penalty_s", kLongS);
  c.blue_flag_gap_s = readFigure(rd, "race_control.blue_flag_gap_s", kLongS);
  c.timing_point_spacing_m = readFigure(rd, "race_control.timing_point_spacing_m", kFarM);
  if (rd.ok() && c.timing_point_spacing_m <= 0) {
    rd.fail("race_control.timing_point_spacing_m", "a spacing above 0 m", "0");
  }
  c.retire_after_s = readFigure(rd, "race_control.retire_after_s", kLongS);
  c.retire_progress_m = readFigure(rd, "race_control.retire_progress_m", kFarM);
  c.classified_share = readFigure(rd, "race_control.classified_share", 1.0);
  c.cooldown_s = readFigure(rd, "race_control.cooldown_s", kLongS);
  return c;
}

void writeAi(Writer& w, const ReplayAi& ai) {
  w.u8(static_cast<std::uint8_t>(ai.level));
  w.f64(ai.grip_margin);
}

ReplayAi readAi(Reader& rd) {
  ReplayAi ai;
  const std::uint8_t level = rd.u8("ai.level");
  if (rd.ok() && level > static_cast<std::uint8_t>(Difficulty::Alien)) {
    rd.fail("ai.level", "0 to 3 (" + difficultyNamesExpected() + ")", std::to_string(level));
  }
  ai.level = static_cast<Difficulty>(level);
  ai.grip_margin = rd.f64("ai.grip_margin");
  // A share of the grip: above 0 (the speed profile divides by it) and not beyond twice the
  // tires' (no level plans past all of it).
  if (rd.ok() && !(ai.grip_margin > 0 && ai.grip_margin <= 2)) {
    rd.fail("ai.grip_margin", "a share of the grip above 0 and at most 2", std::to_string(ai.grip_margin));
  }
  return ai;
}

// Per car, each list as long as it is: a header edited to say another number of cars than the
// field was (and written again with a good checksum) no longer matches them, and is refused.
void writeField(Writer& w, const Replay& r) {
  w.i32(r.player);
  writeAi(w, r.field_ai);
  w.u32(static_cast<std::uint32_t>(r.names.size()));
  for (const std::string& name : r.names) w.str(name);
  w.u32(static_cast<std::uint32_t>(r.car_ai.size()));
  for (const ReplayAi& ai : r.car_ai) writeAi(w, ai);
  // Format 5: none, or one per car, each as tick + 1 (0: not retired by the game).
  w.u32(static_cast<std::uint32_t>(r.retire_tick.size()));
  for (std::int64_t tick : r.retire_tick) w.u64(tick < 0 ? 0 : static_cast<std::uint64_t>(tick) + 1);
}

// A list of one per car: none (the field's own: names from field_names.h, the field's AI), or
// exactly `cars`.
std::uint32_t readPerCarCount(Reader& rd, const char* key, int cars) {
  const std::uint32_t n = rd.u32(key);
  if (rd.ok() && n != 0 && n != static_cast<std::uint32_t>(cars)) {
    rd.fail(key, "one per car (" + std::to_string(cars) + ", the header's cars) or none", std::to_string(n));
  }
  return rd.ok() ? n : 0;
}

void readField(Reader& rd, Replay& r, std::uint32_t version) {
  r.player = rd.i32("player", 0, r.cars - 1);
  r.field_ai = readAi(rd);
  const std::uint32_t names = readPerCarCount(rd, "names", r.cars);
  for (std::uint32_t k = 0; k < names && rd.ok(); ++k) r.names.push_back(rd.str("names"));
  const std::uint32_t ais = readPerCarCount(rd, "car_ai", r.cars);
  for (std::uint32_t k = 0; k < ais && rd.ok(); ++k) r.car_ai.push_back(readAi(rd));
  if (version < 5) return;
  const std::uint32_t retired = readPerCarCount(rd, "retire_tick", r.cars);
  for (std::uint32_t k = 0; k < retired && rd.ok(); ++k) {
    const std::uint64_t v = rd.u64("retire_tick");
    // Checked against the inputs' ticks once they are read (decodeReplay).
    r.retire_tick.push_back(v == 0 || v > (std::uint64_t{1} << 62) ? std::int64_t{-1} : static_cast<std::int64_t>(v - 1));
    if (rd.ok() && v > (std::uint64_t{1} << 62)) rd.fail("retire_tick", "a tick of the replay, or 0 (not retired)", std::to_string(v));
  }
}

}  // namespace

std::string encodeReplay(const Replay& r) {
  Writer w;
  w.raw(kReplayMagic, sizeof kReplayMagic);
  w.u32(kReplayFormatVersion);
  w.str(r.track);
  w.u64(r.track_hash);
  w.str(r.car);
  w.str(r.car_toml);
  w.str(r.model);
  w.i32(r.laps);
  w.i32(r.cars);
  w.i32(r.tick_hz);
  w.u8(r.rolling_start ? 1 : 0);
  w.u8(static_cast<std::uint8_t>(r.ending == ReplayEnding::Stopped ? ReplayEnding::Stopped : ReplayEnding::RaceOver));
  for (std::size_t car = 0; car < static_cast<std::size_t>(r.cars); ++car) {
    w.u8(car < r.driven_by_person.size() && r.driven_by_person[car] ? 1 : 0);
  }
  writeRaceControl(w, r.race_control);
  writeField(w, r);
  w.u64(r.seed);
  // Format 4 writes the inputs' count, not the ticks': it must be a whole number of ticks of
  // the header's cars, one more check of the header against what follows it.
  w.u64(static_cast<std::uint64_t>(r.ticks()) * static_cast<std::uint64_t>(r.cars));
  writeInputs(w, r);
  w.u64(r.state_hash);
  // One list per car, as many as the header says, however many the caller filled in.
  for (std::size_t car = 0; car < static_cast<std::size_t>(r.cars); ++car) {
    const std::vector<double> none;
    const std::vector<double>& laps = car < r.lap_times_s.size() ? r.lap_times_s[car] : none;
    w.u32(static_cast<std::uint32_t>(laps.size()));
    for (double t : laps) w.f64(t);
  }
  // The checksum covers everything before it: a flipped bit anywhere is found, not replayed.
  w.u64(contentHash(w.bytes()));
  return std::move(w.bytes());
}

Result<Replay> decodeReplay(std::string_view bytes, const std::string& path) {
  Result<Reader> opened =
      codec::openFile(bytes, path, std::string_view(kReplayMagic, sizeof kReplayMagic), "replay", kReplayFormatVersion);
  if (!opened) return opened.error();
  Reader& rd = opened.value();
  Replay r;
  r.track = rd.str("track");
  r.track_hash = rd.u64("track_hash");
  r.car = rd.str("car");
  r.car_toml = rd.str("car_toml");
  r.model = rd.str("model");
  r.laps = rd.i32("laps", 1, kMaxLaps);
  r.cars = rd.i32("cars", 1, kMaxCars);
  r.tick_hz = rd.i32("tick_hz", 1, 100000);
  const std::uint8_t rolling = rd.u8("rolling_start");
  if (rd.ok() && rolling > 1) rd.fail("rolling_start", "0 or 1", std::to_string(rolling));
  r.rolling_start = rolling == 1;
  // Version 1 ended its header here; version 2 says how the run ended.
  // Its little-endian format version, when the file is long enough to hold one; a shorter file has
  // already failed openFile's read of it, and `rd` reports that.
  const auto byte = [&](std::size_t i) { return std::uint32_t{static_cast<unsigned char>(bytes[sizeof kReplayMagic + i])}; };
  const bool has_version = bytes.size() >= sizeof kReplayMagic + 4;
  const std::uint32_t version = has_version ? byte(0) | byte(1) << 8 | byte(2) << 16 | byte(3) << 24 : 0;
  r.ending = ReplayEnding::Unknown;
  if (version >= 2) {
    const std::uint8_t ending = rd.u8("ending");
    if (rd.ok() && ending > 1) rd.fail("ending", "0 (the race ran to its end) or 1 (stopped)", std::to_string(ending));
    r.ending = ending == 1 ? ReplayEnding::Stopped : ReplayEnding::RaceOver;
  }
  // Version 3 says, per car, whether a person drove it.
  if (version >= 3) {
    for (int car = 0; car < r.cars && rd.ok(); ++car) {
      const std::uint8_t person = rd.u8("driven_by_person");
      if (rd.ok() && person > 1) rd.fail("driven_by_person", "0 (the AI) or 1 (a person)", std::to_string(person));
      r.driven_by_person.push_back(person == 1);
    }
  }
  // Version 4: the race's rules and its field.
  if (version >= 4) {
    r.race_control = readRaceControl(rd);
    if (rd.ok()) readField(rd, r, version);
  }
  r.seed = rd.u64("seed");
  std::uint64_t ticks = rd.u64(version >= 4 ? "inputs" : "ticks");
  if (version >= 4 && rd.ok()) {
    if (ticks % static_cast<std::uint64_t>(r.cars) != 0) {
      rd.fail("inputs", "a whole number of ticks of " + std::to_string(r.cars) + " cars (the header's)",
              std::to_string(ticks) + " inputs");
    }
    ticks /= static_cast<std::uint64_t>(r.cars);
  }
  if (rd.ok()) readInputs(rd, r, ticks);
  for (std::size_t car = 0; car < r.retire_tick.size() && rd.ok(); ++car) {
    // A car is taken out between two ticks, at most after the last recorded one.
    if (r.retire_tick[car] > r.ticks()) {
      rd.fail("retire_tick", "a tick up to the replay's " + std::to_string(r.ticks()),
              std::to_string(r.retire_tick[car]) + " for car " + std::to_string(car));
    }
  }
  r.state_hash = rd.u64("state_hash");
  for (int car = 0; car < r.cars && rd.ok(); ++car) {
    const std::uint32_t n = rd.u32("lap_times_s");
    if (rd.ok() && n > static_cast<std::uint32_t>(r.laps)) {
      rd.fail("lap_times_s", "at most " + std::to_string(r.laps) + " laps", std::to_string(n));
    }
    std::vector<double> laps;
    for (std::uint32_t k = 0; k < n && rd.ok(); ++k) laps.push_back(rd.f64("lap_times_s"));
    r.lap_times_s.push_back(std::move(laps));
  }
  const std::size_t checked = rd.offset();
  const std::uint64_t checksum = rd.u64("checksum");
  if (!rd.ok()) return rd.error();
  if (rd.remaining() != 0) {
    return Error{path, 0, "checksum", "the end of the file after the checksum",
                 std::to_string(rd.remaining()) + " more bytes"};
  }
  if (const std::uint64_t actual = contentHash(bytes.substr(0, checked)); actual != checksum) {
    return Error{path, 0, "checksum", "the checksum the file was written with (the file is damaged)",
                 "bytes that do not match it"};
  }
  return r;
}

Result<bool> writeReplayFile(const std::filesystem::path& path, const Replay& replay) {
  return writeFileAtomically(path, encodeReplay(replay), "--record");
}

Result<Replay> readReplayFile(const std::filesystem::path& path) {
  const Result<std::string> bytes = readWholeFile(path, "a readable replay file (.rlr)");
  if (!bytes) return bytes.error();
  return decodeReplay(bytes.value(), path.string());
}

}  // namespace redline
