#include "app/game/stop_signal.h"

#include <SDL.h>

#include <csignal>

namespace redline {
namespace {

volatile std::sig_atomic_t g_stop_signal = 0;

// Async-signal-safe: one store to a sig_atomic_t.
extern "C" void onStopSignal(int sig) { g_stop_signal = sig; }

}  // namespace

void installStopSignals() {
  // SDL keeps a handler it finds installed, but the hint says it outright.
  SDL_SetHint(SDL_HINT_NO_SIGNAL_HANDLERS, "1");
  std::signal(SIGTERM, onStopSignal);
  std::signal(SIGINT, onStopSignal);
}

int stopSignal() { return g_stop_signal; }

const char* stopSignalName(int sig) {
  switch (sig) {
    case SIGTERM: return "SIGTERM";
    case SIGINT: return "SIGINT";
    default: return "signal";
  }
}

}  // namespace redline
