#include "input/falcon/falcon_driver.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <thread>

#include "input/falcon/sim_falcon.h"
#include "input/feedback/feedback_model.h"

namespace redline::falcon {
namespace {

SimFalconSettings loaded() {
  SimFalconSettings s;
  s.firmware_loaded = true;
  return s;
}

// The hand's path for homing (sim_falcon.h), one device cycle (1 ms) a step.
Vec3 homingSweep(int k) { return homingHandPath(k / 1000.0); }

void home(FalconDriver& d, SimFalcon& sim) {
  for (int k = 0; k < 700; ++k) {
    sim.setHand(homingSweep(k));
    ASSERT_TRUE(d.cycle());
  }
}

bool isZero(const Vec3& v) { return v.x == 0 && v.y == 0 && v.z == 0; }

TEST(FalconDriver, HomesWhenTheGripIsPulledOutAndBackThenReadsTheTruePosition) {
  SimFalconSettings ss = loaded();
  ss.start_m = {0.01, -0.005, 0.105};  // Power-on away from the centre: the counts start there.
  SimFalcon sim(ss);
  FalconDriver d(std::make_unique<SimFalconPort>(sim));
  sim.setHand(ss.start_m);
  ASSERT_TRUE(d.cycle());
  EXPECT_FALSE(d.homed());
  EXPECT_EQ(sim.leds(), kLedRed);
  EXPECT_TRUE(isZero(d.position())) << "unknown until homed: read as centred";
  d.setForce({3, 0, 0});
  ASSERT_TRUE(d.cycle());
  EXPECT_EQ(sim.commands(), (Counts{0, 0, 0})) << "no force before homing";
  home(d, sim);
  EXPECT_TRUE(d.homed());
  EXPECT_EQ(sim.homed(), kAllHomed);
  ASSERT_TRUE(d.cycle());
  EXPECT_EQ(sim.leds(), kLedGreen);
  // The driver's reading against the simulated grip (Haptic3Device's frame: z negated).
  d.setForce({});
  for (const Vec3 hand : {Vec3{0.02, 0.01, 0.12}, Vec3{-0.03, -0.02, 0.09}, Vec3{0.0, 0.03, 0.135}}) {
    sim.setHand(hand);
    for (int k = 0; k < 400; ++k) ASSERT_TRUE(d.cycle());
    const Vec3 p = sim.position(), r = d.position();
    EXPECT_NEAR(r.x, p.x - kWorkspaceCentre_m.x, 1e-4);
    EXPECT_NEAR(r.y, p.y - kWorkspaceCentre_m.y, 1e-4);
    EXPECT_NEAR(r.z, kWorkspaceCentre_m.z - p.z, 1e-4);
  }
}

TEST(FalconDriver, AHandOnTheHomingPathInDeviceTimeHomesItWithNoHelpFromTheHost) {
  // The game's simulated Falcon: no setHand from the host at all, the hand moves packet by
  // packet. It homes within the sweep plus the grip's lag, and not before the sweep has gone out.
  SimFalcon sim(loaded());
  sim.holdHandOnHomingPath();
  FalconDriver d(std::make_unique<SimFalconPort>(sim));
  int homed_at = -1;
  for (int k = 0; k < 1000 && homed_at < 0; ++k) {
    ASSERT_TRUE(d.cycle());
    if (d.homed()) homed_at = k;
  }
  ASSERT_GE(homed_at, 0) << "not homed in 1000 device cycles";
  EXPECT_GT(homed_at, 50) << "homed before the grip had moved";
}

TEST(FalconDriver, ForceSentIsTheForceTheMotorsMakeWithinOnePercent) {
  SimFalcon sim(loaded());
  FalconDriver d(std::make_unique<SimFalconPort>(sim));
  home(d, sim);
  const Vec3 want{1.5, -1.0, 2.0};  // Game frame: right, down, forward.
  d.setForce(want);
  for (int k = 0; k < 300; ++k) ASSERT_TRUE(d.cycle());
  const Vec3 f = sim.motorForce();  // Device frame: z towards the player.
  const double n = std::sqrt(want.x * want.x + want.y * want.y + want.z * want.z);
  EXPECT_NEAR(f.x, want.x, 0.01 * n);
  EXPECT_NEAR(f.y, want.y, 0.01 * n);
  EXPECT_NEAR(f.z, -want.z, 0.01 * n);
}

TEST(FalconDriver, ForceIsLimitedInMagnitudeKeepingItsDirection) {
  SimFalcon sim(loaded());
  FalconDriverSettings s;
  s.max_force_N = 2.0;
  FalconDriver d(std::make_unique<SimFalconPort>(sim), s);
  home(d, sim);
  d.setForce({30, 0, 40});  // 50 N asked: 2 N given, along (0.6, 0, 0.8).
  for (int k = 0; k < 300; ++k) ASSERT_TRUE(d.cycle());
  const Vec3 f = d.sentForce();
  EXPECT_NEAR(f.x, 1.2, 0.02);
  EXPECT_NEAR(f.z, 1.6, 0.02);
}

TEST(FalconDriver, ReportsSignSteeringRightWithGsToTheLeftPushesTheGripLeft) {
  // The report (section 2): the car turns right, its G's throw the driver left, the Falcon
  // pushes left. End to end: the feedback model, the 3-axis mapping, the driver, the firmware's
  // protocol, the kinematics and the simulated grip in a hand.
  SimFalcon sim(loaded());
  FalconDriver d(std::make_unique<SimFalconPort>(sim));
  home(d, sim);
  FeedbackSettings fs;
  fs.aligning_strength = fs.throttle_strength = fs.collision_strength = fs.rumble_strength = 0;
  FeedbackModel model(fs);
  VehicleState car;
  car.forward_speed_mps = 30;
  car.lateral_accel_g = 0.75;  // Accelerating to the right: a right-hand turn.
  const FeedbackForces& forces = model.update(car, false, 1.0 / 240);
  ASSERT_LT(forces.steer, 0);
  Haptic3Controls controls(d);
  controls.apply(forces);
  const double rest_x = sim.position().x;
  for (int k = 0; k < 500; ++k) ASSERT_TRUE(d.cycle());
  EXPECT_LT(sim.motorForce().x, -1.0) << "the motors push to the player's left (device -x)";
  EXPECT_LT(sim.position().x, rest_x - 0.005) << "the hand gives and the grip moves left";
  EXPECT_LT(controls.read().driver.steer, 0) << "and the player feels the wheel pulled left";
}

// A port that records, for each packet written, whether stop() had been called before it.
class RecordingPort final : public FtdiPort {
 public:
  RecordingPort(SimFalcon& sim, std::atomic<bool>& stop_called) : inner_(sim), stop_called_(stop_called) {}
  int write(std::span<const std::uint8_t> bytes) override {
    if (bytes.size() == kPacketBytes) {
      Packet p{};
      std::copy(bytes.begin(), bytes.end(), p.begin());
      if (const std::optional<HostPacket> h = decodeHost(p)) {
        const bool zero = h->commands == Counts{0, 0, 0};
        if (stop_called_ && !zero) ++nonzero_after_stop;
        last_zero = zero;
      }
    }
    return inner_.write(bytes);
  }
  int read(std::span<std::uint8_t> into) override { return inner_.read(into); }
  bool setBaudRate(int baud) override { return inner_.setBaudRate(baud); }
  bool setLatencyTimer(int ms) override { return inner_.setLatencyTimer(ms); }
  bool setDtr(bool h) override { return inner_.setDtr(h); }
  bool setRts(bool h) override { return inner_.setRts(h); }
  bool purge() override { return inner_.purge(); }
  bool reset() override { return inner_.reset(); }
  std::atomic<int> nonzero_after_stop{0};
  std::atomic<bool> last_zero{true};

 private:
  SimFalconPort inner_;
  std::atomic<bool>& stop_called_;
};

TEST(FalconDriver, PauseZeroesTheTorqueWithinOneDeviceCycle) {
  SimFalcon sim(loaded());
  std::atomic<bool> stop_called{false};
  auto port = std::make_unique<RecordingPort>(sim, stop_called);
  RecordingPort& rec = *port;
  FalconDriver d(std::move(port));
  home(d, sim);
  d.setForce({3, 0, 0});
  d.start();
  // Waits (no timing is asserted) until the thread's packets push.
  for (int i = 0; i < 20000 && isZero(sim.motorForce()); ++i) std::this_thread::sleep_for(std::chrono::microseconds(100));
  ASSERT_FALSE(isZero(sim.motorForce()));
  stop_called = true;
  d.stop();
  // When stop() returns the motors are off, and at most the one packet already being built
  // when it was called carried the old force.
  EXPECT_TRUE(isZero(sim.motorForce()));
  EXPECT_TRUE(rec.last_zero);
  EXPECT_LE(rec.nonzero_after_stop.load(), 1);
  const long n = sim.packets();
  for (int i = 0; i < 20000 && sim.packets() < n + 5; ++i) std::this_thread::sleep_for(std::chrono::microseconds(100));
  EXPECT_TRUE(isZero(sim.motorForce())) << "and stays off while paused";
  d.setForce({3, 0, 0});  // Driving again.
  for (int i = 0; i < 20000 && isZero(sim.motorForce()); ++i) std::this_thread::sleep_for(std::chrono::microseconds(100));
  EXPECT_FALSE(isZero(sim.motorForce()));
  d.join();
  EXPECT_TRUE(isZero(sim.motorForce())) << "the thread's end sends zero";
}

TEST(FalconDriver, DestroyingTheDriverZeroesTheTorque) {
  SimFalcon sim(loaded());
  {
    FalconDriver d(std::make_unique<SimFalconPort>(sim));
    home(d, sim);
    d.setForce({0, 0, 3});
    for (int k = 0; k < 10; ++k) ASSERT_TRUE(d.cycle());
    ASSERT_FALSE(isZero(sim.motorForce()));
  }
  EXPECT_TRUE(isZero(sim.motorForce()));
}

TEST(FalconDriver, UnplugStopsTheDriverAndReadsCentred) {
  SimFalcon sim(loaded());
  auto port = std::make_unique<SimFalconPort>(sim);
  SimFalconPort& usb = *port;
  FalconDriver d(std::move(port));
  home(d, sim);
  sim.setHand({0.03, 0, 0.11});
  for (int k = 0; k < 300; ++k) ASSERT_TRUE(d.cycle());
  ASSERT_GT(d.position().x, 0.02);
  d.setForce({2, 0, 0});
  d.start();
  usb.unplug();
  for (int i = 0; i < 20000 && !d.unplugged(); ++i) std::this_thread::sleep_for(std::chrono::microseconds(100));
  EXPECT_TRUE(d.unplugged());
  EXPECT_TRUE(isZero(d.position())) << "the car is not left steering";
  EXPECT_EQ(d.buttons(), 0);
  d.stop();  // Returns: nothing waits on a dead port.
  sim.advance(0.05);
  EXPECT_TRUE(isZero(sim.motorForce())) << "the device's watchdog, with no packets";
}

TEST(FalconDriver, AFalconThatStopsAnsweringCountsAsUnplugged) {
  SimFalcon sim(loaded());
  FalconDriverSettings s;
  s.reply_timeout_s = 0.0005;
  s.lost_cycles = 5;
  FalconDriver d(std::make_unique<SimFalconPort>(sim), s);
  ASSERT_TRUE(d.cycle());
  sim.setBaudRate(9600);  // A power cut: the firmware is gone, nothing answers.
  int cycles = 0;
  while (d.cycle() && cycles < 100) ++cycles;
  EXPECT_TRUE(d.unplugged());
  EXPECT_EQ(cycles, 4);
}

}  // namespace
}  // namespace redline::falcon
