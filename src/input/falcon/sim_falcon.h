#pragma once
// A simulated Novint Falcon behind the FTDI-facing interface, so the driver, the kinematics
// and the game's loop run end to end without the hardware (tests, `--feedback falcon-sim`).
// It plays the firmware's side of falcon_protocol.h and of the firmware load
// (falcon_firmware.h), and moves a point grip under the motors' force, the mechanism's
// damping and a hand held as a spring:
//   m dv/dt = F_motors(p) + k_hand (p_hand - p) - (c + c_hand) v,     one 1 ms step per host
//   packet (the real firmware answers each packet; the host runs it at 1 kHz),
// with F_motors = J^T tau from the commands it received (falcon_kinematics.h). No gravity: the
// hand's spring rest point stands for where the hand holds the grip. The grip stops at the
// mechanism's reach (a box 1.5 cm larger than the tested workspace).
// Encoders count from where each arm was at power-on until homing mode is asked for and the
// arm passes its index (count 0, th1 = 35 degrees); from then on they count from the index.
// The LED bits the host set are kept for tests. A watchdog zeroes the motors when no packet has
// come for `watchdog_s`; that is this simulation's assumption: whether Novint's firmware has one
// is not documented (docs/validation.md).

#include <atomic>
#include <cstdint>
#include <deque>
#include <mutex>
#include <vector>

#include "input/falcon/falcon_kinematics.h"
#include "input/falcon/falcon_protocol.h"
#include "input/falcon/ftdi_port.h"

namespace redline::falcon {

struct SimFalconSettings {
  double grip_mass_kg = 0.15;          ///< Moving mass at the grip (estimate: grip and arms).
  double damping_Nspm = 2.0;           ///< The mechanism's viscous damping (estimate).
  double hand_stiffness_Npm = 300;     ///< A relaxed hand holding the grip (0: no hand).
  double hand_damping_Nspm = 4.0;
  double step_s = 0.001;               ///< Firmware time per host packet.
  double watchdog_s = 0.02;            ///< Motors off after this long without a packet.
  bool firmware_loaded = false;        ///< Start as if the firmware were already in.
  Vec3 start_m = kWorkspaceCentre_m;   ///< Where the grip is at power-on (device frame).
};

class SimFalcon {
 public:
  explicit SimFalcon(SimFalconSettings settings = {});

  // The host's side (through SimFalconPort or a test's own transport).
  void receive(std::span<const std::uint8_t> bytes);
  /// receive() from a signal handler: skipped rather than waiting when the lock is held.
  void receiveFromSignal(std::span<const std::uint8_t> bytes) noexcept;
  /// Moves up to into.size() queued reply bytes out; returns how many.
  std::size_t take(std::span<std::uint8_t> into);
  void setBaudRate(int baud);
  void purge();

  // The world's side.
  /// Where the hand holds the grip (device frame); the spring pulls it there.
  void setHand(const Vec3& p_m);
  /// From now on the hand follows homingHandPath in the device's own time, packet by packet (the
  /// packets since power-on × step_s), rather than where setHand last put it: homing then takes
  /// the same device cycles however the host's thread is scheduled.
  void holdHandOnHomingPath();
  void setButtons(std::uint8_t bits);
  /// Time passing with no packet (the watchdog's clock; the grip keeps moving).
  void advance(double dt_s);

  // What a test can see.
  [[nodiscard]] Vec3 position() const;
  /// The force the motors put on the grip now (device frame, N): zero once stopped.
  [[nodiscard]] Vec3 motorForce() const;
  [[nodiscard]] Counts commands() const;
  [[nodiscard]] std::uint8_t leds() const;
  [[nodiscard]] bool running() const;       ///< Firmware loaded and in normal mode.
  [[nodiscard]] std::uint8_t homed() const;
  [[nodiscard]] long packets() const;
  /// Of those, how many commanded zero torque on every motor.
  [[nodiscard]] long zeroPackets() const;
  [[nodiscard]] int firmwareBytes() const;

 private:
  enum class Mode { NoFirmware, Handshake, AwaitA, Loading, Running };
  void receiveLocked(std::span<const std::uint8_t> bytes);
  void onPacket(const Packet& p);
  void step(double dt_s);
  Counts encoders() const;
  Vec3 motorForceLocked() const;

  mutable std::mutex m_;
  SimFalconSettings s_;
  Mode mode_;
  int baud_ = 0;
  std::vector<std::uint8_t> pending_;   ///< Handshake bytes not yet answered.
  std::deque<std::uint8_t> out_;
  PacketFramer framer_;
  Vec3 p_, v_, hand_;
  Angles power_on_th_{};
  Angles prev_th_{};
  Counts commands_{};
  std::uint8_t leds_ = 0, buttons_ = 0, homed_ = 0;
  bool homing_mode_ = false;
  bool hand_on_path_ = false;
  double since_packet_s_ = 0;
  long packets_ = 0, zero_packets_ = 0;
  int firmware_bytes_ = 0;
};

/// A hand that homes a Falcon as Novint asks of a player (libnifalcon's examples: the grip
/// pulled all the way out, towards the player, and pushed back in): the grip's rest point t_s
/// after the start, device frame. 4 cm out and back over kHomingSweep_s, then at the centre.
constexpr double kHomingSweep_s = 0.6;
[[nodiscard]] Vec3 homingHandPath(double t_s);

/// The FtdiPort onto a SimFalcon in this process. unplug() makes every call fail from then on,
/// as libftdi does once the USB device is gone.
class SimFalconPort final : public FtdiPort {
 public:
  explicit SimFalconPort(SimFalcon& falcon) : f_(falcon) {}
  int write(std::span<const std::uint8_t> bytes) override;
  int read(std::span<std::uint8_t> into) override;
  bool setBaudRate(int baud) override;
  bool setLatencyTimer(int) override { return !unplugged_; }
  bool setDtr(bool) override { return !unplugged_; }
  bool setRts(bool) override { return !unplugged_; }
  bool purge() override;
  bool reset() override { return !unplugged_; }
  void writeFromSignal(std::span<const std::uint8_t> bytes) noexcept override {
    if (!unplugged_) f_.receiveFromSignal(bytes);
  }
  void unplug() { unplugged_ = true; }

 private:
  SimFalcon& f_;
  std::atomic<bool> unplugged_{false};
};

}  // namespace redline::falcon
