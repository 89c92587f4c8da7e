#include "input/falcon/sim_falcon.h"

#include <algorithm>
#include <cmath>

#include "input/falcon/falcon_firmware.h"

namespace redline::falcon {
namespace {

// The mechanism's reach: the tested box and 15 mm more each way (the sim's end stops).
constexpr double kStopMarginXY_m = 0.015, kStopMarginZ_m = 0.015;

Vec3 clampToReach(const Vec3& p) {
  const double hx = kWorkspaceHalfXY_m + kStopMarginXY_m, hz = kWorkspaceHalfZ_m + kStopMarginZ_m;
  const Vec3& c = kWorkspaceCentre_m;
  return {std::clamp(p.x, c.x - hx, c.x + hx), std::clamp(p.y, c.y - hx, c.y + hx), std::clamp(p.z, c.z - hz, c.z + hz)};
}

}  // namespace

Vec3 homingHandPath(double t_s) {
  const double u = std::clamp(t_s / kHomingSweep_s, 0.0, 1.0);
  return {kWorkspaceCentre_m.x, kWorkspaceCentre_m.y, kWorkspaceCentre_m.z + 0.04 * std::sin(kPi * u)};
}

SimFalcon::SimFalcon(SimFalconSettings settings)
    : s_(settings), mode_(settings.firmware_loaded ? Mode::Running : Mode::NoFirmware) {
  p_ = clampToReach(s_.start_m);
  hand_ = p_;
  power_on_th_ = inverseKinematics(p_).value_or(Angles{});
  prev_th_ = power_on_th_;
}

void SimFalcon::receive(std::span<const std::uint8_t> bytes) {
  std::lock_guard lock(m_);
  receiveLocked(bytes);
}

void SimFalcon::receiveFromSignal(std::span<const std::uint8_t> bytes) noexcept {
  std::unique_lock lock(m_, std::try_to_lock);
  if (!lock.owns_lock()) return;
  try {
    receiveLocked(bytes);
  } catch (...) {  // An allocation failing in a dying process: nothing more to do.
  }
}

void SimFalcon::receiveLocked(std::span<const std::uint8_t> bytes) {
  switch (mode_) {
    case Mode::NoFirmware: return;  // Nothing answers before the handshake.
    case Mode::Handshake:
      pending_.insert(pending_.end(), bytes.begin(), bytes.end());
      if (pending_.size() >= kBootQuery.size()) {
        if (std::equal(kBootQuery.begin(), kBootQuery.end(), pending_.begin()) && baud_ == kHandshakeBaud) {
          out_.insert(out_.end(), kBootReply.begin(), kBootReply.end());
          mode_ = Mode::AwaitA;
        }
        pending_.clear();
      }
      return;
    case Mode::AwaitA:
      if (!bytes.empty() && bytes[0] == kLoadStart && baud_ == kLoadBaud) {
        out_.insert(out_.end(), kLoadReply.begin(), kLoadReply.end());
        mode_ = Mode::Loading;
      }
      return;
    case Mode::Loading:
      out_.insert(out_.end(), bytes.begin(), bytes.end());  // The echo the loader checks.
      firmware_bytes_ += static_cast<int>(bytes.size());
      return;
    case Mode::Running:
      for (const Packet& p : framer_.push(bytes)) onPacket(p);
      return;
  }
}

std::size_t SimFalcon::take(std::span<std::uint8_t> into) {
  std::lock_guard lock(m_);
  const std::size_t n = std::min(into.size(), out_.size());
  std::copy_n(out_.begin(), n, into.begin());
  out_.erase(out_.begin(), out_.begin() + static_cast<std::ptrdiff_t>(n));
  return n;
}

void SimFalcon::setBaudRate(int baud) {
  std::lock_guard lock(m_);
  baud_ = baud;
  if (baud == kHandshakeBaud) {  // The loader starts over: the firmware is lost.
    mode_ = Mode::Handshake;
    pending_.clear();
    firmware_bytes_ = 0;
    commands_ = {};
  } else if (baud == kNormalBaud && mode_ == Mode::Loading && firmware_bytes_ > 0) {
    mode_ = Mode::Running;
    since_packet_s_ = 0;
  }
}

void SimFalcon::purge() {
  std::lock_guard lock(m_);
  out_.clear();
  pending_.clear();
}

void SimFalcon::setHand(const Vec3& p) {
  std::lock_guard lock(m_);
  hand_ = p;
}

void SimFalcon::holdHandOnHomingPath() {
  std::lock_guard lock(m_);
  hand_on_path_ = true;
}

void SimFalcon::setButtons(std::uint8_t bits) {
  std::lock_guard lock(m_);
  buttons_ = static_cast<std::uint8_t>(bits & 0x0F);
}

void SimFalcon::advance(double dt_s) {
  std::lock_guard lock(m_);
  // In steps no longer than the firmware's, so the integration is the same as with packets.
  for (double left = dt_s; left > 1e-12; left -= s_.step_s) {
    const double h = std::min(left, s_.step_s);
    since_packet_s_ += h;
    step(h);
  }
}

void SimFalcon::onPacket(const Packet& bytes) {
  const std::optional<HostPacket> h = decodeHost(bytes);
  if (!h) return;  // A garbled packet is not answered (the host's read times out).
  ++packets_;
  if (h->commands == Counts{0, 0, 0}) ++zero_packets_;
  since_packet_s_ = 0;
  commands_ = h->commands;
  leds_ = h->leds;
  homing_mode_ = h->homing_mode;
  // Where the hand is as this packet's step begins: the packets before it of device time.
  if (hand_on_path_) hand_ = homingHandPath(static_cast<double>(packets_ - 1) * s_.step_s);
  step(s_.step_s);
  DevicePacket d;
  d.encoders = encoders();
  d.buttons = buttons_;
  d.homed = homed_;
  const Packet reply = encode(d);
  out_.insert(out_.end(), reply.begin(), reply.end());
}

Vec3 SimFalcon::motorForceLocked() const {
  if (mode_ != Mode::Running || since_packet_s_ > s_.watchdog_s) return {};
  return gripForce(p_, commandsToTorques(commands_)).value_or(Vec3{});
}

void SimFalcon::step(double dt) {
  const Vec3 f = motorForceLocked();
  const double c = s_.damping_Nspm + s_.hand_damping_Nspm;
  const double k = s_.hand_stiffness_Npm;
  const Vec3 a{(f.x + k * (hand_.x - p_.x) - c * v_.x) / s_.grip_mass_kg,
               (f.y + k * (hand_.y - p_.y) - c * v_.y) / s_.grip_mass_kg,
               (f.z + k * (hand_.z - p_.z) - c * v_.z) / s_.grip_mass_kg};
  // Semi-implicit Euler: stable for sqrt(k/m) dt = 0.045 << 2.
  v_ = {v_.x + a.x * dt, v_.y + a.y * dt, v_.z + a.z * dt};
  const Vec3 next{p_.x + v_.x * dt, p_.y + v_.y * dt, p_.z + v_.z * dt};
  const Vec3 stopped = clampToReach(next);
  if (stopped.x != next.x) v_.x = 0;  // An end stop takes the speed into it.
  if (stopped.y != next.y) v_.y = 0;
  if (stopped.z != next.z) v_.z = 0;
  p_ = stopped;
  const std::optional<Angles> th = inverseKinematics(p_);
  if (!th) return;
  // Homing: in homing mode an arm passing its index (count 0) is homed from then on.
  for (std::size_t i = 0; i < 3; ++i) {
    const double index = kThetaAtZeroCount_rad;
    const bool crossed = (prev_th_[i] - index) * ((*th)[i] - index) <= 0;
    if (homing_mode_ && crossed) homed_ = static_cast<std::uint8_t>(homed_ | (1u << i));
  }
  prev_th_ = *th;
}

Counts SimFalcon::encoders() const {
  Counts c{};
  for (std::size_t i = 0; i < 3; ++i) {
    const int absolute = angleToCount(prev_th_[i]);
    const int relative = absolute - angleToCount(power_on_th_[i]);  // Counted from power-on.
    c[i] = static_cast<std::int16_t>((homed_ & (1u << i)) != 0 ? absolute : relative);
  }
  return c;
}

Vec3 SimFalcon::position() const {
  std::lock_guard lock(m_);
  return p_;
}
Vec3 SimFalcon::motorForce() const {
  std::lock_guard lock(m_);
  return motorForceLocked();
}
Counts SimFalcon::commands() const {
  std::lock_guard lock(m_);
  return commands_;
}
std::uint8_t SimFalcon::leds() const {
  std::lock_guard lock(m_);
  return leds_;
}
bool SimFalcon::running() const {
  std::lock_guard lock(m_);
  return mode_ == Mode::Running;
}
std::uint8_t SimFalcon::homed() const {
  std::lock_guard lock(m_);
  return homed_;
}
long SimFalcon::packets() const {
  std::lock_guard lock(m_);
  return packets_;
}
long SimFalcon::zeroPackets() const {
  std::lock_guard lock(m_);
  return zero_packets_;
}
int SimFalcon::firmwareBytes() const {
  std::lock_guard lock(m_);
  return firmware_bytes_;
}

int SimFalconPort::write(std::span<const std::uint8_t> bytes) {
  if (unplugged_) return -1;
  f_.receive(bytes);
  return static_cast<int>(bytes.size());
}

int SimFalconPort::read(std::span<std::uint8_t> into) {
  if (unplugged_) return -1;
  return static_cast<int>(f_.take(into));
}

bool SimFalconPort::setBaudRate(int baud) {
  if (unplugged_) return false;
  f_.setBaudRate(baud);
  return true;
}

bool SimFalconPort::purge() {
  if (unplugged_) return false;
  f_.purge();
  return true;
}

}  // namespace redline::falcon
