#pragma once
// `redline server`'s race (docs/design.md, "LAN races"): an ENet host with a lobby, then one race
// simulated at the fixed tick with RaceField from its clients' DriverInputs, snapshots to every
// client, and the classification to every client at the end. Headless: no window, no files.
//
// The lobby: a client says Hello (name, car, person or bot) and is Welcomed at the lowest free
// slot, or Refused with the reason (full, race under way, wrong protocol, another car, a name
// already taken). The race starts when at least `min_clients` are in and every one is ready,
// or `start_after_s` after the first one joined, with whoever is in then (ready or not). A client that leaves the lobby frees its slot.
//
// The race: clients on the grid by slot, then `opponents` AI cars. Each tick a client's car
// takes the next of its inputs (a queue of at most kInputQueueTicks, so that a burst after a
// stall is not played late), or holds its last, or after kStarvedTicks without one is the AI's
// until they come again; a car whose client dropped (disconnected, or silent for
// silent_drop_s) is the AI's from the next tick to the end. No message names a car: a client
// drives the car of its own connection and nothing else, and only the lobby's Hello and Ready
// change anything before the race.

#include <atomic>
#include <cstdint>
#include <deque>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "app/net/enet_host.h"
#include "app/net/leaderboard_hook.h"
#include "app/net/race_messages.h"
#include "app/net/token_bucket.h"
#include "core/error.h"
#include "sim/race/race.h"
#include "sim/race/race_control.h"
#include "sim/track/track.h"
#include "sim/vehicle/car_settings.h"

namespace redline::net {

struct ServerSettings {
  std::uint16_t port = 24680;  ///< 0: any free port (tests).
  std::string track;           ///< As the clients should load it (sent in Welcome).
  std::string car = "audi_r8"; ///< The stock car every car on this server drives.
  int laps = 3;
  int opponents = 0;           ///< The server's own AI cars, after the clients.
  double start_after_s = 60;   ///< The lobby's timeout, from the first client's join (s).
  /// The race starts early, before the timeout, only once this many clients are in and every
  /// one is ready (a class that has not all joined yet is not raced by the first to be ready).
  int min_clients = 1;
  /// A snapshot every this many ticks: 8 at 240 Hz is 30 Hz, the rate a client's interpolation
  /// needs (two snapshots in its 100 ms of delay) with bytes to spare (README, "LAN races").
  int snapshot_every_ticks = 8;
  std::uint64_t seed = 0;      ///< Race control's (the lights' hold).
  /// In the lobby, a client whose reliable packets go unanswered this long is dropped (ENet's
  /// peer timeout, its minimum and maximum; ms). The lobby's Lobby message goes reliably every
  /// second, and any acknowledgement restarts ENet's count, so a live client is not dropped there.
  std::uint32_t drop_timeout_min_ms = 10000, drop_timeout_max_ms = 30000;
  /// In the race, a client none of whose messages (its inputs, 60 a second; its pings) has come
  /// for this long is dropped (s): the server's own rule, ENet's timeout being off from the
  /// race's start (enet_host.h, judgeSilenceOurselves: at 10 % loss it dropped a live client, the
  /// lossy race's failure in 1 of 16 runs). 10 s of a live client's messages all lost at 10 % is
  /// 600 in a row; its car is the AI's after 0.5 s of silence anyway (kStarvedTicks).
  double silent_drop_s = 10;
  /// After the last car's flag, race control's cool-down before the results (s): long enough
  /// for the last snapshots to show every client the flag, no longer (a LAN race has no
  /// cool-down lap to drive).
  double cooldown_s = 2;
};

struct ServerStats {
  std::int64_t ticks = 0;
  double race_wall_s = 0;            ///< Lights to the classification (s).
  double tick_cpu_mean_us = 0;       ///< The server thread's CPU per tick: step, AI, snapshots.
  double tick_cpu_max_us = 0;
  double bytes_per_client_per_s = 0; ///< ENet's bytes sent (headers included) per client, per second.
  std::size_t snapshot_bytes = 0;    ///< The last snapshot's payload (bytes).
  int clients_at_start = 0;
  std::vector<int> handed_to_ai;     ///< Grid slots whose client dropped mid-race.
  std::vector<std::int64_t> handed_to_ai_tick;  ///< The race tick at which each of those dropped.
  /// For each of those, how long it had been silent (no message of any kind) when dropped (s):
  /// near 0, the link was carrying its inputs and the drop was ENet's alone.
  std::vector<double> handed_to_ai_silent_s;
  std::int64_t malformed = 0;        ///< Messages refused by the decoder.
  std::int64_t rate_limited = 0;     ///< Messages over a client's rate.
  std::int64_t out_of_turn = 0;      ///< Well-formed but not the client's to send now.
  std::int64_t leaderboard_unhandled = 0;
  std::int64_t late_ticks = 0;       ///< Ticks stepped late by over one tick (the host was busy).
  /// Of those, ticks the host skipped, running more than 0.25 s behind the wall clock.
  std::int64_t skipped_ticks = 0;
  /// What each car did, by grid slot (RaceField's results: resets, wall hits, contacts), and for
  /// each client's car the ticks it was the AI's for want of inputs (kStarvedTicks): why a car
  /// did not finish, read after run().
  std::vector<CarRaceResult> cars;
  std::vector<std::int64_t> starved_ai_ticks;
  /// Each client's inputs as the server took them, by grid slot: the ticks its car held its
  /// last input (none waiting), the ticks never received (both copies lost: a gap in the
  /// client's ticks) and the ticks dropped from a burst (kInputQueueTicks). What its prediction
  /// could not know, read after run().
  struct InputTally {
    std::int64_t held = 0, missing = 0, dropped = 0;
  };
  std::vector<InputTally> inputs;
  /// Each car once a second of the race, by grid slot: where a car that did not finish went
  /// (the wrong way, stuck, round in circles), read after run().
  struct CarTraceSample {
    double t_s = 0;            ///< Since the race started (s).
    double race_m = 0;         ///< Race control's distance (m): laps·length + lap distance.
    double odometer_m = 0;     ///< Distance driven (m).
    double speed_mps = 0;
    /// The car's heading against the road's there: cos of the angle (1 along it, −1 the wrong way).
    double along_road = 0;
    bool wrong_way = false;    ///< TrackProgress's Wrong Way.
    int gear = 0;
  };
  std::vector<std::vector<CarTraceSample>> trace;
  /// Grid slots whose client had not confirmed the results (by ENet's acknowledgement, then its
  /// leaving) when the server left.
  std::vector<int> results_unconfirmed;
};

/// A lap a client's car completed in this server's race, the tick the field counted it.
struct RacedLap {
  int slot = 0;          ///< Grid slot, 0-based.
  std::string driver;    ///< The name the server bound to the client.
  bool bot = false;      ///< A headless client's AI (`drive --connect`), not a person at a window.
  LapRecord lap;
  int wall_hits = 0;     ///< Wall contacts during the lap.
};
/// Sees each lap a client drove itself: not the server's own AI cars', not one whose client had
/// gone, not one in which the AI drove the car for a tick for want of the client's inputs, and
/// not one with a put-back (a lap not driven, as LapRecorder's rule). The server simulated every
/// tick of it from the client's own inputs, so it needs no replay to be believed.
using RacedLapHook = std::function<void(const RacedLap&)>;

class RaceServer {
 public:
  RaceServer(const Track& track, const CarSettings& car, ServerSettings settings);
  ~RaceServer();
  RaceServer(const RaceServer&) = delete;
  RaceServer& operator=(const RaceServer&) = delete;

  /// Binds the port.
  Result<bool> open();
  [[nodiscard]] std::uint16_t port() const;
  void setLeaderboardHook(LeaderboardHook hook) { leaderboard_ = std::move(hook); }
  /// Called on the race's thread, between ticks: a slow hook delays the next tick.
  void setRacedLapHook(RacedLapHook hook) { raced_lap_ = std::move(hook); }
  /// The leaderboard's late replies and its view of connections ending (leaderboard_hook.h).
  void setLeaderboardEvents(LeaderboardReplies replies, LeaderboardGone gone) {
    leaderboard_replies_ = std::move(replies);
    leaderboard_gone_ = std::move(gone);
  }

  /// The lobby, the race, the results to every client; returns the classification. Returns
  /// early (classification not finished) when `stop` becomes true.
  RaceClassification run(const std::atomic<bool>* stop = nullptr);
  /// Read after run() returns (or from its own thread).
  [[nodiscard]] const ServerStats& stats() const { return stats_; }
  /// The race has started (any thread).
  [[nodiscard]] bool racing() const { return racing_.load(); }
  /// Each car's driver's name, by grid slot, once the race has started.
  [[nodiscard]] const std::vector<std::string>& gridNames() const { return grid_names_; }

  /// A car's client: queued inputs, rate limits. Public for the tests of its queue.
  struct Client {
    ENetPeer* peer = nullptr;
    std::uint32_t id = 0;
    int slot = -1;   ///< Lobby slot; -1 until Welcomed.
    int grid = -1;   ///< Grid slot once the race started.
    std::string name;
    bool bot = false, ready = false, gone = false;
    double last_heard_s = 0;  ///< When a message of any kind last came from it (the server's clock, s).
    std::deque<DriverInput> inputs;
    std::deque<std::uint32_t> input_ticks;  ///< The client's tick of each of `inputs`.
    std::optional<std::uint32_t> last_input_tick;
    /// The client's tick of the input that drove its car's last step (0: none yet).
    std::uint32_t applied_tick = 0;
    DriverInput held;
    int starved_ticks = 0;  ///< Ticks in a row with no input of its own waiting.
    ServerStats::InputTally tally;
    TokenBucket race_rate{150, 60}, control_rate{10, 10}, leaderboard_rate{20, 20}, byte_rate{32768, 65536};
    /// The leaderboard's bytes apart: a lap submitted with its inputs (9 bytes a tick, some
    /// 200 kB for a 90 s lap) is one message far over the race's 64 KiB; up to ENet's packet
    /// cap (enet_host.cpp, 2 MiB) at once, 1 MiB/s sustained.
    TokenBucket leaderboard_bytes{1 << 20, 2 << 20};
  };
  /// The newest inputs of a batch go on the queue, each tick once; at most this many wait.
  static constexpr std::size_t kInputQueueTicks = 12;
  /// A client with no input for this many ticks in a row (0.5 s at 240 Hz) has its car driven
  /// by the AI until its inputs come again, rather than its last input held into a wall while
  /// silent_drop_s decides whether it is gone. At 10 % loss with two copies of each tick, this
  /// is 15 messages lost in a row: about 1e-15 a tick.
  static constexpr int kStarvedTicks = 120;
  static void queueInputs(Client& client, const InputBatch& batch);
  /// What the car of `client` steps with this tick (run()'s rule, apart for its tests): the next
  /// of its queued inputs; none queued, its last held (but not its gear request: that once
  /// only), for up to kStarvedTicks in a row; past that, nullopt: the AI's until its inputs come
  /// again. Before its first input, held on the grid.
  static std::optional<DriverInput> takeInput(Client& client);

 private:
  struct Impl;
  void onReceive(Client& client, const ENetPacket& packet, std::uint8_t channel, double now_s);
  void broadcastLobby(double now_s);
  void startRace();
  double nowS() const;

  const Track* track_;
  CarSettings car_;
  ServerSettings settings_;
  HostPtr host_;
  LeaderboardHook leaderboard_;
  LeaderboardReplies leaderboard_replies_;
  LeaderboardGone leaderboard_gone_;
  RacedLapHook raced_lap_;
  std::vector<std::unique_ptr<Client>> clients_;
  std::uint32_t next_id_ = 1;
  std::optional<double> first_join_s_;
  std::atomic<bool> racing_{false};
  std::vector<std::string> grid_names_;
  ServerStats stats_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace redline::net
