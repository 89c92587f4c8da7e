// A game that crashes with a Falcon pushing: the driver runs in a child process talking to a
// simulated Falcon in this one over a socket (standing in for the USB cable), and the child is
// killed. A signal that runs code (SIGTERM, SIGSEGV) goes through the safe-stop handler, which
// sends zero torque before the process dies; SIGKILL runs nothing, and the device's watchdog
// is what stops the motors (the simulated one's: docs/validation.md). Under AddressSanitizer the
// SIGSEGV child prints "AddressSanitizer:DEADLYSIGNAL": ASan's handler, which ours hands on to
// with the signal's siginfo, and which then ends the process with its own exit code (or abort(),
// under abort_on_error=1), not by the signal. (Handed a null siginfo, ASan's handler faulted in
// turn and the kernel killed the child.)
#include <gtest/gtest.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cmath>
#include <ctime>

#include "input/falcon/falcon_driver.h"
#include "input/falcon/sim_falcon.h"

namespace redline::falcon {
namespace {

// The FtdiPort over a connected socket: the line settings mean nothing on it.
class SocketPort final : public FtdiPort {
 public:
  explicit SocketPort(int fd) : fd_(fd) {}
  ~SocketPort() override { ::close(fd_); }
  int write(std::span<const std::uint8_t> b) override {
    const ssize_t n = ::send(fd_, b.data(), b.size(), MSG_NOSIGNAL);
    return n < 0 ? -1 : static_cast<int>(n);
  }
  int read(std::span<std::uint8_t> into) override {
    const ssize_t n = ::recv(fd_, into.data(), into.size(), MSG_DONTWAIT);
    if (n < 0) return errno == EAGAIN || errno == EWOULDBLOCK ? 0 : -1;
    return n == 0 ? -1 : static_cast<int>(n);  // The other end gone: unplugged.
  }
  bool setBaudRate(int) override { return true; }
  bool setLatencyTimer(int) override { return true; }
  bool setDtr(bool) override { return true; }
  bool setRts(bool) override { return true; }
  bool purge() override { return true; }
  bool reset() override { return true; }
  void writeFromSignal(std::span<const std::uint8_t> b) noexcept override {
    (void)::send(fd_, b.data(), b.size(), MSG_NOSIGNAL);  // send(2) is async-signal-safe.
  }

 private:
  int fd_;
};

// Kills and reaps the child on every way out of the test.
struct Child {
  pid_t pid = -1;
  int status = 0;
  bool reaped = false;
  ~Child() {
    if (pid > 0 && !reaped) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
    }
  }
  void reap() {
    ::waitpid(pid, &status, 0);
    reaped = true;
  }
};

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kAsanHandlesSegv = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kAsanHandlesSegv = true;
#else
constexpr bool kAsanHandlesSegv = false;
#endif
#else
constexpr bool kAsanHandlesSegv = false;
#endif

Vec3 homingSweep(long packets) { return homingHandPath(static_cast<double>(packets) / 1000.0); }

// Serves the simulated Falcon on `fd` until `done` or the other end closes (returns false then).
template <class Done>
bool serve(int fd, SimFalcon& sim, Done&& done) {
  std::uint8_t buf[512];
  for (int idle = 0; idle < 20000;) {
    if (done()) return true;
    pollfd p{fd, POLLIN, 0};
    if (::poll(&p, 1, 1) <= 0) {
      sim.advance(0.001);  // No packet this millisecond: the device's time goes on.
      ++idle;
      continue;
    }
    const ssize_t n = ::recv(fd, buf, sizeof buf, 0);
    if (n <= 0) return false;
    sim.setHand(homingSweep(sim.packets()));
    sim.receive(std::span<const std::uint8_t>(buf, static_cast<std::size_t>(n)));
    const std::size_t out = sim.take(buf);
    if (out > 0) (void)::send(fd, buf, out, MSG_NOSIGNAL);
  }
  return false;
}

// A handler of the program's own, installed before the driver's (as SDL installs one for SIGTERM).
void programsOwnHandler(int) { ::_exit(7); }

// A crash reporter installed before the driver (as AddressSanitizer's is): it takes its time, as
// a stack trace does, while the driver's thread would go on pushing, and it reads the signal's
// information. It exits 9 where it got the siginfo and the context, 8 where it did not.
void slowCrashReporter(int, siginfo_t* info, void* context) {
  const timespec report{0, 40'000'000};  // 40 ms: 40 of the driver's packets.
  ::nanosleep(&report, nullptr);  // Async-signal-safe.
  ::_exit(info != nullptr && context != nullptr && info->si_signo == SIGSEGV ? 9 : 8);
}

enum class Before { Nothing, OwnHandler, CrashReporter };

void crashWith(int sig, bool expect_zero_packet, Before before = Before::Nothing) {
  const bool own_handler = before == Before::OwnHandler;
  int fds[2];
  ASSERT_EQ(::socketpair(AF_UNIX, SOCK_STREAM, 0, fds), 0);
  Child child;
  child.pid = ::fork();
  ASSERT_GE(child.pid, 0);
  if (child.pid == 0) {
    ::close(fds[0]);
    if (own_handler) ::signal(sig, programsOwnHandler);
    if (before == Before::CrashReporter) {
      struct sigaction sa {};
      sa.sa_sigaction = slowCrashReporter;
      sigemptyset(&sa.sa_mask);
      sa.sa_flags = SA_SIGINFO;
      ::sigaction(sig, &sa, nullptr);
    }
    FalconDriver d(std::make_unique<SocketPort>(fds[1]));
    d.setForce({3, 0, 2});  // Sent once homed.
    d.start();
    for (;;) ::pause();
  }
  ::close(fds[1]);
  SimFalconSettings ss;
  ss.firmware_loaded = true;
  SimFalcon sim(ss);
  long pushing_since = -1;
  const bool pushing = serve(fds[0], sim, [&] {
    const bool on = sim.motorForce().x > 1.0;
    if (on && pushing_since < 0) pushing_since = sim.packets();
    return on && sim.packets() > pushing_since + 50;
  });
  ASSERT_TRUE(pushing) << "the child's driver homed and pushed";
  const long zeros_before = sim.zeroPackets();
  ASSERT_EQ(::kill(child.pid, sig), 0);
  EXPECT_FALSE(serve(fds[0], sim, [] { return false; })) << "the child's end closes as it dies";
  ::close(fds[0]);
  child.reap();
  if (own_handler) {
    ASSERT_TRUE(WIFEXITED(child.status)) << "the program's own handler ran after ours";
    EXPECT_EQ(WEXITSTATUS(child.status), 7);
  } else if (before == Before::CrashReporter) {
    ASSERT_TRUE(WIFEXITED(child.status)) << "the crash reporter ran after ours";
    EXPECT_EQ(WEXITSTATUS(child.status), 9) << "with the signal's siginfo and context";
  } else if (kAsanHandlesSegv && sig == SIGSEGV) {
    // AddressSanitizer's handler, after ours, ends it: with its exit code, or by abort() where
    // ASAN_OPTIONS has abort_on_error=1 (as scripts/test runs it).
    const bool aborted = WIFSIGNALED(child.status) && WTERMSIG(child.status) == SIGABRT;
    const bool exited_failing = WIFEXITED(child.status) && WEXITSTATUS(child.status) != 0;
    EXPECT_TRUE(aborted || exited_failing) << "status " << child.status;
  } else {
    ASSERT_TRUE(WIFSIGNALED(child.status)) << "the handler lets the signal take its course";
    EXPECT_EQ(WTERMSIG(child.status), sig);
  }
  if (own_handler) {
    // The program goes on after its handler (SDL's posts a quit), so its driver may send again
    // before it ends: the zero packet came, not necessarily last.
    EXPECT_GT(sim.zeroPackets(), zeros_before) << "the handler's zero-torque packet";
  } else if (expect_zero_packet) {
    EXPECT_EQ(sim.commands(), (Counts{0, 0, 0})) << "the last packet zeroed the motors";
    EXPECT_EQ(sim.motorForce().x, 0.0);
  } else {
    EXPECT_EQ(sim.zeroPackets(), zeros_before) << "SIGKILL runs no handler";
    EXPECT_NE(sim.commands(), (Counts{0, 0, 0}));
    sim.advance(0.05);
    EXPECT_EQ(sim.motorForce().x, 0.0) << "the watchdog stops the motors";
  }
}

TEST(FalconCrash, KilledWithSigtermTheHandlerSendsZeroTorque) { crashWith(SIGTERM, true); }
TEST(FalconCrash, ASegfaultSendsZeroTorqueAndStillCrashes) { crashWith(SIGSEGV, true); }
TEST(FalconCrash, AProgramsOwnSigtermHandlerStillRunsAfterTheZeroTorque) {
  crashWith(SIGTERM, true, Before::OwnHandler);
}
// A crash handed to a slow handler before ours: zero torque is still the last packet.
TEST(FalconCrash, ASegfaultHandedToACrashReporterEndsOnZeroTorque) {
  crashWith(SIGSEGV, true, Before::CrashReporter);
}
TEST(FalconCrash, KilledWithSigkillTheWatchdogStopsTheMotors) { crashWith(SIGKILL, false); }

}  // namespace
}  // namespace redline::falcon
