#pragma once
// SIGTERM and SIGINT for the game window (`redline play`, the menu): `kill PID` or Ctrl+C ends
// the game at once and cleanly. SDL's own handlers turn both into SDL_QUIT, the window's close
// button, which in a race opens the results screen and waits there for a key (a `kill` left the
// process running). Here the handler only notes the signal; the game loop sees it on its next
// frame, retires the player from a race (a DNF, as quitting is), and leaves the loop the way Quit
// does: the laps already stored stay stored (each is written when it is driven), changed settings
// are saved, `--record` is written, and the exit code is 0, as for `leaderboard-server`, since
// the game stopped as it was asked to and lost nothing (128 + the signal is the code of a process
// the signal killed, which this one was not).

namespace redline {

/// Installs the handlers (and tells SDL to install none of its own); call before SDL_Init.
void installStopSignals();
/// The signal that asked the game to stop (SIGTERM, SIGINT), 0 while none has.
[[nodiscard]] int stopSignal();
/// "SIGTERM", "SIGINT" (for the JSON and the log).
[[nodiscard]] const char* stopSignalName(int sig);

}  // namespace redline
