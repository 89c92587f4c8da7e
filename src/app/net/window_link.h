#pragma once
// The window client's link to a `redline server` (docs/design.md, "LAN races"): the same
// messages as the headless client (race_client.h), pumped once a frame instead of in a loop
// of its own, so the game window keeps drawing while it waits: connect, Hello, the lobby
// (Welcome, Lobby, Ready), RaceStart, then snapshots in and inputs out, pings for the HUD,
// and the server's classification at the end.

#include <cstdint>
#include <deque>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "app/net/enet_host.h"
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

  /// ENet's events and the messages that came, at `now_s` (the caller's clock, s).
  void pump(double now_s);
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
  std::deque<DriverInput> sent_;
  double ping_ms_ = 0;
  std::vector<double> pings_ms_;
};

}  // namespace redline::net
