#pragma once
// The verified leaderboard's service (docs/design.md, "The verified leaderboard"): the server
// hands it every message of types 0x40-0x4F (leaderboard_messages.h) with the connection it came
// from, and sends back the reply it returns. It binds a driver's name to the connection that said
// Hello, so a lap is always stored under its own connection's name and no client can write
// another's laps; verifies each lap by re-simulating it (lap_verifier.h); commits an accepted lap
// to the records before the reply that acknowledges it exists; and limits each connection's
// message rate. Single-threaded: the server's host loop calls it.

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <span>
#include <string>
#include <thread>
#include <vector>

#include "app/net/leaderboard_messages.h"
#include "app/records/verified/lap_verifier.h"
#include "app/net/token_bucket.h"
#include "app/records/verified/records_backend.h"

namespace redline {

/// A token bucket: `burst` messages at once, refilled at `per_s` a second.
struct RateLimit {
  double burst = 10;
  double per_s = 5;
};

struct LeaderboardServiceSettings {
  /// Every message of a connection: past it, messages are dropped unanswered (a flood costs one
  /// bucket check each).
  RateLimit messages{40, 20};
  /// Laps: each costs a re-simulation. A class's laps come a minute or so apart; a burst of 5
  /// covers a client that queued a few while the server was away.
  RateLimit laps{5, 0.2};
  /// Verify laps on a thread of the service's own: handle() answers a lap with none and its
  /// reply comes out of takeReplies() once verified and stored, so a server's loop (a race at
  /// 240 Hz) never waits on a re-simulation. Off: handle() answers a lap itself (the tests).
  bool verify_in_background = false;
};

struct LeaderboardCounters {
  int accepted = 0, refused = 0, malformed = 0, rate_limited = 0, dropped = 0;
  int raced = 0;  ///< Laps stored from the race this server hosted (storeRaced).
};

class LeaderboardService {
 public:
  /// A reply to send to a connection.
  struct Reply {
    std::uint32_t client_id = 0;
    std::vector<std::uint8_t> bytes;
  };

  /// `clock_s`: seconds on any steady clock (the rate limits'); the server's, or a test's.
  LeaderboardService(LapVerifier verifier, std::unique_ptr<RecordsBackend> records,
                     std::function<double()> clock_s, LeaderboardServiceSettings settings = {});
  /// Stops the background verifier (a lap being verified is finished and stored; its reply is
  /// dropped, and laps still queued are not verified: their clients were told nothing).
  ~LeaderboardService();
  LeaderboardService(const LeaderboardService&) = delete;
  LeaderboardService& operator=(const LeaderboardService&) = delete;

  /// The reply to `message` from connection `client_id`, or none (a message dropped by the rate
  /// limit). Never throws on any bytes.
  std::optional<std::vector<std::uint8_t>> handle(std::uint32_t client_id, std::span<const std::uint8_t> message);

  /// With verify_in_background: the replies to laps verified since the last call.
  std::vector<Reply> takeReplies();

  /// The connection is gone: its name is free again (unless claimed with a key).
  void disconnected(std::uint32_t client_id);

  /// Stores a lap raced on the server that holds this board (RaceServer's RacedLapHook): the
  /// server simulated it from the client's inputs, so there is no replay to verify. Committed
  /// when this returns, as a verified lap is before its reply; any thread.
  Result<std::int64_t> storeRaced(const StoredLap& lap);

  [[nodiscard]] LeaderboardCounters counters() const;

 private:
  struct Client {
    std::string driver;  // empty until Hello
    std::optional<net::TokenBucket> messages, laps;  // full at first use
  };

  bool take(std::optional<net::TokenBucket>& bucket, const RateLimit& limit);
  board::Message hello(Client& c, std::uint32_t id, const board::Hello& m);
  std::optional<board::Message> submit(std::uint32_t id, Client& c, const board::SubmitLap& m);
  board::SubmitReply verifyAndStore(const std::string& driver, const board::SubmitLap& m);
  board::Message query(const board::QueryBoard& m);
  void verifierLoop();

  struct Pending {
    std::uint32_t client_id;
    std::string driver;
    board::SubmitLap lap;
  };

  LapVerifier verifier_;
  std::unique_ptr<RecordsBackend> records_;
  std::function<double()> clock_s_;
  LeaderboardServiceSettings settings_;
  std::map<std::uint32_t, Client> clients_;
  std::map<std::string, std::uint32_t> holders_;  // driver -> the connection holding the name
  std::map<std::string, std::string> keys_;       // driver -> the key it was claimed with
  // records_, counters_ and the verifier are shared with the background verifier.
  mutable std::mutex records_mutex_;
  LeaderboardCounters counters_;
  std::mutex queue_mutex_;
  std::condition_variable queue_wake_;
  std::deque<Pending> pending_;
  std::vector<Reply> ready_;
  bool stopping_ = false;
  std::thread verifier_thread_;
};

}  // namespace redline
