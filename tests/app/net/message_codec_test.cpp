// The LAN race's messages (app/net/message_codec.h): each survives its round trip, and each
// decoder refuses what is short, long, out of range or names what cannot be.

#include "app/net/message_codec.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>

#include "assets/records/binary_codec.h"
#include "app/net/dead_reckoning.h"
#include "app/net/race_server.h"

namespace redline::net {
namespace {

template <class T>
T roundTrip(const T& m) {
  const std::vector<std::uint8_t> bytes = encodeMessage(m);
  Result<Message> back = decodeMessage(bytes);
  EXPECT_TRUE(back.ok()) << back.error().message();
  if (!back) return T{};
  EXPECT_TRUE(std::holds_alternative<T>(back.value()));
  return std::get<T>(back.value());
}

CarSnapshot aCar() {
  CarSnapshot c;
  c.x_m = 12.5f;
  c.y_m = -3.25f;
  c.z_m = 0.5f;
  c.orientation = {0, 0, 0.6f, 0.8f};
  c.vx_mps = 30;
  c.forward_speed_mps = 30;
  c.yaw_rate_radps = 0.2f;
  c.lateral_accel_g = 0.9f;
  c.engine_rpm = 6500;
  c.gear = 4;
  c.lap_distance_m = 123.5f;
  c.laps = 2;
  c.position = 1;
  c.status = CarRaceStatus::Finished;
  c.ai = true;
  return c;
}

TEST(MessageCodec, EveryMessageSurvivesItsRoundTrip) {
  Hello h;
  h.name = "Ada Lovelace";
  h.car = "audi_r8";
  h.bot = true;
  const Hello h2 = roundTrip(h);
  EXPECT_EQ(h2.name, h.name);
  EXPECT_EQ(h2.car, h.car);
  EXPECT_TRUE(h2.bot);

  Welcome w;
  w.slot = 23;
  w.laps = 3;
  w.track = "/some/track.toml";
  w.car = "audi_r8";
  w.seed = 0x123456789abcdef0ull;
  const Welcome w2 = roundTrip(w);
  EXPECT_EQ(w2.slot, 23);
  EXPECT_EQ(w2.track, w.track);
  EXPECT_EQ(w2.seed, w.seed);

  Lobby l;
  l.entries = {{0, "A", true, false}, {5, "B", false, true}};
  l.opponents = 3;
  l.start_in_s = 42;
  const Lobby l2 = roundTrip(l);
  ASSERT_EQ(l2.entries.size(), 2u);
  EXPECT_EQ(l2.entries[1].slot, 5);
  EXPECT_TRUE(l2.entries[1].bot);
  EXPECT_TRUE(l2.entries[0].ready);
  EXPECT_EQ(l2.start_in_s, 42);

  InputBatch in;
  in.last_tick = 100;
  in.inputs = {DriverInput{-1.0f, 1.0f, 0.25f, 0.0f, true, GearRequest::Neutral}, DriverInput{0.5f, 0.0f, 1.0f, 1.0f, false, GearRequest::Up}};
  const InputBatch in2 = roundTrip(in);
  ASSERT_EQ(in2.inputs.size(), 2u);
  EXPECT_FLOAT_EQ(in2.inputs[0].steer, -1.0f);
  EXPECT_NEAR(in2.inputs[0].brake, 0.25f, 1.0 / 65535);
  EXPECT_TRUE(in2.inputs[0].handbrake);
  EXPECT_EQ(in2.inputs[0].gear, GearRequest::Neutral);
  EXPECT_NEAR(in2.inputs[1].steer, 0.5f, 1.0 / 32767);
  EXPECT_EQ(in2.inputs[1].gear, GearRequest::Up);

  Snapshot s;
  s.tick = 9000;
  s.phase = RacePhase::Chequered;
  s.input_ack = 8990;
  s.cars = {aCar(), aCar()};
  s.cars[1].position = 2;
  const Snapshot s2 = roundTrip(s);
  ASSERT_EQ(s2.cars.size(), 2u);
  EXPECT_EQ(s2.phase, RacePhase::Chequered);
  EXPECT_FLOAT_EQ(s2.cars[0].x_m, 12.5f);
  EXPECT_NEAR(s2.cars[0].orientation[2], 0.6f, 1e-4);
  EXPECT_NEAR(s2.cars[0].lateral_accel_g, 0.9f, 1e-3);
  EXPECT_EQ(s2.cars[0].gear, 4);
  EXPECT_EQ(s2.cars[0].status, CarRaceStatus::Finished);
  EXPECT_TRUE(s2.cars[0].ai);
  // 24 cars stay under one Ethernet frame's payload (1472 bytes of UDP), ENet's headers included.
  s.cars.assign(24, aCar());
  for (int i = 0; i < 24; ++i) s.cars[static_cast<std::size_t>(i)].position = static_cast<std::uint8_t>(i + 1);
  EXPECT_LT(encodeMessage(s).size(), 1400u);

  RaceClassification c;
  c.finished = true;
  ClassifiedCar a;
  a.position = 1;
  a.car = 1;
  a.name = "Winner";
  a.status = CarRaceStatus::Finished;
  a.classified = true;
  a.laps = 3;
  a.time_s = 90.125;
  a.best_lap_s = 29.5;
  a.gap_s = 0;
  ClassifiedCar b = a;
  b.position = 2;
  b.car = 0;
  b.name = "Second";
  b.gap_s.reset();
  b.laps_down = 1;
  b.laps = 2;
  b.penalty_s = 5;
  b.jump_start = true;
  c.cars = {a, b};
  c.fastest_lap = FastestLap{1, "Winner", 2, 29.5};
  c.jump_starts = 1;
  c.lights_out_s = 8.5;
  const RaceClassification c2 = roundTrip(c);
  ASSERT_EQ(c2.cars.size(), 2u);
  EXPECT_EQ(c2.cars[0].time_s, a.time_s);
  EXPECT_FALSE(c2.cars[1].gap_s.has_value());
  EXPECT_TRUE(c2.cars[1].jump_start);
  ASSERT_TRUE(c2.fastest_lap.has_value());
  EXPECT_EQ(c2.fastest_lap->time_s, 29.5);
  EXPECT_EQ(c2.lights_out_s, 8.5);
}

bool refused(const std::vector<std::uint8_t>& bytes) { return !decodeMessage(bytes).ok(); }

TEST(MessageCodec, EveryDecoderRefusesShortAndLongMessages) {
  Snapshot s;
  s.cars = {aCar()};
  RaceClassification c;
  c.finished = true;
  Hello h;
  h.name = "Ada";
  const std::vector<Message> all{h, Welcome{0, 240, 1, "t", "audi_r8", 0}, Refused{"full"}, Ready{true},
                                 Lobby{}, RaceStart{0, {"Ada"}}, InputBatch{3, {DriverInput{}}}, s, Ping{1}, Pong{1, 2}, c};
  for (const Message& m : all) {
    std::vector<std::uint8_t> bytes = encodeMessage(m);
    ASSERT_FALSE(refused(bytes)) << int(bytes[0]);
    for (std::size_t n = 0; n < bytes.size(); ++n) {
      EXPECT_TRUE(refused(std::vector<std::uint8_t>(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(n))))
          << "type " << int(bytes[0]) << " cut to " << n;
    }
    bytes.push_back(0);
    EXPECT_TRUE(refused(bytes)) << "type " << int(bytes[0]) << " with a byte more";
  }
}

TEST(MessageCodec, RefusesFieldsOutOfRange) {
  EXPECT_TRUE(refused({}));
  EXPECT_TRUE(refused({0x7f}));  // No such type.
  EXPECT_TRUE(refused({0x40, 1, 2}));  // The leaderboard's: not the race decoder's.
  Hello bad_name;
  bad_name.name = "tab\tname";
  EXPECT_TRUE(refused(encodeMessage(bad_name)));
  bad_name.name = "";
  EXPECT_TRUE(refused(encodeMessage(bad_name)));
  Hello bad_car;
  bad_car.name = "Ada";
  bad_car.car = "../../etc/passwd";
  EXPECT_TRUE(refused(encodeMessage(bad_car)));

  InputBatch none;
  none.last_tick = 5;
  EXPECT_TRUE(refused(encodeMessage(none)));  // Count 0.
  InputBatch many;
  many.last_tick = 100;
  many.inputs.assign(kMaxInputsPerMessage + 1, DriverInput{});
  EXPECT_TRUE(refused(encodeMessage(many)));
  InputBatch before_zero;
  before_zero.last_tick = 1;
  before_zero.inputs.assign(4, DriverInput{});  // Ticks -2..1.
  EXPECT_TRUE(refused(encodeMessage(before_zero)));
  InputBatch gear;
  gear.last_tick = 1;
  gear.inputs = {DriverInput{}};
  std::vector<std::uint8_t> bytes = encodeMessage(gear);
  bytes.back() = 6 << 1;  // Gear request 6: none such.
  EXPECT_TRUE(refused(bytes));
  bytes.back() = 0;
  bytes[6] = 0x00;  // Steer -32768: below the range.
  bytes[7] = 0x80;
  EXPECT_TRUE(refused(bytes));

  Snapshot s;
  s.cars = {aCar()};
  s.cars[0].position = 2;  // Of one car.
  EXPECT_TRUE(refused(encodeMessage(s)));
  s.cars[0].position = 1;
  s.cars[0].x_m = std::numeric_limits<float>::quiet_NaN();
  EXPECT_TRUE(refused(encodeMessage(s)));
  s.cars[0].x_m = 0;
  s.cars[0].orientation = {0, 0, 0, 0};
  EXPECT_TRUE(refused(encodeMessage(s)));
  s.cars[0].orientation = {0, 0, 0, 1};
  s.cars[0].forward_speed_mps = 5000;
  EXPECT_TRUE(refused(encodeMessage(s)));
  s.cars[0].forward_speed_mps = 0;
  s.cars[0].gear = 11;
  EXPECT_TRUE(refused(encodeMessage(s)));
  s.cars.assign(static_cast<std::size_t>(kMaxCars) + 1, aCar());
  EXPECT_TRUE(refused(encodeMessage(s)));

  Lobby twice;
  twice.entries = {{3, "A", false, false}, {3, "B", false, false}};
  EXPECT_TRUE(refused(encodeMessage(twice)));
  Lobby crowded;
  crowded.entries = {{0, "A", false, false}};
  crowded.opponents = kMaxCars;
  EXPECT_TRUE(refused(encodeMessage(crowded)));
  EXPECT_TRUE(refused(encodeMessage(RaceStart{1, {"Only"}})));  // Slot past the grid.
  EXPECT_TRUE(refused({0x04, 2}));  // Ready is 0 or 1.

  RaceClassification c;
  ClassifiedCar a;
  a.position = 1;
  a.name = "A";
  ClassifiedCar b = a;
  b.car = 1;  // Two cars at P1.
  c.cars = {a, b};
  EXPECT_TRUE(refused(encodeMessage(c)));
  c.cars[1].position = 2;
  c.cars[1].time_s = -1;
  EXPECT_TRUE(refused(encodeMessage(c)));
  c.cars[1].time_s.reset();
  EXPECT_FALSE(refused(encodeMessage(c)));
  c.fastest_lap = FastestLap{5, "A", 1, 30};  // Car 5 of two.
  EXPECT_TRUE(refused(encodeMessage(c)));
}

// The records' codec (assets/records/binary_codec.h) the messages are written with: its 16-bit
// and signed fields little-endian, a short read failing and every later one a no-op.
TEST(MessageCodec, TheCodecReadsItsFieldsBackAndNeverPastItsEnd) {
  codec::Writer w;
  w.u16(0x0201);
  w.i8(-5);
  w.i16(-30000);
  w.str8("abc");
  const std::string& bytes = w.bytes();
  ASSERT_EQ(bytes.size(), 2u + 1 + 2 + 4);
  EXPECT_EQ(static_cast<std::uint8_t>(bytes[0]), 1);  // Little-endian.
  codec::Reader r(bytes, "", 0);
  EXPECT_EQ(r.u16("a"), 0x0201);
  EXPECT_EQ(r.i8("b"), -5);
  EXPECT_EQ(r.i16("c"), -30000);
  EXPECT_EQ(r.str8("d"), "abc");
  EXPECT_TRUE(r.done());
  EXPECT_EQ(r.u32("past"), 0u);
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.error().key, "past");
  const std::string long_string{static_cast<char>(200), 'a'};
  codec::Reader s(long_string, "", 0);
  EXPECT_EQ(s.str8("name"), "");
  EXPECT_FALSE(s.ok());
  EXPECT_FALSE(s.done());
  // A string longer than a length byte holds is cut at 255 bytes, never wrapped.
  codec::Writer big;
  big.str8(std::string(300, 'x'));
  EXPECT_EQ(big.bytes().size(), 256u);
  EXPECT_EQ(static_cast<std::uint8_t>(big.bytes()[0]), 255);
}

TEST(ServerInputQueue, TakesEachTickOnceInOrderAndDropsTheOldestPastItsLength) {
  RaceServer::Client client;
  InputBatch a;
  a.last_tick = 8;
  for (int i = 1; i <= 8; ++i) a.inputs.push_back(DriverInput{0, static_cast<float>(i) / 100, 0, 0, false, GearRequest::None});
  RaceServer::queueInputs(client, a);
  ASSERT_EQ(client.inputs.size(), 8u);
  // The next batch repeats ticks 5..8 and adds 9..12: only the four new ones go on.
  InputBatch b;
  b.last_tick = 12;
  for (int i = 5; i <= 12; ++i) b.inputs.push_back(DriverInput{0, static_cast<float>(i) / 100, 0, 0, false, GearRequest::None});
  RaceServer::queueInputs(client, b);
  ASSERT_EQ(client.inputs.size(), 12u);
  for (std::size_t k = 0; k < 12; ++k) EXPECT_FLOAT_EQ(client.inputs[k].throttle, static_cast<float>(k + 1) / 100);
  // An old batch arriving late changes nothing.
  RaceServer::queueInputs(client, a);
  EXPECT_EQ(client.inputs.size(), 12u);
  // Past the queue's length, the oldest go: the car answers the newest hands.
  InputBatch c;
  c.last_tick = 16;
  for (int i = 13; i <= 16; ++i) c.inputs.push_back(DriverInput{0, static_cast<float>(i) / 100, 0, 0, false, GearRequest::None});
  RaceServer::queueInputs(client, c);
  ASSERT_EQ(client.inputs.size(), RaceServer::kInputQueueTicks);
  EXPECT_FLOAT_EQ(client.inputs.front().throttle, 0.05f);
  EXPECT_FLOAT_EQ(client.inputs.back().throttle, 0.16f);
}

TEST(DeadReckoning, CarriesACarAlongItsCircle) {
  CarSnapshot c;
  c.orientation = {0, 0, 0, 1};  // Heading +y.
  c.vy_mps = 20;
  c.forward_speed_mps = 20;
  // Straight on: 20 m/s for 0.5 s.
  VehicleState s = predictState(c, 0.5);
  EXPECT_NEAR(s.position.y, 10.0, 1e-9);
  EXPECT_NEAR(s.position.x, 0.0, 1e-9);
  // Turning right at 0.5 rad/s: a circle of radius v/r = 40 m about (40, 0). A quarter of it
  // (π s) ends at (40, 40), heading +x.
  c.yaw_rate_radps = 0.5f;
  s = predictState(c, 0.9);
  const double psi = 0.45;
  EXPECT_NEAR(s.position.x, 40 * (1 - std::cos(psi)), 1e-3);
  EXPECT_NEAR(s.position.y, 40 * std::sin(psi), 1e-3);
  EXPECT_NEAR(headingRad(s), psi, 1e-6);
  EXPECT_NEAR(s.velocity.x, 20 * std::sin(psi), 1e-6);
}

}  // namespace
}  // namespace redline::net

namespace redline::net {
namespace {

// The fuzzer's seeds (tests/fuzz/corpus/race_message) are messages the decoder accepts, so the
// fuzzer starts inside every decoder rather than at its first refusal.
TEST(MessageCodec, EveryFuzzSeedDecodes) {
  const std::filesystem::path dir = std::filesystem::path(REDLINE_TEST_DATA_DIR) / ".." / "fuzz" / "corpus" / "race_message";
  int seeds = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    std::ifstream in(entry.path(), std::ios::binary);
    const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const Result<Message> m = decodeMessage(bytes);
    EXPECT_TRUE(m.ok()) << entry.path() << ": " << (m ? "" : m.error().message());
    ++seeds;
  }
  EXPECT_GE(seeds, 11);
}

}  // namespace
}  // namespace redline::net
