#pragma once
// A UDP relay of the tests' own between ENet clients and a server on loopback: each datagram,
// either way, is dropped with probability `loss` (seeded, so a run's pattern of losses is the
// same every time) or delivered `delay_s` later. One thread; one upstream socket per client, so
// the server sees each client at an address of its own, as on a real network.
//
// Two faults on demand, for the tests of a peer's silence (peer_silence_test.cpp): every datagram
// carrying an ENet PING dropped (dropEnetPings: what 10 % loss does, rarely, to one ping and all
// its resends), and everything dropped either way (cut: a client that went away).

#include <arpa/inet.h>
#include <enet/protocol.h>
#include <netinet/in.h>
#include <poll.h>
#include <time.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cstddef>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <map>
#include <random>
#include <stdexcept>
#include <thread>
#include <vector>

namespace redline::test {

class LossyRelay {
 public:
  LossyRelay(std::uint16_t server_port, double loss, double delay_s, std::uint64_t seed)
      : loss_(loss), delay_(delay_s), rng_(seed) {
    server_ = loopback(server_port);
    listen_ = ::socket(AF_INET, SOCK_DGRAM, 0);
    sockaddr_in any = loopback(0);
    if (listen_ < 0 || ::bind(listen_, reinterpret_cast<sockaddr*>(&any), sizeof any) != 0) throw std::runtime_error("relay bind");
    socklen_t len = sizeof any;
    ::getsockname(listen_, reinterpret_cast<sockaddr*>(&any), &len);
    port_ = ntohs(any.sin_port);
    thread_ = std::thread([this] { loop(); });
  }
  ~LossyRelay() {
    stop_ = true;
    thread_.join();
    ::close(listen_);
    for (const auto& [key, up] : upstream_) ::close(up.fd);
  }
  LossyRelay(const LossyRelay&) = delete;
  LossyRelay& operator=(const LossyRelay&) = delete;

  [[nodiscard]] std::uint16_t port() const { return port_; }
  [[nodiscard]] std::int64_t dropped() const { return dropped_; }
  [[nodiscard]] std::int64_t delivered() const { return delivered_; }
  /// The relay thread's CPU time so far (s): what it took from the server and clients beside it.
  [[nodiscard]] double cpuS() const { return cpu_s_; }
  /// From now, every datagram (either way) with an ENet PING command in it is dropped.
  void dropEnetPings(bool on) { drop_pings_ = on; }
  /// From now, every datagram is dropped.
  void cut(bool on) { cut_ = on; }
  [[nodiscard]] std::int64_t pingsDropped() const { return pings_dropped_; }
  /// Datagrams carrying an ENet PING that came to the relay, either way (dropped or not).
  [[nodiscard]] std::int64_t pingsSeen() const { return pings_seen_; }

  /// Whether an ENet datagram carries a PING command. ENet's wire format (enet/protocol.h): a
  /// 2-byte peer id and flags, 2 bytes of sent time if its flag is set, then commands, each a
  /// fixed-size part (its header's low 4 bits say which) and, for the sends, its data's length.
  static bool carriesEnetPing(const unsigned char* d, std::size_t n) {
    if (n < 2) return false;
    const unsigned flags = (static_cast<unsigned>(d[0]) << 8 | d[1]);
    if (flags & ENET_PROTOCOL_HEADER_FLAG_COMPRESSED) return false;  // Not used by the race.
    std::size_t at = (flags & ENET_PROTOCOL_HEADER_FLAG_SENT_TIME) ? sizeof(ENetProtocolHeader) : sizeof(enet_uint16);
    auto be16 = [&](std::size_t i) { return static_cast<std::size_t>(d[i]) << 8 | d[i + 1]; };
    while (at + sizeof(ENetProtocolCommandHeader) <= n) {
      const unsigned command = d[at] & ENET_PROTOCOL_COMMAND_MASK;
      std::size_t size = 0, data = 0;
      switch (command) {
        case ENET_PROTOCOL_COMMAND_ACKNOWLEDGE: size = sizeof(ENetProtocolAcknowledge); break;
        case ENET_PROTOCOL_COMMAND_CONNECT: size = sizeof(ENetProtocolConnect); break;
        case ENET_PROTOCOL_COMMAND_VERIFY_CONNECT: size = sizeof(ENetProtocolVerifyConnect); break;
        case ENET_PROTOCOL_COMMAND_DISCONNECT: size = sizeof(ENetProtocolDisconnect); break;
        case ENET_PROTOCOL_COMMAND_PING: return true;
        case ENET_PROTOCOL_COMMAND_SEND_RELIABLE: size = sizeof(ENetProtocolSendReliable); break;
        case ENET_PROTOCOL_COMMAND_SEND_UNRELIABLE: size = sizeof(ENetProtocolSendUnreliable); break;
        case ENET_PROTOCOL_COMMAND_SEND_UNSEQUENCED: size = sizeof(ENetProtocolSendUnsequenced); break;
        case ENET_PROTOCOL_COMMAND_SEND_FRAGMENT:
        case ENET_PROTOCOL_COMMAND_SEND_UNRELIABLE_FRAGMENT: size = sizeof(ENetProtocolSendFragment); break;
        case ENET_PROTOCOL_COMMAND_BANDWIDTH_LIMIT: size = sizeof(ENetProtocolBandwidthLimit); break;
        case ENET_PROTOCOL_COMMAND_THROTTLE_CONFIGURE: size = sizeof(ENetProtocolThrottleConfigure); break;
        default: return false;
      }
      if (at + size > n) return false;
      if (command == ENET_PROTOCOL_COMMAND_SEND_RELIABLE) data = be16(at + offsetof(ENetProtocolSendReliable, dataLength));
      if (command == ENET_PROTOCOL_COMMAND_SEND_UNRELIABLE) data = be16(at + offsetof(ENetProtocolSendUnreliable, dataLength));
      if (command == ENET_PROTOCOL_COMMAND_SEND_UNSEQUENCED) data = be16(at + offsetof(ENetProtocolSendUnsequenced, dataLength));
      if (command == ENET_PROTOCOL_COMMAND_SEND_FRAGMENT || command == ENET_PROTOCOL_COMMAND_SEND_UNRELIABLE_FRAGMENT) {
        data = be16(at + offsetof(ENetProtocolSendFragment, dataLength));
      }
      at += size + data;
    }
    return false;
  }

 private:
  using Clock = std::chrono::steady_clock;
  struct Upstream {
    int fd = -1;
    sockaddr_in client{};
  };
  struct Pending {
    int from_fd;
    sockaddr_in to;
    std::vector<char> bytes;
  };

  static sockaddr_in loopback(std::uint16_t port) {
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(port);
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    return a;
  }

  void schedule(int from_fd, const sockaddr_in& to, const char* data, ssize_t n) {
    if (cut_) {
      ++dropped_;
      return;
    }
    if (carriesEnetPing(reinterpret_cast<const unsigned char*>(data), static_cast<std::size_t>(n))) {
      ++pings_seen_;
      if (drop_pings_) {
        ++pings_dropped_;
        return;
      }
    }
    if (std::uniform_real_distribution<double>(0, 1)(rng_) < loss_) {
      ++dropped_;
      return;
    }
    const auto due = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(delay_));
    queue_.emplace(due, Pending{from_fd, to, std::vector<char>(data, data + n)});
  }

  void loop() {
    char buf[65536];
    while (!stop_) {
      timespec cpu{};
      ::clock_gettime(CLOCK_THREAD_CPUTIME_ID, &cpu);
      cpu_s_ = static_cast<double>(cpu.tv_sec) + static_cast<double>(cpu.tv_nsec) * 1e-9;
      std::vector<pollfd> fds{{listen_, POLLIN, 0}};
      std::vector<std::uint64_t> keys{0};
      for (const auto& [key, up] : upstream_) {
        fds.push_back({up.fd, POLLIN, 0});
        keys.push_back(key);
      }
      // Until the next datagram is due, to the nanosecond, or 5 ms. Not poll()'s milliseconds:
      // rounded down, they made every wait under 1 ms a poll(0), and with a datagram due about
      // every millisecond (8 clients' inputs, their snapshots) the relay spun a whole core,
      // starving the server and clients it stood between on a 2-core machine.
      auto wait = std::chrono::nanoseconds(std::chrono::milliseconds(5));
      if (!queue_.empty()) {
        wait = std::clamp(std::chrono::duration_cast<std::chrono::nanoseconds>(queue_.begin()->first - Clock::now()),
                          std::chrono::nanoseconds(0), wait);
      }
      const timespec timeout{0, static_cast<long>(wait.count())};
      ::ppoll(fds.data(), fds.size(), &timeout, nullptr);
      for (std::size_t i = 0; i < fds.size(); ++i) {
        if (!(fds[i].revents & POLLIN)) continue;
        sockaddr_in from{};
        socklen_t len = sizeof from;
        const ssize_t n = ::recvfrom(fds[i].fd, buf, sizeof buf, 0, reinterpret_cast<sockaddr*>(&from), &len);
        if (n < 0) continue;
        if (i == 0) {
          const std::uint64_t key = (static_cast<std::uint64_t>(from.sin_addr.s_addr) << 16) | from.sin_port;
          auto it = upstream_.find(key);
          if (it == upstream_.end()) {
            Upstream up;
            up.fd = ::socket(AF_INET, SOCK_DGRAM, 0);
            up.client = from;
            it = upstream_.emplace(key, up).first;
          }
          schedule(it->second.fd, server_, buf, n);
        } else {
          schedule(listen_, upstream_.at(keys[i]).client, buf, n);
        }
      }
      const auto now = Clock::now();
      while (!queue_.empty() && queue_.begin()->first <= now) {
        const Pending& p = queue_.begin()->second;
        ::sendto(p.from_fd, p.bytes.data(), p.bytes.size(), 0, reinterpret_cast<const sockaddr*>(&p.to), sizeof p.to);
        ++delivered_;
        queue_.erase(queue_.begin());
      }
    }
  }

  double loss_, delay_;
  std::mt19937_64 rng_;
  sockaddr_in server_{};
  int listen_ = -1;
  std::uint16_t port_ = 0;
  std::map<std::uint64_t, Upstream> upstream_;
  std::multimap<Clock::time_point, Pending> queue_;
  std::atomic<bool> stop_{false};
  std::atomic<std::int64_t> dropped_{0}, delivered_{0}, pings_dropped_{0}, pings_seen_{0};
  std::atomic<bool> drop_pings_{false}, cut_{false};
  std::atomic<double> cpu_s_{0};
  std::thread thread_;
};

}  // namespace redline::test
