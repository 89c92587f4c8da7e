#include "input/falcon/falcon_safe_stop.h"

#include <atomic>
#include <csignal>

#include "input/falcon/falcon_protocol.h"

namespace redline::falcon {
namespace {

constexpr int kSlots = 8;
std::atomic<FtdiPort*> g_ports[kSlots];
constexpr int kSignals[] = {SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGABRT, SIGSEGV, SIGBUS, SIGFPE, SIGILL};
struct sigaction g_previous[sizeof kSignals / sizeof kSignals[0]];

// Built before any signal: encoding in the handler would be safe too, but there is no need.
const Packet g_zero = encode(HostPacket{});

// The writes in flight (SafeStopWrite), all threads' and this thread's own, and whether a
// handler is ending the process. Sequentially consistent: a writer counts itself in and then
// reads `g_stopping`, the handler sets it and then reads the count, so either the writer sees
// the stop and does not write, or the handler sees the write and waits for it.
std::atomic<bool> g_stopping{false};
std::atomic<int> g_in_flight{0};
thread_local int t_in_flight = 0;
// The wait's bound (spins of one atomic load, some tens of milliseconds): a write to the device
// takes well under a millisecond, and a crash must never hang here.
constexpr long kMaxWaitSpins = 50'000'000;

void onSignal(int sig) {
  for (std::atomic<FtdiPort*>& slot : g_ports) {
    if (FtdiPort* port = slot.load()) port->writeFromSignal(g_zero);
  }
  for (std::size_t i = 0; i < sizeof kSignals / sizeof kSignals[0]; ++i) {
    if (kSignals[i] != sig) continue;
    const struct sigaction& prev = g_previous[i];
    if ((prev.sa_flags & SA_SIGINFO) != 0 && prev.sa_sigaction != nullptr) {
      prev.sa_sigaction(sig, nullptr, nullptr);  // Someone else's (SDL's SIGTERM: a quit event): ours stays.
      return;
    }
    if (prev.sa_handler == SIG_IGN) return;
    if (prev.sa_handler != SIG_DFL && prev.sa_handler != nullptr) {
      prev.sa_handler(sig);
      return;
    }
    // The default: the process ends (or dumps core) as it would have. Other threads' writes in
    // flight finish first (not this thread's own, which this signal interrupted and which cannot
    // finish before the handler returns), then zero torque again, last.
    g_stopping.store(true);
    for (long spin = 0; g_in_flight.load() > t_in_flight && spin < kMaxWaitSpins; ++spin) {
    }
    for (std::atomic<FtdiPort*>& slot : g_ports) {
      if (FtdiPort* port = slot.load()) port->writeFromSignal(g_zero);
    }
    sigaction(sig, &prev, nullptr);
    raise(sig);
    return;
  }
}

}  // namespace

SafeStopWrite::SafeStopWrite() noexcept {
  ++t_in_flight;
  g_in_flight.fetch_add(1);
  allowed_ = !g_stopping.load();
}

SafeStopWrite::~SafeStopWrite() {
  g_in_flight.fetch_sub(1);
  --t_in_flight;
}

SafeStopGuard::SafeStopGuard(FtdiPort& port) {
  for (int i = 0; i < kSlots; ++i) {
    FtdiPort* expected = nullptr;
    if (g_ports[i].compare_exchange_strong(expected, &port)) {
      slot_ = i;
      return;
    }
  }
}

SafeStopGuard::~SafeStopGuard() {
  if (slot_ >= 0) g_ports[slot_].store(nullptr);
}

void installSafeStopHandlers() {
  // Per signal, wherever ours is not the handler now: at the first driver, and again where the
  // program (or a library, SDL at its init) has put its own since; that one is then chained.
  struct sigaction sa {};
  sa.sa_handler = onSignal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;
  for (std::size_t i = 0; i < sizeof kSignals / sizeof kSignals[0]; ++i) {
    struct sigaction now {};
    if (sigaction(kSignals[i], nullptr, &now) != 0) continue;
    if ((now.sa_flags & SA_SIGINFO) == 0 && now.sa_handler == onSignal) continue;
    g_previous[i] = now;
    sigaction(kSignals[i], &sa, nullptr);
  }
}

}  // namespace redline::falcon
