#pragma once
// The LAN race's messages (docs/design.md, "LAN races"): what a `redline server` and its clients
// say to each other over ENet. The first byte of every message is its type; types 0x01-0x3F are
// the race's, 0x40-0x4F the leaderboard service's (leaderboard_hook.h), the rest unused.
//
// Channels: 0 reliable and ordered (lobby, start, results), 1 unreliable and sequenced (inputs,
// snapshots, pings: a late one is worth less than the next), 2 the leaderboard's (reliable).
//
// Every field has a range and every decoder checks it (message_codec.h): a message that is
// short, long, out of range or names a slot that cannot exist is refused whole, never half-read.

#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include "sim/driver_input.h"
#include "sim/race/race_control.h"

namespace redline::net {

inline constexpr std::uint16_t kProtocolVersion = 1;
/// Cars on one server's grid, people and AI together (the game's grid: 24).
inline constexpr int kMaxCars = 24;
/// A track as the server names it: a stock name or a path on the server's machine (bytes).
inline constexpr std::size_t kMaxTrackBytes = 200;
/// A car file's stock name: data/cars/NAME.toml, [a-z0-9_-] (bytes).
inline constexpr std::size_t kMaxCarBytes = 64;
/// A human-readable refusal (bytes).
inline constexpr std::size_t kMaxReasonBytes = 200;
/// Inputs one Input message may carry: the client sends its last 8 ticks every 4 (two copies
/// of each, so one lost packet loses no tick); 16 is room for a slower sender.
inline constexpr int kMaxInputsPerMessage = 16;
/// Laps a server races (the CLI's --laps range).
inline constexpr int kMaxLaps = 1000;

enum class MessageType : std::uint8_t {
  Hello = 0x01,           ///< client → server: I would race (name, car, person or bot).
  Welcome = 0x02,         ///< server → client: you are in, at this slot; the track and laps.
  Refused = 0x03,         ///< server → client: not in, and why (then the server disconnects).
  Ready = 0x04,           ///< client → server: ready (or not) in the lobby.
  Lobby = 0x05,           ///< server → clients: who is in, who is ready, when it starts.
  RaceStart = 0x06,       ///< server → clients: the grid; the race's ticks count from here.
  Input = 0x10,           ///< client → server: its car's DriverInputs, one per tick.
  Snapshot = 0x11,        ///< server → clients: every car after a tick.
  Ping = 0x12,            ///< client → server: a time of the client's to echo.
  Pong = 0x13,            ///< server → client: the echo, and the server's tick.
  Classification = 0x20,  ///< server → clients: the results (final when `finished`).
};
inline constexpr std::uint8_t kLeaderboardFirstType = 0x40;
inline constexpr std::uint8_t kLeaderboardLastType = 0x4F;

enum Channel : std::uint8_t { kControlChannel = 0, kRaceChannel = 1, kLeaderboardChannel = 2, kChannelCount = 3 };

struct Hello {
  std::uint16_t version = kProtocolVersion;
  std::string name;  ///< A driver name (assets/records/driver_name.h's rules).
  std::string car;   ///< Empty (the server's car) or a stock car name; the server races one car.
  bool bot = false;  ///< Driven by an AI of the client's (drive --connect), not by a person.
};

struct Welcome {
  std::uint8_t slot = 0;  ///< This client's car, 0-based (< kMaxCars).
  std::uint16_t tick_hz = 240;
  std::uint16_t laps = 1;
  std::string track;  ///< As the server was given it: the client loads the same.
  std::string car;
  std::uint64_t seed = 0;  ///< Race control's seed (the lights' hold).
};

struct Refused {
  std::string reason;
};

struct Ready {
  bool ready = true;
};

struct LobbyEntry {
  std::uint8_t slot = 0;
  std::string name;
  bool ready = false;
  bool bot = false;
};
struct Lobby {
  std::vector<LobbyEntry> entries;  ///< Clients in, by slot; at most kMaxCars - opponents.
  std::uint8_t opponents = 0;       ///< The server's own AI cars, after the clients on the grid.
  /// Seconds until the race starts whoever is ready; kNoCountdown before the first client.
  std::uint16_t start_in_s = kNoCountdown;
  static constexpr std::uint16_t kNoCountdown = 0xFFFF;
};

struct RaceStart {
  std::uint8_t your_slot = 0;
  std::vector<std::string> names;  ///< Every car's driver, by grid slot (1..kMaxCars).
};

struct InputBatch {
  /// The client's tick count of the last input: inputs[i] is that of tick last_tick - (n-1) + i.
  std::uint32_t last_tick = 0;
  std::vector<DriverInput> inputs;  ///< 1..kMaxInputsPerMessage, oldest first.
};

/// One car after a tick, as a client needs it to draw it and (its own) to drive it.
struct CarSnapshot {
  float x_m = 0, y_m = 0, z_m = 0;
  std::array<float, 4> orientation{0, 0, 0, 1};  ///< Quaternion x, y, z, w (sent to 1/32767).
  float vx_mps = 0, vy_mps = 0, vz_mps = 0;
  float yaw_rate_radps = 0;
  float forward_speed_mps = 0;
  float lateral_accel_g = 0;  ///< Sent to 1/1000 g, |g| < 32.
  float engine_rpm = 0;       ///< Sent whole, < 65536.
  std::int8_t gear = 0;       ///< -1 R, 0 N, 1..10.
  bool shifting = false;
  bool ai = false;  ///< Driven by the server's AI now (an opponent, or a client that dropped).
  CarRaceStatus status = CarRaceStatus::Running;
  float lap_distance_m = 0;
  std::uint16_t laps = 0;      ///< Crossings of the line.
  std::uint8_t position = 1;   ///< 1..cars.
};

struct Snapshot {
  std::uint32_t tick = 0;  ///< Ticks stepped since the race started.
  RacePhase phase = RacePhase::Grid;
  std::uint8_t lights_lit = 0;
  /// The client tick this client's car has reached (0: none yet): that of the input the server
  /// took for its last step, plus a tick for each step since with no input waiting (the last
  /// held). The window client compares its prediction after that tick with this snapshot.
  std::uint32_t input_ack = 0;
  std::vector<CarSnapshot> cars;  ///< 1..kMaxCars, by grid slot.
};

struct Ping {
  std::uint32_t client_ms = 0;
};
struct Pong {
  std::uint32_t client_ms = 0;
  std::uint32_t server_tick = 0;
};

using Message = std::variant<Hello, Welcome, Refused, Ready, Lobby, RaceStart, InputBatch, Snapshot, Ping, Pong,
                             RaceClassification>;

}  // namespace redline::net
