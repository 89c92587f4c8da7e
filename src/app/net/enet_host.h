#pragma once
// ENet (Debian's libenet-dev) for the LAN race: the library set up once per process, a host
// that is destroyed with its owner, and a message sent as one packet.

#include <enet/enet.h>

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "core/error.h"

namespace redline::net {

struct HostDeleter {
  void operator()(ENetHost* host) const { enet_host_destroy(host); }
};
using HostPtr = std::unique_ptr<ENetHost, HostDeleter>;

/// enet_initialize() once for the process (thread-safe), enet_deinitialize() at exit.
bool ensureEnet();

/// A server host on `port` of every interface (0: a free port the system picks).
Result<HostPtr> listenOn(std::uint16_t port, std::size_t peers, std::size_t channels);
/// A client host with one peer, connecting to host:port (the connect completes in service()).
Result<HostPtr> clientHost(std::size_t channels);
/// "HOST:PORT" split and resolved; port 1..65535.
Result<ENetAddress> parseAddress(const std::string& host_port);

/// ENet's packet throttle off for `peer` (both ends): ENet drops unreliable packets at the
/// sender when it takes a lost reliable one or a slower round trip for congestion, which on a
/// lossy link (10 % lost) drops most snapshots and inputs; a race's are small and must flow.
void keepUnreliableFlowing(ENetPeer* peer);

/// ENet's own timeout off for `peer`, for a race, whose ends judge a peer gone by its messages
/// (race_server.h's silent_drop_s, race_client.h's silence_timeout_s). ENet judges by the
/// acknowledgements of its reliable commands alone, whatever else arrives, and mid-race the
/// only one either side sends is ENet's ping: one at a time, each 0.5 s after the last
/// acknowledgement, resent at an interval that doubles at each loss (R, 2R, 4R ...; R the round
/// trip plus four deviations). With a 10 s minimum and a 30 s maximum, the peer is dropped
/// when one ping and its five resends are all lost (the sixth timeout, 63 R after the first
/// send, for R of 0.16-0.97 s): at 10 % loss each way a try fails 19 % of the time, 0.19^6 =
/// 4.7e-5 a ping, and a 3-lap race of 8 clients pings some 2000 times both ways together: a
/// live client, its inputs arriving all along, dropped in about one race in ten (seen: 1 in 16).
void judgeSilenceOurselves(ENetPeer* peer);

/// `bytes` to `peer` on `channel`; reliable, or unreliable and sequenced. Returns the size sent.
std::size_t sendBytes(ENetPeer* peer, std::uint8_t channel, const std::vector<std::uint8_t>& bytes, bool reliable);

}  // namespace redline::net
