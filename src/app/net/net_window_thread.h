#pragma once
// The window client's network and sim thread (docs/design.md, "LAN races"): `play --connect`'s
// link to the server and its own car's prediction, off the frame loop. Drawn at a few frames a
// second (the software rasteriser under load), a frame loop that also ran the ticks sent its
// inputs in bursts, a frame apart: the server held the last input between them (race_server.cpp
// takes one a tick or holds the last), so the prediction was corrected at most snapshots, and
// the ping read a frame long because ENet was read once a frame.
//
// Here one thread owns the ENet host (the WindowLink) and everything the ticks touch: it waits
// in ENet for the next packet or the next tick, whichever is sooner; runs each tick when its
// steady clock says it is due (TickClock, from the RaceStart's arrival), with the latest input
// the frame loop posted (InputMailbox) or the autopilot's; sends the inputs every 4 ticks and
// pings every 0.5 s as it goes; and reconciles the prediction with each snapshot as it arrives.
// The frame loop only posts its input and copies a view (NetWindowView), under one mutex.
//
// What each thread touches: the thread alone has the link, the prediction, the autopilot, the
// tick clock and its own copies of the track and car (Bullet's world refers to them). The
// mutex guards the view, the other cars' snapshots (RemoteCars: the thread adds, the frame
// reads them at its own time), the track and car handed over, and the lobby's ready; the
// mailbox has its own; `stop_` is atomic. SIGTERM and SIGINT are blocked in the thread, so
// stop_signal.h's handler runs on the frame loop's thread, which acts on it.

#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "app/net/net_window_input.h"
#include "app/net/own_car_prediction.h"
#include "app/net/remote_cars.h"
#include "app/net/window_link.h"
#include "sim/track/track.h"
#include "sim/vehicle/car_settings.h"

namespace redline::net {

/// What the thread has done with the link and the ticks, for `play --connect --json` and the tests.
struct NetThreadStats {
  std::int64_t ticks_run = 0;        ///< Ticks stepped (each with an input sent for it).
  std::int64_t ticks_skipped = 0;    ///< Ticks given up after a stall past the catch-up.
  std::int64_t input_messages = 0;   ///< InputBatch messages sent (one every 4 ticks).
  std::int64_t late_ticks = 0;       ///< Ticks run more than a tick after they were due.
  double max_late_s = 0;             ///< The latest a tick ran after it was due (s).
  std::int64_t wakes = 0;            ///< Passes of the thread's loop.
  /// What the snapshots say the server did with our inputs: the server tick less the client tick
  /// its car has reached (Snapshot::input_ack) grows by one for each tick the server held our
  /// last input for want of the next (its queue ran dry), and shrinks by one for each input it
  /// dropped (its queue was over kInputQueueTicks). Either makes a correction.
  std::int64_t server_held_ticks = 0;
  std::int64_t server_dropped_ticks = 0;
  /// Snapshots with another car within kNearM of ours, and the corrections they made: contacts
  /// are the server's alone (the prediction's world has our car only), so a correction there
  /// may be a touch rather than an input the server held or dropped.
  std::int64_t near_snapshots = 0;
  std::int64_t near_corrections = 0;
  /// The autopilot's: times it rejoined its line after the server put the car back, and of
  /// those, times the prediction was put back in neutral with it (put_back_watch.h).
  int rejoins = 0;
  int put_back_in_neutral = 0;
  static constexpr double kNearM = 5;
};

/// A consistent copy of what the frame loop draws and shows, taken under the thread's mutex.
struct NetWindowView {
  WindowLink::Phase phase = WindowLink::Phase::Connecting;
  std::string failure;
  std::optional<Welcome> welcome;
  std::optional<Lobby> lobby;
  std::optional<RaceStart> start;
  std::optional<RaceClassification> results;
  bool ready = false;     ///< The link has said ready (the server's view may lag).
  bool prepared = false;  ///< The prediction is built (the track and car handed over).
  bool placed = false;    ///< On the race's grid slot: the race is on.
  double ping_ms = 0, median_ping_ms = 0;
  /// The predicted car, to draw at `drawn.at(alpha)`.
  DrawnCar drawn;
  double alpha = 0;       ///< At the view's moment: how far past the last tick (0..1).
  PredictionStats prediction;
  NetThreadStats thread;
  /// The newest snapshot, and the server tick the lap clock counts from (-1 before lights out,
  /// -2 once the flag is taken).
  std::optional<Snapshot> latest;
  double lap_started_tick = -1;
  /// Every car at the view's moment as RemoteCars interpolates it (by grid slot), and the
  /// server tick drawn.
  std::vector<VehicleState> cars;
  double drawn_tick = 0;
};

class NetWindowThread {
 public:
  struct Options {
    bool autopilot = false;                    ///< The AI drives the predicted car and says ready.
    double interpolation_delay_s = 2.0 * 8 / 240;  ///< RemoteCars' delay: two snapshot intervals.
    double ping_every_s = 0.5;
    /// A stall catches up at most this much at once (s): the server's own rule.
    double max_catch_up_s = 0.25;
  };

  /// Starts the thread; it owns `link` from here to its end.
  NetWindowThread(WindowLink link, Options options);
  /// stop().
  ~NetWindowThread();
  NetWindowThread(const NetWindowThread&) = delete;
  NetWindowThread& operator=(const NetWindowThread&) = delete;

  /// The track and car the Welcome named, as the frame loop loaded them: the thread builds its
  /// prediction (and the autopilot's line) from these copies.
  void prepare(Track track, CarSettings car);
  /// The player's controls this frame.
  void post(const DriverInput& input) { mailbox_.post(input); }
  /// The player's say in the lobby (Enter, the button).
  void wantReady(bool ready);
  /// A copy of the thread's state at `now_s` (nowS()'s clock).
  [[nodiscard]] NetWindowView view(double now_s) const;
  /// The clock both threads read (s since the thread was made).
  [[nodiscard]] double nowS() const;
  /// Leaves the server (up to ENet's polite second) and ends the thread; idempotent.
  void stop();

 private:
  struct Own;  // The thread's alone.
  void run();
  void publish();

  const std::chrono::steady_clock::time_point t0_;
  Options options_;
  InputMailbox mailbox_;
  std::atomic<bool> stop_{false};
  std::unique_ptr<Own> own_;

  mutable std::mutex mutex_;  // Guards what follows.
  NetWindowView view_;
  std::unique_ptr<RemoteCars> remote_;
  std::optional<std::pair<Track, CarSettings>> handed_;
  bool want_ready_ = false;
  double tick_due_s_ = 0;  ///< When the last tick run was due (nowS()'s clock).

  std::thread thread_;  // Last: started once everything above is.
};

}  // namespace redline::net
