#include "app/net/message_codec.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "assets/records/binary_codec.h"
#include "assets/records/driver_name.h"

namespace redline::net {
namespace {

// Quantised fields: steer to 1/32767 of the lock, pedals to 1/65535, the quaternion to 1/32767,
// lateral g to 1/1000. Finer than the sim can tell apart at 240 Hz and half the bytes of floats.
constexpr double kSteerScale = 32767.0;
constexpr double kPedalScale = 65535.0;
constexpr double kQuatScale = 32767.0;
constexpr double kGScale = 1000.0;
// A world coordinate or speed past this is no car on a track (m, m/s).
constexpr float kMaxCoordinateM = 1.0e6f;
constexpr float kMaxSpeedMps = 1000.0f;

std::int16_t quantiseSigned(double v, double scale) {
  return static_cast<std::int16_t>(std::lround(std::clamp(v, -1.0, 1.0) * scale));
}
std::uint16_t quantiseUnsigned(double v, double scale) {
  return static_cast<std::uint16_t>(std::lround(std::clamp(v, 0.0, 1.0) * scale));
}

std::uint8_t typeByte(MessageType t) { return static_cast<std::uint8_t>(t); }

void putOptional(codec::Writer& w, const std::optional<double>& v) {
  w.u8(v ? 1 : 0);
  if (v) w.f64(*v);
}

void encodeClassification(codec::Writer& w, const RaceClassification& c) {
  w.u8(c.finished ? 1 : 0);
  w.u8(static_cast<std::uint8_t>(std::min<std::size_t>(c.cars.size(), kMaxCars)));
  for (std::size_t i = 0; i < c.cars.size() && i < static_cast<std::size_t>(kMaxCars); ++i) {
    const ClassifiedCar& car = c.cars[i];
    w.u8(static_cast<std::uint8_t>(car.position));
    w.u8(static_cast<std::uint8_t>(car.car));
    w.str8(car.name);
    w.u8(static_cast<std::uint8_t>(car.status));
    w.u8(car.classified ? 1 : 0);
    w.u16(static_cast<std::uint16_t>(car.laps));
    putOptional(w, car.time_s);
    putOptional(w, car.best_lap_s);
    putOptional(w, car.gap_s);
    w.u16(static_cast<std::uint16_t>(car.laps_down));
    w.f64(car.penalty_s);
    w.u8(car.jump_start ? 1 : 0);
  }
  w.u8(c.fastest_lap ? 1 : 0);
  if (c.fastest_lap) {
    w.u8(static_cast<std::uint8_t>(c.fastest_lap->car));
    w.str8(c.fastest_lap->name);
    w.u16(static_cast<std::uint16_t>(c.fastest_lap->lap));
    w.f64(c.fastest_lap->time_s);
  }
  w.u8(static_cast<std::uint8_t>(c.jump_starts));
  putOptional(w, c.lights_out_s);
}

struct Encoder {
  codec::Writer& w;
  void operator()(const Hello& m) {
    w.u8(typeByte(MessageType::Hello));
    w.u16(m.version);
    w.str8(m.name);
    w.str8(m.car);
    w.u8(m.bot ? 1 : 0);
  }
  void operator()(const Welcome& m) {
    w.u8(typeByte(MessageType::Welcome));
    w.u8(m.slot);
    w.u16(m.tick_hz);
    w.u16(m.laps);
    w.str8(m.track);
    w.str8(m.car);
    w.u32(static_cast<std::uint32_t>(m.seed));
    w.u32(static_cast<std::uint32_t>(m.seed >> 32));
  }
  void operator()(const Refused& m) {
    w.u8(typeByte(MessageType::Refused));
    w.str8(m.reason);
  }
  void operator()(const Ready& m) {
    w.u8(typeByte(MessageType::Ready));
    w.u8(m.ready ? 1 : 0);
  }
  void operator()(const Lobby& m) {
    w.u8(typeByte(MessageType::Lobby));
    w.u8(static_cast<std::uint8_t>(m.entries.size()));
    for (const LobbyEntry& e : m.entries) {
      w.u8(e.slot);
      w.str8(e.name);
      w.u8(static_cast<std::uint8_t>((e.ready ? 1 : 0) | (e.bot ? 2 : 0)));
    }
    w.u8(m.opponents);
    w.u16(m.start_in_s);
  }
  void operator()(const RaceStart& m) {
    w.u8(typeByte(MessageType::RaceStart));
    w.u8(m.your_slot);
    w.u8(static_cast<std::uint8_t>(m.names.size()));
    for (const std::string& n : m.names) w.str8(n);
  }
  void operator()(const InputBatch& m) {
    w.u8(typeByte(MessageType::Input));
    w.u32(m.last_tick);
    w.u8(static_cast<std::uint8_t>(m.inputs.size()));
    for (const DriverInput& in : m.inputs) {
      w.i16(quantiseSigned(in.steer, kSteerScale));
      w.u16(quantiseUnsigned(in.throttle, kPedalScale));
      w.u16(quantiseUnsigned(in.brake, kPedalScale));
      w.u16(quantiseUnsigned(in.clutch, kPedalScale));
      w.u8(static_cast<std::uint8_t>((in.handbrake ? 1 : 0) | (static_cast<unsigned>(in.gear) << 1)));
    }
  }
  void operator()(const Snapshot& m) {
    w.u8(typeByte(MessageType::Snapshot));
    w.u32(m.tick);
    w.u8(static_cast<std::uint8_t>(m.phase));
    w.u8(m.lights_lit);
    w.u32(m.input_ack);
    w.u8(static_cast<std::uint8_t>(m.cars.size()));
    for (const CarSnapshot& c : m.cars) {
      w.f32(c.x_m);
      w.f32(c.y_m);
      w.f32(c.z_m);
      for (float q : c.orientation) w.i16(quantiseSigned(q, kQuatScale));
      w.f32(c.vx_mps);
      w.f32(c.vy_mps);
      w.f32(c.vz_mps);
      w.f32(c.yaw_rate_radps);
      w.f32(c.forward_speed_mps);
      w.i16(static_cast<std::int16_t>(std::lround(std::clamp(static_cast<double>(c.lateral_accel_g), -32.0, 32.0) * kGScale)));
      w.u16(static_cast<std::uint16_t>(std::lround(std::clamp(static_cast<double>(c.engine_rpm), 0.0, 65535.0))));
      w.i8(c.gear);
      w.u8(static_cast<std::uint8_t>((c.shifting ? 1 : 0) | (c.ai ? 2 : 0) | (static_cast<unsigned>(c.status) << 2)));
      w.f32(c.lap_distance_m);
      w.u16(c.laps);
      w.u8(c.position);
    }
  }
  void operator()(const Ping& m) {
    w.u8(typeByte(MessageType::Ping));
    w.u32(m.client_ms);
  }
  void operator()(const Pong& m) {
    w.u8(typeByte(MessageType::Pong));
    w.u32(m.client_ms);
    w.u32(m.server_tick);
  }
  void operator()(const RaceClassification& m) {
    w.u8(typeByte(MessageType::Classification));
    encodeClassification(w, m);
  }
};

Error bad(const char* message, const std::string& field, const std::string& expected, const std::string& got = {}) {
  return Error{"", 0, std::string(message) + "." + field, expected, got};
}

bool printableText(const std::string& s) {
  return std::none_of(s.begin(), s.end(), [](char c) {
    const auto u = static_cast<unsigned char>(c);
    return u < 0x20 || u == 0x7f;
  });
}

// A field that must be 0 or 1.
bool flag(std::uint8_t v) { return v <= 1; }

bool finiteIn(float v, float limit) { return std::isfinite(v) && std::fabs(v) <= limit; }

Result<double> optionalTime(codec::Reader& r, std::optional<double>& out) {
  const std::uint8_t present = r.u8("time");
  if (!flag(present)) return Error{"", 0, "", "0 or 1", std::to_string(present)};
  if (present == 1) {
    const double v = r.f64("time");
    if (r.ok() && (!std::isfinite(v) || v < 0 || v > 1.0e7)) return Error{"", 0, "", "a time from 0 to 1e7 s", std::to_string(v)};
    out = v;
  }
  return 0.0;
}

Result<Message> decodeHello(codec::Reader& r) {
  Hello m;
  m.version = r.u16("hello");
  m.name = r.str8("hello");
  m.car = r.str8("hello");
  const std::uint8_t bot = r.u8("hello");
  if (!r.done()) return bad("hello", "size", "2 + name + car + 1 bytes");
  if (const Result<std::string> n = validDriverName(m.name); !n) return bad("hello", "name", n.error().expected, m.name);
  if (!m.car.empty() && !validCarName(m.car)) return bad("hello", "car", "empty (the server's) or a stock car name of [a-z0-9_-]", m.car);
  if (!flag(bot)) return bad("hello", "bot", "0 or 1", std::to_string(bot));
  m.bot = bot == 1;
  return Message{m};
}

Result<Message> decodeWelcome(codec::Reader& r) {
  Welcome m;
  m.slot = r.u8("welcome");
  m.tick_hz = r.u16("welcome");
  m.laps = r.u16("welcome");
  m.track = r.str8("welcome");
  m.car = r.str8("welcome");
  const std::uint32_t lo = r.u32("welcome"), hi = r.u32("welcome");
  if (!r.done()) return bad("welcome", "size", "1 + 2 + 2 + track + car + 8 bytes");
  if (m.slot >= kMaxCars) return bad("welcome", "slot", "0.." + std::to_string(kMaxCars - 1), std::to_string(m.slot));
  if (m.tick_hz < 60 || m.tick_hz > 2000) return bad("welcome", "tick_hz", "60..2000", std::to_string(m.tick_hz));
  if (m.laps < 1 || m.laps > kMaxLaps) return bad("welcome", "laps", "1.." + std::to_string(kMaxLaps), std::to_string(m.laps));
  if (m.track.empty() || m.track.size() > kMaxTrackBytes || !printableText(m.track)) {
    return bad("welcome", "track", "1.." + std::to_string(kMaxTrackBytes) + " printable bytes");
  }
  if (!validCarName(m.car)) return bad("welcome", "car", "a stock car name of [a-z0-9_-]", m.car);
  m.seed = (static_cast<std::uint64_t>(hi) << 32) | lo;
  return Message{m};
}

Result<Message> decodeRefused(codec::Reader& r) {
  Refused m;
  m.reason = r.str8("refused");
  if (!r.done()) return bad("refused", "size", "1 + reason bytes");
  if (m.reason.empty() || m.reason.size() > kMaxReasonBytes || !printableText(m.reason)) {
    return bad("refused", "reason", "1.." + std::to_string(kMaxReasonBytes) + " printable bytes");
  }
  return Message{m};
}

Result<Message> decodeReady(codec::Reader& r) {
  const std::uint8_t v = r.u8("ready");
  if (!r.done()) return bad("ready", "size", "1 byte");
  if (!flag(v)) return bad("ready", "ready", "0 or 1", std::to_string(v));
  return Message{Ready{v == 1}};
}

Result<Message> decodeLobby(codec::Reader& r) {
  Lobby m;
  const std::uint8_t n = r.u8("lobby");
  if (!r.ok() || n > kMaxCars) return bad("lobby", "entries", "0.." + std::to_string(kMaxCars), std::to_string(n));
  std::vector<bool> seen(kMaxCars, false);
  for (int i = 0; i < n; ++i) {
    LobbyEntry e;
    e.slot = r.u8("lobby");
    e.name = r.str8("lobby");
    const std::uint8_t bits = r.u8("lobby");
    if (!r.ok()) return bad("lobby", "size", "every entry whole");
    if (e.slot >= kMaxCars || seen[e.slot]) return bad("lobby", "slot", "distinct slots 0.." + std::to_string(kMaxCars - 1), std::to_string(e.slot));
    seen[e.slot] = true;
    if (!validDriverName(e.name)) return bad("lobby", "name", "a driver name", e.name);
    if (bits > 3) return bad("lobby", "flags", "ready (1) and bot (2) bits only", std::to_string(bits));
    e.ready = (bits & 1) != 0;
    e.bot = (bits & 2) != 0;
    m.entries.push_back(std::move(e));
  }
  m.opponents = r.u8("lobby");
  m.start_in_s = r.u16("lobby");
  if (!r.done()) return bad("lobby", "size", "entries + 3 bytes");
  if (m.opponents + n > kMaxCars) return bad("lobby", "opponents", "clients + opponents <= " + std::to_string(kMaxCars), std::to_string(m.opponents));
  return Message{m};
}

Result<Message> decodeRaceStart(codec::Reader& r) {
  RaceStart m;
  m.your_slot = r.u8("race_start");
  const std::uint8_t n = r.u8("race_start");
  if (!r.ok() || n < 1 || n > kMaxCars) return bad("race_start", "cars", "1.." + std::to_string(kMaxCars), std::to_string(n));
  for (int i = 0; i < n; ++i) {
    m.names.push_back(r.str8("race_start"));
    if (r.ok() && !validDriverName(m.names.back())) return bad("race_start", "name", "a driver name", m.names.back());
  }
  if (!r.done()) return bad("race_start", "size", "2 + names bytes");
  if (m.your_slot >= n) return bad("race_start", "your_slot", "a slot of the grid", std::to_string(m.your_slot));
  return Message{m};
}

Result<Message> decodeInput(codec::Reader& r) {
  InputBatch m;
  m.last_tick = r.u32("input");
  const std::uint8_t n = r.u8("input");
  if (!r.ok() || n < 1 || n > kMaxInputsPerMessage) {
    return bad("input", "count", "1.." + std::to_string(kMaxInputsPerMessage), std::to_string(n));
  }
  if (m.last_tick + 1 < n) return bad("input", "last_tick", "at least count - 1", std::to_string(m.last_tick));
  for (int i = 0; i < n; ++i) {
    DriverInput in;
    const std::int16_t steer = r.i16("input");
    const std::uint16_t throttle = r.u16("input"), brake = r.u16("input"), clutch = r.u16("input");
    const std::uint8_t bits = r.u8("input");
    if (!r.ok()) break;
    if (steer < -32767) return bad("input", "steer", "-32767..32767", std::to_string(steer));
    const unsigned gear = bits >> 1;
    if (gear > static_cast<unsigned>(GearRequest::Neutral)) return bad("input", "gear", "0..5", std::to_string(gear));
    in.steer = static_cast<float>(steer / kSteerScale);
    in.throttle = static_cast<float>(throttle / kPedalScale);
    in.brake = static_cast<float>(brake / kPedalScale);
    in.clutch = static_cast<float>(clutch / kPedalScale);
    in.handbrake = (bits & 1) != 0;
    in.gear = static_cast<GearRequest>(gear);
    m.inputs.push_back(in);
  }
  if (!r.done()) return bad("input", "size", "5 + 9 bytes per input");
  return Message{m};
}

Result<Message> decodeSnapshot(codec::Reader& r) {
  Snapshot m;
  m.tick = r.u32("snapshot");
  const std::uint8_t phase = r.u8("snapshot");
  m.lights_lit = r.u8("snapshot");
  m.input_ack = r.u32("snapshot");
  const std::uint8_t n = r.u8("snapshot");
  if (!r.ok() || n < 1 || n > kMaxCars) return bad("snapshot", "cars", "1.." + std::to_string(kMaxCars), std::to_string(n));
  if (phase > static_cast<std::uint8_t>(RacePhase::Done)) return bad("snapshot", "phase", "0..5", std::to_string(phase));
  if (m.lights_lit > 10) return bad("snapshot", "lights_lit", "0..10", std::to_string(m.lights_lit));
  m.phase = static_cast<RacePhase>(phase);
  for (int i = 0; i < n; ++i) {
    CarSnapshot c;
    c.x_m = r.f32("snapshot");
    c.y_m = r.f32("snapshot");
    c.z_m = r.f32("snapshot");
    double norm2 = 0;
    for (float& q : c.orientation) {
      const std::int16_t v = r.i16("snapshot");
      q = static_cast<float>(v / kQuatScale);
      norm2 += static_cast<double>(q) * q;
    }
    c.vx_mps = r.f32("snapshot");
    c.vy_mps = r.f32("snapshot");
    c.vz_mps = r.f32("snapshot");
    c.yaw_rate_radps = r.f32("snapshot");
    c.forward_speed_mps = r.f32("snapshot");
    c.lateral_accel_g = static_cast<float>(r.i16("snapshot") / kGScale);
    c.engine_rpm = static_cast<float>(r.u16("snapshot"));
    c.gear = r.i8("snapshot");
    const std::uint8_t bits = r.u8("snapshot");
    c.lap_distance_m = r.f32("snapshot");
    c.laps = r.u16("snapshot");
    c.position = r.u8("snapshot");
    if (!r.ok()) break;
    if (!finiteIn(c.x_m, kMaxCoordinateM) || !finiteIn(c.y_m, kMaxCoordinateM) || !finiteIn(c.z_m, kMaxCoordinateM)) {
      return bad("snapshot", "position", "finite coordinates within 1e6 m");
    }
    // A quaternion quantised to 1/32767 per component has a norm within a few 1e-4 of 1.
    if (std::fabs(norm2 - 1.0) > 0.01) return bad("snapshot", "orientation", "a unit quaternion", std::to_string(norm2));
    for (float v : {c.vx_mps, c.vy_mps, c.vz_mps, c.forward_speed_mps}) {
      if (!finiteIn(v, kMaxSpeedMps)) return bad("snapshot", "velocity", "finite speeds within 1000 m/s");
    }
    if (!finiteIn(c.yaw_rate_radps, 1000.0f)) return bad("snapshot", "yaw_rate", "a finite rate within 1000 rad/s");
    if (c.gear < -1 || c.gear > 10) return bad("snapshot", "gear", "-1..10", std::to_string(c.gear));
    if (bits >> 2 > static_cast<unsigned>(CarRaceStatus::Retired)) return bad("snapshot", "status", "0..2", std::to_string(bits >> 2));
    c.shifting = (bits & 1) != 0;
    c.ai = (bits & 2) != 0;
    c.status = static_cast<CarRaceStatus>(bits >> 2);
    if (!std::isfinite(c.lap_distance_m) || c.lap_distance_m < 0 || c.lap_distance_m > kMaxCoordinateM) {
      return bad("snapshot", "lap_distance", "0..1e6 m");
    }
    if (c.laps > kMaxLaps + 1) return bad("snapshot", "laps", "0.." + std::to_string(kMaxLaps + 1), std::to_string(c.laps));
    if (c.position < 1 || c.position > n) return bad("snapshot", "position", "1..cars", std::to_string(c.position));
    m.cars.push_back(c);
  }
  if (!r.done()) return bad("snapshot", "size", "12 + 53 bytes per car");
  return Message{m};
}

Result<Message> decodeClassification(codec::Reader& r) {
  RaceClassification m;
  const std::uint8_t finished = r.u8("classification");
  const std::uint8_t n = r.u8("classification");
  if (!r.ok() || !flag(finished)) return bad("classification", "finished", "0 or 1");
  if (n > kMaxCars) return bad("classification", "cars", "0.." + std::to_string(kMaxCars), std::to_string(n));
  m.finished = finished == 1;
  std::vector<bool> positions(kMaxCars + 1, false), cars(kMaxCars, false);
  for (int i = 0; i < n; ++i) {
    ClassifiedCar c;
    c.position = r.u8("classification");
    c.car = r.u8("classification");
    c.name = r.str8("classification");
    const std::uint8_t status = r.u8("classification"), classified = r.u8("classification");
    c.laps = r.u16("classification");
    const bool times_ok = optionalTime(r, c.time_s).ok() && optionalTime(r, c.best_lap_s).ok() && optionalTime(r, c.gap_s).ok();
    c.laps_down = r.u16("classification");
    c.penalty_s = r.f64("classification");
    const std::uint8_t jump = r.u8("classification");
    if (!r.ok()) break;
    if (c.position < 1 || c.position > n || positions[static_cast<std::size_t>(c.position)]) {
      return bad("classification", "position", "distinct positions 1..cars", std::to_string(c.position));
    }
    positions[static_cast<std::size_t>(c.position)] = true;
    if (c.car >= kMaxCars || cars[static_cast<std::size_t>(c.car)]) return bad("classification", "car", "distinct cars 0..23", std::to_string(c.car));
    cars[static_cast<std::size_t>(c.car)] = true;
    if (!validDriverName(c.name)) return bad("classification", "name", "a driver name", c.name);
    if (status > static_cast<std::uint8_t>(CarRaceStatus::Retired)) return bad("classification", "status", "0..2", std::to_string(status));
    if (!flag(classified) || !flag(jump)) return bad("classification", "flags", "0 or 1");
    if (!times_ok) return bad("classification", "time", "an optional time from 0 to 1e7 s");
    if (c.laps > kMaxLaps + 1 || c.laps_down > c.laps + kMaxLaps) return bad("classification", "laps", "0..1001");
    if (!std::isfinite(c.penalty_s) || c.penalty_s < 0 || c.penalty_s > 1.0e7) return bad("classification", "penalty_s", "0..1e7 s");
    c.status = static_cast<CarRaceStatus>(status);
    c.classified = classified == 1;
    c.jump_start = jump == 1;
    m.cars.push_back(std::move(c));
  }
  const std::uint8_t fastest = r.u8("classification");
  if (r.ok() && !flag(fastest)) return bad("classification", "fastest_lap", "0 or 1");
  if (fastest == 1) {
    FastestLap f;
    f.car = r.u8("classification");
    f.name = r.str8("classification");
    f.lap = r.u16("classification");
    f.time_s = r.f64("classification");
    if (r.ok()) {
      if (f.car >= n) return bad("classification", "fastest_lap.car", "a car of the classification", std::to_string(f.car));
      if (!validDriverName(f.name)) return bad("classification", "fastest_lap.name", "a driver name", f.name);
      if (f.lap < 1 || f.lap > kMaxLaps) return bad("classification", "fastest_lap.lap", "1..1000", std::to_string(f.lap));
      if (!std::isfinite(f.time_s) || f.time_s <= 0 || f.time_s > 1.0e7) return bad("classification", "fastest_lap.time_s", "0..1e7 s");
    }
    m.fastest_lap = f;
  }
  m.jump_starts = r.u8("classification");
  if (r.ok() && m.jump_starts > n) return bad("classification", "jump_starts", "0..cars", std::to_string(m.jump_starts));
  if (!optionalTime(r, m.lights_out_s).ok()) return bad("classification", "lights_out_s", "an optional time");
  if (!r.done()) return bad("classification", "size", "every car whole, then the fastest lap");
  return Message{m};
}

}  // namespace

bool validCarName(const std::string& name) {
  return !name.empty() && name.size() <= kMaxCarBytes && std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
  });
}

std::vector<std::uint8_t> encodeMessage(const Message& message) {
  codec::Writer w;
  std::visit(Encoder{w}, message);
  const std::string& bytes = w.bytes();
  return {bytes.begin(), bytes.end()};
}

DriverInput asSent(const DriverInput& input) {
  InputBatch one;
  one.last_tick = 1;
  one.inputs.push_back(input);
  const Result<Message> back = decodeMessage(encodeMessage(one));
  return back ? std::get<InputBatch>(back.value()).inputs.front() : input;
}

Result<Message> decodeMessage(std::span<const std::uint8_t> bytes) {
  if (bytes.empty()) return Error{"", 0, "message", "at least a type byte", "0 bytes"};
  // The codec reads from byte 1 on, after the type.
  codec::Reader r(std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()), "", 1);
  switch (bytes[0]) {
    case 0x01: return decodeHello(r);
    case 0x02: return decodeWelcome(r);
    case 0x03: return decodeRefused(r);
    case 0x04: return decodeReady(r);
    case 0x05: return decodeLobby(r);
    case 0x06: return decodeRaceStart(r);
    case 0x10: return decodeInput(r);
    case 0x11: return decodeSnapshot(r);
    case 0x12: {
      const Ping m{r.u32("message")};
      if (!r.done()) return bad("ping", "size", "4 bytes");
      return Message{m};
    }
    case 0x13: {
      Pong m;
      m.client_ms = r.u32("message");
      m.server_tick = r.u32("message");
      if (!r.done()) return bad("pong", "size", "8 bytes");
      return Message{m};
    }
    case 0x20: return decodeClassification(r);
    default: break;
  }
  return Error{"", 0, "message.type", "a race message type (0x01-0x06, 0x10-0x13, 0x20)", std::to_string(bytes[0])};
}

}  // namespace redline::net
