#include "app/net/window_link.h"

#include <algorithm>
#include <chrono>

#include "app/net/message_codec.h"

namespace redline::net {
namespace {
// The server silent this long (no message at all) in the lobby or the race: it is gone (s).
constexpr double kSilenceS = 15;
}  // namespace

Result<WindowLink> WindowLink::connect(const std::string& host_port, const std::string& name, bool bot) {
  const Result<ENetAddress> address = parseAddress(host_port);
  if (!address) return address.error();
  Result<HostPtr> host = clientHost(kChannelCount);
  if (!host) return host.error();
  WindowLink link;
  link.host_ = std::move(host.value());
  link.server_ = enet_host_connect(link.host_.get(), &address.value(), kChannelCount, 0);
  if (!link.server_) return Error{"", 0, "--connect", "a connection to start", "enet_host_connect failed"};
  link.name_ = name;
  link.bot_ = bot;
  return link;
}

WindowLink::~WindowLink() = default;

void WindowLink::send(std::uint8_t channel, const std::vector<std::uint8_t>& bytes, bool reliable) {
  if (server_) sendBytes(server_, channel, bytes, reliable);
}

void WindowLink::flush() {
  if (host_) enet_host_flush(host_.get());
}

void WindowLink::pump(const std::function<double()>& clock, std::uint32_t wait_ms) {
  if (!host_) return;
  if (last_heard_s_ == 0) last_heard_s_ = clock();
  ENetEvent event;
  double now_s = 0;
  while (server_ && enet_host_service(host_.get(), &event, std::exchange(wait_ms, 0)) > 0) {
    now_s = clock();
    if (event.type == ENET_EVENT_TYPE_CONNECT) {
      keepUnreliableFlowing(event.peer);
      enet_peer_timeout(event.peer, 0, 10000, 30000);  // As race_client.cpp: in the lobby; off in the race.
      Hello hello;
      hello.name = name_;
      hello.bot = bot_;
      send(kControlChannel, encodeMessage(hello), true);
      hello_sent_ = true;
      last_heard_s_ = now_s;
    } else if (event.type == ENET_EVENT_TYPE_RECEIVE) {
      onMessage(std::span<const std::uint8_t>(event.packet->data, event.packet->dataLength), now_s);
      enet_packet_destroy(event.packet);
    } else if (event.type == ENET_EVENT_TYPE_DISCONNECT) {
      server_ = nullptr;
      ++version_;
      if (phase_ != Phase::Results && phase_ != Phase::Failed) {
        phase_ = Phase::Failed;
        failure_ = hello_sent_ ? "the server disconnected" : "no server answered";
      }
    }
  }
  now_s = clock();
  if (phase_ != Phase::Results && phase_ != Phase::Failed && now_s - last_heard_s_ > kSilenceS) {
    phase_ = Phase::Failed;
    failure_ = hello_sent_ ? "the server went silent" : "no server answered";
    ++version_;
  }
  enet_host_flush(host_.get());
}

void WindowLink::onMessage(std::span<const std::uint8_t> bytes, double now_s) {
  Result<Message> m = decodeMessage(bytes);
  if (!m) return;  // Malformed: ignored, as the server ignores ours.
  last_heard_s_ = now_s;
  if (!std::holds_alternative<Snapshot>(m.value()) && !std::holds_alternative<Pong>(m.value())) ++version_;
  if (const Welcome* w = std::get_if<Welcome>(&m.value())) {
    welcome_ = *w;
    if (phase_ == Phase::Connecting) phase_ = Phase::Lobby;
  } else if (const Refused* r = std::get_if<Refused>(&m.value())) {
    phase_ = Phase::Failed;
    failure_ = "refused: " + r->reason;
  } else if (const Lobby* l = std::get_if<Lobby>(&m.value())) {
    lobby_ = *l;
  } else if (const RaceStart* rs = std::get_if<RaceStart>(&m.value())) {
    if (welcome_ && !start_) {
      start_ = *rs;
      started_at_s_ = now_s;
      // kSilenceS judges the server from here, by its messages (enet_host.h).
      if (server_) judgeSilenceOurselves(server_);
      phase_ = Phase::Racing;
    }
  } else if (const Snapshot* s = std::get_if<Snapshot>(&m.value())) {
    if (!start_ || s->cars.size() != start_->names.size()) return;
    if (newest_snapshot_ > 0 && s->tick <= newest_snapshot_) return;  // Sequenced, but a stale one is no use.
    newest_snapshot_ = s->tick;
    snapshots_.emplace_back(*s, now_s);
  } else if (const Pong* p = std::get_if<Pong>(&m.value())) {
    ping_ms_ = std::max(0.0, now_s * 1000 - static_cast<double>(p->client_ms));
    pings_ms_.push_back(ping_ms_);
  } else if (const RaceClassification* c = std::get_if<RaceClassification>(&m.value())) {
    if (c->finished || !c->cars.empty()) {
      results_ = *c;
      phase_ = Phase::Results;
    }
  }
}

void WindowLink::setReady(bool ready) {
  ready_ = ready;
  ++version_;
  send(kControlChannel, encodeMessage(Ready{ready}), true);
}

void WindowLink::sendInput(std::uint32_t tick, const DriverInput& input) {
  const std::optional<InputBatch> batch = batcher_.add(tick, input);
  if (!batch) return;
  send(kRaceChannel, encodeMessage(*batch), false);
  ++input_messages_;
}

void WindowLink::ping(double now_s) { send(kRaceChannel, encodeMessage(Ping{static_cast<std::uint32_t>(now_s * 1000)}), false); }

double WindowLink::medianPingMs() const {
  if (pings_ms_.empty()) return 0;
  std::vector<double> sorted = pings_ms_;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2), sorted.end());
  return sorted[sorted.size() / 2];
}

void WindowLink::leave() {
  if (!server_ || !host_) return;
  enet_peer_disconnect(server_, 0);
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(1);
  ENetEvent event;
  while (server_ && std::chrono::steady_clock::now() < until) {
    if (enet_host_service(host_.get(), &event, 10) > 0) {
      if (event.type == ENET_EVENT_TYPE_RECEIVE) enet_packet_destroy(event.packet);
      if (event.type == ENET_EVENT_TYPE_DISCONNECT) server_ = nullptr;
    }
  }
}

}  // namespace redline::net
