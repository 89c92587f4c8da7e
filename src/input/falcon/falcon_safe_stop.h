#pragma once
// The last line of the safe stop: if the process dies on a signal (Ctrl-C, kill, a crash), every
// open Falcon is sent a zero-torque packet before the signal takes its course, so the grip is
// not left pushing with the last force. RAII covers the normal ways out (FalconDriver's
// destructor); this covers the abnormal ones that still run code. SIGKILL runs none: the
// simulated Falcon's watchdog stands for what the device does then (sim_falcon.h).
// The handler only calls FtdiPort::writeFromSignal and then hands the signal on as it was before:
// to the previous handler where there was one (SDL turns SIGINT and SIGTERM into a quit event;
// the game then quits through the destructors, and the driver keeps sending until it does), else
// to the default action, restored and raised again, so a crash still crashes.

#include "input/falcon/ftdi_port.h"

namespace redline::falcon {

/// Registers `port` for the handler while it lives (up to 8 at once; more are not covered).
class SafeStopGuard {
 public:
  explicit SafeStopGuard(FtdiPort& port);
  ~SafeStopGuard();
  SafeStopGuard(const SafeStopGuard&) = delete;
  SafeStopGuard& operator=(const SafeStopGuard&) = delete;

 private:
  int slot_ = -1;
};

/// One normal write to a Falcon, marked for the handler. Where the handler lets a signal end the
/// process (the default action), it first waits for every other thread's write in flight, then
/// sends zero torque, so that packet is the last the device gets: without the wait the driver's
/// thread could send one more force between the handler's zero and the process's end (seen once,
/// FalconCrash.KilledWithSigterm…, under ASan). Once the handler has begun, `allowed()` is false
/// and the write must not be made. Lock-free atomics only, as a handler may read them.
class SafeStopWrite {
 public:
  SafeStopWrite() noexcept;
  ~SafeStopWrite();
  SafeStopWrite(const SafeStopWrite&) = delete;
  SafeStopWrite& operator=(const SafeStopWrite&) = delete;
  [[nodiscard]] bool allowed() const noexcept { return allowed_; }

 private:
  bool allowed_ = true;
};

/// Installs the handler for SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGABRT, SIGSEGV, SIGBUS, SIGFPE
/// and SIGILL where it is not the handler already (each FalconDriver calls it), keeping the
/// handler it replaces to hand the signal on to.
void installSafeStopHandlers();

}  // namespace redline::falcon
