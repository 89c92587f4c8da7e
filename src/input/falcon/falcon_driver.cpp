#include "input/falcon/falcon_driver.h"

#include <chrono>
#include <cmath>

namespace redline::falcon {
namespace {

Vec3 gameToDevice(const Vec3& f) { return {f.x, f.y, -f.z}; }
Vec3 deviceToGame(const Vec3& f) { return {f.x, f.y, -f.z}; }

Vec3 limited(const Vec3& f, double max_N) {
  const double n = std::sqrt(f.x * f.x + f.y * f.y + f.z * f.z);
  if (!std::isfinite(n)) return {};
  if (n <= max_N) return f;
  const double k = max_N / n;  // Scaled as a whole: the direction is kept.
  return {f.x * k, f.y * k, f.z * k};
}

}  // namespace

FalconDriver::FalconDriver(std::unique_ptr<FtdiPort> port, FalconDriverSettings settings)
    : port_(std::move(port)), s_(settings), guard_(*port_) {
  installSafeStopHandlers();
}

FalconDriver::~FalconDriver() {
  join();
  if (!unplugged_) {
    const Packet zero = encode(HostPacket{});
    (void)port_->write(zero);
  }
}

Counts FalconDriver::commandsFor(const Vec3& p_dev, const Vec3& force_game) const {
  const std::optional<Angles> tau = armTorques(p_dev, gameToDevice(limited(force_game, s_.max_force_N)));
  return tau ? torquesToCommands(*tau) : Counts{};
}

bool FalconDriver::exchange(const HostPacket& out) {
  const Packet bytes = encode(out);
  {
    const SafeStopWrite marked;
    if (!marked.allowed()) return false;  // A signal is ending the process: its zero goes last.
    if (port_->write(bytes) != static_cast<int>(bytes.size())) {
      unplugged_ = true;
      return false;
    }
  }
  using Clock = std::chrono::steady_clock;
  const Clock::time_point end = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s_.reply_timeout_s));
  std::uint8_t buf[64];
  std::optional<DevicePacket> got;
  for (;;) {
    const int n = port_->read(buf);
    if (n < 0) {
      unplugged_ = true;
      return false;
    }
    for (const Packet& p : framer_.push(std::span<const std::uint8_t>(buf, static_cast<std::size_t>(n)))) {
      if (const std::optional<DevicePacket> d = decodeDevice(p)) got = d;
    }
    if (got || Clock::now() > end) break;
    if (n == 0) std::this_thread::sleep_for(std::chrono::microseconds(50));
  }
  if (!got) {
    if (++missed_ >= s_.lost_cycles) unplugged_ = true;
    return !unplugged_;
  }
  missed_ = 0;
  const bool all_homed = (got->homed & kAllHomed) == kAllHomed;
  Vec3 p = p_dev_;
  if (all_homed) {
    Angles th{};
    for (std::size_t i = 0; i < 3; ++i) th[i] = countToAngle(got->encoders[i]);
    if (const std::optional<Vec3> fk = forwardKinematics(th, p_dev_)) p = *fk;
  }
  std::lock_guard lock(m_);
  buttons_ = got->buttons;
  p_dev_ = p;
  homed_ = all_homed;
  return true;
}

bool FalconDriver::cycle() {
  if (unplugged_) return false;
  const long stop_seq = stop_request_.load();
  HostPacket out;
  Vec3 p, target;
  {
    std::lock_guard lock(m_);
    p = p_dev_;
    target = target_game_N_;
  }
  const bool send = homed_ && !stopped_;
  if (send) out.commands = commandsFor(p, target);
  out.homing_mode = !homed_;
  out.leds = homed_ ? kLedGreen : kLedRed;
  {
    // What the commands make at the grip, for the log: the kinematics run backwards.
    const std::optional<Vec3> f = send ? gripForce(p, commandsToTorques(out.commands)) : std::optional<Vec3>(Vec3{});
    std::lock_guard lock(m_);
    sent_game_N_ = deviceToGame(f.value_or(Vec3{}));
  }
  const bool ok = exchange(out);
  // The packet just sent was built after the stop was asked for: the stop is done.
  stop_done_ = stop_seq;
  ++cycles_;
  return ok;
}

void FalconDriver::start() {
  if (run_.exchange(true)) return;
  thread_ = std::thread([this] { loop(); });
}

void FalconDriver::loop() {
  using Clock = std::chrono::steady_clock;
  const auto period = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s_.cycle_s));
  Clock::time_point next = Clock::now();
  while (run_.load()) {
    if (!cycle()) break;
    next += period;
    const Clock::time_point now = Clock::now();
    if (next < now) next = now;  // Late (a descheduled thread): no burst of catch-up packets.
    std::this_thread::sleep_until(next);
  }
  stop_done_ = stop_request_.load();  // Unplugged: nothing more can be sent.
}

void FalconDriver::join() {
  if (!run_.exchange(false)) return;
  if (thread_.joinable()) thread_.join();
  stopped_ = true;
  if (!unplugged_) cycle();  // The last packet: zero torque.
}

Vec3 FalconDriver::position() const {
  if (unplugged_ || !homed_) return {};  // Unknown: read as centred.
  std::lock_guard lock(m_);
  return {p_dev_.x - kWorkspaceCentre_m.x, p_dev_.y - kWorkspaceCentre_m.y, kWorkspaceCentre_m.z - p_dev_.z};
}

void FalconDriver::setForce(const Vec3& force_N) {
  {
    std::lock_guard lock(m_);
    target_game_N_ = force_N;
  }
  stopped_ = false;
}

std::uint8_t FalconDriver::buttons() const {
  if (unplugged_) return 0;
  std::lock_guard lock(m_);
  return buttons_;
}

void FalconDriver::stop() {
  stopped_ = true;
  {
    std::lock_guard lock(m_);
    target_game_N_ = {};
  }
  if (!run_.load()) {
    cycle();
    return;
  }
  // The next cycle to start builds a zero packet: wait for it (a cycle is 1 ms; give up after
  // 50 when the thread has died with the port).
  const long seq = ++stop_request_;
  for (int i = 0; i < 500 && stop_done_.load() < seq && !unplugged_; ++i) {
    std::this_thread::sleep_for(std::chrono::microseconds(100));
  }
}

Vec3 FalconDriver::sentForce() const {
  std::lock_guard lock(m_);
  return sent_game_N_;
}

}  // namespace redline::falcon
