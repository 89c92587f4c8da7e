#include "app/net/enet_host.h"

#include <cstdlib>
#include <mutex>

namespace redline::net {

namespace {

// ENet accepts a packet of up to 32 MB from a peer, reassembled from fragments, and buffers up
// to 32 MB per peer: a hostile peer could make the host hold that much for each connection. The
// race's largest message is a 24-car snapshot (1284 bytes) or a classification (about 1.6 kB);
// the leaderboard's submissions (a lap's inputs, 9 bytes a tick: 1 MB for half an hour) fit too.
constexpr std::size_t kMaxPacketBytes = 2u << 20;
constexpr std::size_t kMaxWaitingBytes = 4u << 20;

void limitBuffers(ENetHost* host) {
  host->maximumPacketSize = kMaxPacketBytes;
  host->maximumWaitingData = kMaxWaitingBytes;
}

}  // namespace

bool ensureEnet() {
  static std::once_flag once;
  static bool ok = false;
  std::call_once(once, [] {
    ok = enet_initialize() == 0;
    if (ok) std::atexit(enet_deinitialize);
  });
  return ok;
}

Result<HostPtr> listenOn(std::uint16_t port, std::size_t peers, std::size_t channels) {
  if (!ensureEnet()) return Error{"", 0, "enet", "ENet to initialise", "enet_initialize failed"};
  ENetAddress address{};
  address.host = ENET_HOST_ANY;
  address.port = port;
  ENetHost* host = enet_host_create(&address, peers, channels, 0, 0);
  if (!host) return Error{"", 0, "--port", "a free UDP port", std::to_string(port) + " (in use, or not allowed)"};
  limitBuffers(host);
  return HostPtr(host);
}

Result<HostPtr> clientHost(std::size_t channels) {
  if (!ensureEnet()) return Error{"", 0, "enet", "ENet to initialise", "enet_initialize failed"};
  ENetHost* host = enet_host_create(nullptr, 1, channels, 0, 0);
  if (!host) return Error{"", 0, "enet", "a client socket", "enet_host_create failed"};
  limitBuffers(host);
  return HostPtr(host);
}

Result<ENetAddress> parseAddress(const std::string& host_port) {
  if (!ensureEnet()) return Error{"", 0, "enet", "ENet to initialise", "enet_initialize failed"};
  const std::size_t colon = host_port.rfind(':');
  const Error bad{"", 0, "--connect", "HOST:PORT with a port 1..65535", "'" + host_port + "'"};
  if (colon == std::string::npos || colon == 0 || colon + 1 == host_port.size()) return bad;
  const std::string port_text = host_port.substr(colon + 1);
  if (port_text.size() > 5 || port_text.find_first_not_of("0123456789") != std::string::npos) return bad;
  const int port = std::atoi(port_text.c_str());
  if (port < 1 || port > 65535) return bad;
  ENetAddress address{};
  if (enet_address_set_host(&address, host_port.substr(0, colon).c_str()) != 0) {
    return Error{"", 0, "--connect", "a host name or address that resolves", "'" + host_port.substr(0, colon) + "'"};
  }
  address.port = static_cast<std::uint16_t>(port);
  return address;
}

void keepUnreliableFlowing(ENetPeer* peer) {
  // Deceleration 0: the throttle never comes down from its start, ENET_PEER_PACKET_THROTTLE_SCALE
  // (every unreliable packet sent).
  enet_peer_throttle_configure(peer, ENET_PEER_PACKET_THROTTLE_INTERVAL, ENET_PEER_PACKET_THROTTLE_SCALE, 0);
}

void judgeSilenceOurselves(ENetPeer* peer) {
  // ENet's time differences wrap at a day (ENET_TIME_OVERFLOW), so no wait reaches these: its
  // minimum and maximum never pass, and the retry limit alone (32) drops no one without them.
  constexpr enet_uint32 kNeverMs = 0xFFFFFFFFu;
  enet_peer_timeout(peer, ENET_PEER_TIMEOUT_LIMIT, kNeverMs, kNeverMs);
}

std::size_t sendBytes(ENetPeer* peer, std::uint8_t channel, const std::vector<std::uint8_t>& bytes, bool reliable) {
  ENetPacket* packet = enet_packet_create(bytes.data(), bytes.size(), reliable ? ENET_PACKET_FLAG_RELIABLE : 0);
  if (!packet) return 0;
  if (enet_peer_send(peer, channel, packet) != 0) {
    enet_packet_destroy(packet);
    return 0;
  }
  return bytes.size();
}

}  // namespace redline::net
