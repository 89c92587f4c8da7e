#pragma once
// The window client's link to a `redline server` (docs/design.md, "LAN races"): the same
// messages as the headless client (race_client.h), pumped by the window client's network
// thread (net_window_thread.h), which waits in it for the next packet or its next tick,
// whichever comes first, so the game window keeps drawing meanwhile: connect, Hello, the lobby
// (Welcome, Lobby, Ready), RaceStart, then snapshots in and inputs out, pings for the HUD,
// and the server's classification at the end.

#include <cstdint>
#include <deque>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "app/net/enet_host.h"
#include "app/net/input_batcher.h"
#include "app/net/race_messages.h"

namespace redline::net {

class WindowLink {
 public:
  enum class Phase { Connecting, Lobby, Racing, Results, Failed };

  /// Starts connecting to HOST:PORT (an Error for an address that does not parse or resolve).
  static Result<WindowLink> connect(const std::string& host_port, const std::string& name, bool bot);
  WindowLink(WindowLink&&) = default;
  WindowLink& operator=(WindowLink&&) = default;
  ~WindowLink();

  /// ENet's events and the messages that came, each stamped with `now_s()` as it is taken (the
  /// caller's clock, s), waiting up to `wait_ms` for the first: a Pong is timed when it comes,
  /// not when the caller next looks. Sends what was queued.
  void pump(const std::function<double()>& now_s, std::uint32_t wait_ms = 0);
  /// Sends what was queued (inputs, pings) now, without reading.
  void flush();
  void setReady(bool ready);
  /// Client tick `tick`'s input: sent with the 7 before it every 4 ticks (race_client.cpp's rule).
  void sendInput(std::uint32_t tick, const DriverInput& input);
  void ping(double now_s);
  /// Leaves politely (the server sees a disconnect), waiting up to a second.
  void leave();

  [[nodiscard]] Phase phase() const { return phase_; }
  [[nodiscard]] const std::string& failure() const { return failure_; }
  [[nodiscard]] const std::optional<Welcome>& welcome() const { return welcome_; }
  [[nodiscard]] const std::optional<Lobby>& lobby() const { return lobby_; }
  [[nodiscard]] const std::optional<RaceStart>& start() const { return start_; }
  /// When RaceStart arrived (the caller's clock): the client's ticks count from here.
  [[nodiscard]] double startedAtS() const { return started_at_s_; }
  [[nodiscard]] const std::optional<RaceClassification>& results() const { return results_; }
  /// Snapshots arrived since the last call, oldest first, with their arrival times.
  std::vector<std::pair<Snapshot, double>> takeSnapshots() { return std::exchange(snapshots_, {}); }
  /// The latest ping's round trip (ms), and their median so far.
  [[nodiscard]] double pingMs() const { return ping_ms_; }
  [[nodiscard]] double medianPingMs() const;
  [[nodiscard]] bool ready() const { return ready_; }
  /// The server is still connected (a pump can wait on it).
  [[nodiscard]] bool connected() const { return server_ != nullptr; }
  /// Counts the messages that change the lobby or the race (Welcome, Lobby, RaceStart, the
  /// classification, a refusal, a disconnect): a copy taken at one count is current until the next.
  [[nodiscard]] std::uint64_t version() const { return version_; }
  /// Pongs so far; InputBatch messages sent so far.
  [[nodiscard]] std::size_t pongs() const { return pings_ms_.size(); }
  [[nodiscard]] std::int64_t inputMessages() const { return input_messages_; }

 private:
  WindowLink() = default;
  void onMessage(std::span<const std::uint8_t> bytes, double now_s);
  void send(std::uint8_t channel, const std::vector<std::uint8_t>& bytes, bool reliable);

  HostPtr host_;
  ENetPeer* server_ = nullptr;
  std::string name_;
  bool bot_ = false, ready_ = false, hello_sent_ = false;
  Phase phase_ = Phase::Connecting;
  std::string failure_;
  std::optional<Welcome> welcome_;
  std::optional<Lobby> lobby_;
  std::optional<RaceStart> start_;
  std::optional<RaceClassification> results_;
  double started_at_s_ = 0, last_heard_s_ = 0;
  std::uint32_t newest_snapshot_ = 0;
  std::vector<std::pair<Snapshot, double>> snapshots_;
  InputBatcher batcher_;
  double ping_ms_ = 0;
  std::vector<double> pings_ms_;
  std::uint64_t version_ = 0;
  std::int64_t input_messages_ = 0;
};

}  // namespace redline::net
