#include "app/net/race_server.h"

#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "app/net/car_snapshot_of.h"
#include "app/net/message_codec.h"
#include "app/net/tick_wait.h"
#include "sim/ai/difficulty.h"
#include "sim/race/race_field.h"

namespace redline::net {
namespace {

using Clock = std::chrono::steady_clock;

double threadCpuS() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_nsec) * 1e-9;
}

// A race that has run this long per lap is over whatever race control says (s): the headless
// race's own give-up (race.h's kMaxSecondsPerLap) applies to a server too.
constexpr double kGiveUpSPerLap = 600;
// The results are sent; clients get this long to receive them and leave (s). Clients leave as
// soon as they have them, so the wait is rarely long.
constexpr double kLingerS = 10;
// Meanwhile a copy of the results goes, unreliably, to each client still there this often (s).
// The reliable copy alone was not enough: ENet resends a lost reliable packet after a timeout of
// a round trip plus four of its deviations, doubled at each loss, so on a loaded machine (the
// round trip seen at a second and more, its deviation as large) 10 s held only two or three
// tries, and at 10 % loss each way (19 % a try) a client in some dozens never got them. A copy
// every 0.1 s makes 100 tries, each lost with 10 % (the client's leaving, its confirmation, is
// ENet's reliable disconnect).
constexpr double kResultsEveryS = 0.1;

}  // namespace

struct RaceServer::Impl {
  std::unique_ptr<RaceField> field;
  std::vector<Client*> by_grid;  // nullptr: the server's own AI car.
  Clock::time_point start;
};

RaceServer::RaceServer(const Track& track, const CarSettings& car, ServerSettings settings)
    : track_(&track), car_(car), settings_(std::move(settings)), impl_(std::make_unique<Impl>()) {}

RaceServer::~RaceServer() = default;

Result<bool> RaceServer::open() {
  // Room past the grid for clients that are refused: they are told why before they go.
  Result<HostPtr> host = listenOn(settings_.port, kMaxCars + 8, kChannelCount);
  if (!host) return host.error();
  host_ = std::move(host.value());
  return true;
}

std::uint16_t RaceServer::port() const { return host_ ? host_->address.port : 0; }

double RaceServer::nowS() const { return std::chrono::duration<double>(Clock::now() - impl_->start).count(); }

void RaceServer::queueInputs(Client& client, const InputBatch& batch) {
  const auto n = static_cast<std::uint32_t>(batch.inputs.size());
  for (std::uint32_t k = 0; k < n; ++k) {
    const std::uint32_t tick = batch.last_tick - (n - 1) + k;
    if (client.last_input_tick && tick <= *client.last_input_tick) continue;  // Had it (or older).
    if (client.last_input_tick) client.tally.missing += tick - *client.last_input_tick - 1;
    client.inputs.push_back(sanitized(batch.inputs[k]));
    client.input_ticks.push_back(tick);
    client.last_input_tick = tick;
  }
  // A client that stalled and sent a burst: drop its oldest, so its car answers its driver's
  // latest hands, not those of a second ago. A gear request among them goes on the oldest kept
  // (unless it has one of its own): dropped, the shift was lost, and the client's prediction
  // shifted on from a gear its car on the server was not in.
  while (client.inputs.size() > kInputQueueTicks) {
    const GearRequest gear = client.inputs.front().gear;
    ++client.tally.dropped;
    client.inputs.pop_front();
    client.input_ticks.pop_front();
    if (gear != GearRequest::None && client.inputs.front().gear == GearRequest::None) client.inputs.front().gear = gear;
  }
}

std::optional<DriverInput> RaceServer::takeInput(Client& client) {
  if (!client.inputs.empty()) {
    const DriverInput in = client.inputs.front();
    client.inputs.pop_front();
    client.applied_tick = client.input_ticks.front();
    client.input_ticks.pop_front();
    client.starved_ticks = 0;
    // Held, the hands and feet go on; a gear request is its own tick's event, once: held, an Up
    // shifted again each time the last shift ended, for as long as the inputs were late.
    client.held = in;
    client.held.gear = GearRequest::None;
    return in;
  }
  if (!client.last_input_tick) return RaceControl::holdOnGrid();  // Not heard from yet: held on its brakes.
  if (++client.starved_ticks > kStarvedTicks) return std::nullopt;
  ++client.tally.held;
  return client.held;
}

void RaceServer::broadcastLobby(double now_s) {
  Lobby lobby;
  lobby.opponents = static_cast<std::uint8_t>(settings_.opponents);
  for (const auto& c : clients_) {
    if (c->slot >= 0 && !c->gone) lobby.entries.push_back({static_cast<std::uint8_t>(c->slot), c->name, c->ready, c->bot});
  }
  std::sort(lobby.entries.begin(), lobby.entries.end(), [](const LobbyEntry& a, const LobbyEntry& b) { return a.slot < b.slot; });
  if (first_join_s_) {
    lobby.start_in_s = static_cast<std::uint16_t>(std::clamp(std::ceil(*first_join_s_ + settings_.start_after_s - now_s), 0.0, 65534.0));
  }
  const std::vector<std::uint8_t> bytes = encodeMessage(lobby);
  for (const auto& c : clients_) {
    if (c->slot >= 0 && !c->gone) sendBytes(c->peer, kControlChannel, bytes, true);
  }
}

void RaceServer::onReceive(Client& client, const ENetPacket& packet, std::uint8_t channel, double now_s) {
  const std::span<const std::uint8_t> bytes(packet.data, packet.dataLength);
  const bool leaderboard = channel == kLeaderboardChannel;
  if (!(leaderboard ? client.leaderboard_bytes : client.byte_rate).take(now_s, static_cast<double>(bytes.size()))) {
    ++stats_.rate_limited;
    return;
  }
  if (leaderboard || (!bytes.empty() && bytes[0] >= kLeaderboardFirstType && bytes[0] <= kLeaderboardLastType)) {
    if (!leaderboard || bytes.empty() || bytes[0] < kLeaderboardFirstType || bytes[0] > kLeaderboardLastType) {
      ++stats_.out_of_turn;  // The leaderboard's types on its channel only, and only its types there.
      return;
    }
    if (!client.leaderboard_rate.take(now_s)) {
      ++stats_.rate_limited;
      return;
    }
    if (!leaderboard_) {
      ++stats_.leaderboard_unhandled;
      return;
    }
    if (std::optional<std::vector<std::uint8_t>> reply = leaderboard_(client.id, bytes)) {
      sendBytes(client.peer, kLeaderboardChannel, *reply, true);
    }
    return;
  }
  TokenBucket& bucket = channel == kRaceChannel ? client.race_rate : client.control_rate;
  if (!bucket.take(now_s)) {
    ++stats_.rate_limited;
    return;
  }
  Result<Message> decoded = decodeMessage(bytes);
  if (!decoded) {
    ++stats_.malformed;
    return;
  }
  Message& m = decoded.value();
  if (const Hello* hello = std::get_if<Hello>(&m)) {
    if (client.slot >= 0) {
      ++stats_.out_of_turn;
      return;
    }
    auto refuse = [&](const std::string& reason) {
      sendBytes(client.peer, kControlChannel, encodeMessage(Refused{reason}), true);
      enet_peer_disconnect_later(client.peer, 0);
      client.gone = true;
    };
    if (hello->version != kProtocolVersion) return refuse("protocol " + std::to_string(hello->version) + ", the server speaks " + std::to_string(kProtocolVersion));
    if (racing_) return refuse("the race is under way; join the next one");
    if (!hello->car.empty() && hello->car != settings_.car) return refuse("this server races " + settings_.car + " only");
    std::vector<bool> taken(kMaxCars, false);
    for (const auto& c : clients_) {
      if (c->slot >= 0 && !c->gone) {
        taken[static_cast<std::size_t>(c->slot)] = true;
        if (c->name == hello->name) return refuse("the name " + hello->name + " is taken");
      }
    }
    const int free_slots = kMaxCars - settings_.opponents;
    int slot = -1;
    for (int s = 0; s < free_slots && slot < 0; ++s) {
      if (!taken[static_cast<std::size_t>(s)]) slot = s;
    }
    if (slot < 0) return refuse("the grid is full (" + std::to_string(free_slots) + " clients)");
    client.slot = slot;
    client.name = hello->name;
    client.bot = hello->bot;
    if (!first_join_s_) first_join_s_ = now_s;
    Welcome w;
    w.slot = static_cast<std::uint8_t>(slot);
    w.tick_hz = 240;
    w.laps = static_cast<std::uint16_t>(settings_.laps);
    w.track = settings_.track;
    w.car = settings_.car;
    w.seed = settings_.seed;
    sendBytes(client.peer, kControlChannel, encodeMessage(w), true);
    broadcastLobby(now_s);
  } else if (const Ready* ready = std::get_if<Ready>(&m)) {
    if (client.slot < 0 || racing_) {
      ++stats_.out_of_turn;
      return;
    }
    client.ready = ready->ready;
    broadcastLobby(now_s);
  } else if (const InputBatch* batch = std::get_if<InputBatch>(&m)) {
    if (client.grid < 0 || channel != kRaceChannel) {
      ++stats_.out_of_turn;
      return;
    }
    queueInputs(client, *batch);
  } else if (const Ping* ping = std::get_if<Ping>(&m)) {
    const auto tick = impl_->field ? static_cast<std::uint32_t>(impl_->field->sim().clock().count()) : 0u;
    sendBytes(client.peer, kRaceChannel, encodeMessage(Pong{ping->client_ms, tick}), false);
  } else {
    ++stats_.out_of_turn;  // A server's message from a client.
  }
}

void RaceServer::startRace() {
  racing_ = true;
  std::vector<Client*> in;
  for (const auto& c : clients_) {
    if (c->slot >= 0 && !c->gone) in.push_back(c.get());
  }
  std::sort(in.begin(), in.end(), [](const Client* a, const Client* b) { return a->slot < b->slot; });
  FieldOptions options;
  options.cars = static_cast<int>(in.size()) + settings_.opponents;
  options.laps = settings_.laps;
  options.rolling_start = false;
  options.ai = aiSettingsFor(Difficulty::Pro);
  RaceControlSettings rules;
  rules.seed = settings_.seed;
  rules.cooldown_s = settings_.cooldown_s;
  options.race_control = rules;
  impl_->by_grid.assign(static_cast<std::size_t>(options.cars), nullptr);
  for (std::size_t g = 0; g < in.size(); ++g) {
    in[g]->grid = static_cast<int>(g);
    impl_->by_grid[g] = in[g];
    options.names.push_back(in[g]->name);
    // A person's car is put back on the road only when upset, never for standing still; a
    // bot's, like the server's AI's, when stuck too (stuck_watch.h).
    options.driven_by_person.push_back(!in[g]->bot);
  }
  impl_->field = std::make_unique<RaceField>(*track_, car_, options);
  grid_names_.assign(impl_->by_grid.size(), std::string());
  // Race control names the cars past the clients (fieldName()); its classification has them all.
  const RaceClassification names = impl_->field->control()->classification();
  for (const ClassifiedCar& c : names.cars) grid_names_[static_cast<std::size_t>(c.car)] = c.name;
  stats_.clients_at_start = static_cast<int>(in.size());
  const double now = nowS();
  for (Client* c : in) {
    // From here the race judges its clients' silence itself (run()), by their messages.
    judgeSilenceOurselves(c->peer);
    c->last_heard_s = now;
    RaceStart start;
    start.your_slot = static_cast<std::uint8_t>(c->grid);
    start.names = grid_names_;
    sendBytes(c->peer, kControlChannel, encodeMessage(start), true);
  }
}

RaceClassification RaceServer::run(const std::atomic<bool>* stop) {
  impl_->start = Clock::now();
  auto stopped = [stop] { return stop && stop->load(); };
  auto clientOf = [this](ENetPeer* peer) -> Client* {
    for (const auto& c : clients_) {
      if (c->peer == peer) return c.get();
    }
    return nullptr;
  };
  bool race_over = false;
  auto dropped = [this, &race_over](Client& c) {
    if (c.gone && c.grid < 0) return;
    c.gone = true;
    if (racing_ && !race_over && c.grid >= 0) {
      stats_.handed_to_ai.push_back(c.grid);
      stats_.handed_to_ai_tick.push_back(impl_->field ? impl_->field->sim().clock().count() : 0);
      stats_.handed_to_ai_silent_s.push_back(nowS() - c.last_heard_s);
    }
  };
  // Every event due now; waits up to `wait_ms` for the first.
  auto service = [&](std::uint32_t wait_ms) {
    if (leaderboard_replies_) {
      for (auto& [id, bytes] : leaderboard_replies_()) {
        for (const auto& c : clients_) {
          if (c->id == id && c->peer) sendBytes(c->peer, kLeaderboardChannel, bytes, true);
        }
      }
    }
    ENetEvent event;
    int got = enet_host_service(host_.get(), &event, wait_ms);
    while (got > 0) {
      const double now = nowS();
      if (event.type == ENET_EVENT_TYPE_CONNECT) {
        enet_peer_timeout(event.peer, 0, settings_.drop_timeout_min_ms, settings_.drop_timeout_max_ms);
        keepUnreliableFlowing(event.peer);
        auto c = std::make_unique<Client>();
        c->peer = event.peer;
        c->id = next_id_++;
        c->last_heard_s = now;
        clients_.push_back(std::move(c));
      } else if (event.type == ENET_EVENT_TYPE_RECEIVE) {
        if (Client* c = clientOf(event.peer); c && !c->gone) {
          c->last_heard_s = now;
          onReceive(*c, *event.packet, event.channelID, now);
        }
        enet_packet_destroy(event.packet);
      } else if (event.type == ENET_EVENT_TYPE_DISCONNECT) {
        if (Client* c = clientOf(event.peer)) {
          if (leaderboard_gone_) leaderboard_gone_(c->id);
          dropped(*c);
          c->peer = nullptr;
          if (!racing_) broadcastLobby(now);
          // One that never had a car is forgotten, so that connections coming and going
          // cannot grow the list without end; a racer's stays for its car's results.
          if (c->grid < 0) {
            clients_.erase(std::find_if(clients_.begin(), clients_.end(), [c](const auto& p) { return p.get() == c; }));
          }
        }
      }
      got = enet_host_check_events(host_.get(), &event);
    }
  };

  // The lobby.
  double last_lobby_s = 0;
  while (!stopped()) {
    service(10);
    const double now = nowS();
    int in = 0, ready = 0;
    for (const auto& c : clients_) {
      if (c->slot >= 0 && !c->gone) {
        ++in;
        ready += c->ready ? 1 : 0;
      }
    }
    if (in == 0) first_join_s_.reset();  // Everyone left: the countdown waits for the next.
    if (in > 0 && ((ready == in && in >= settings_.min_clients) || now >= *first_join_s_ + settings_.start_after_s)) break;
    if (in > 0 && now - last_lobby_s >= 1) {  // The countdown, once a second.
      broadcastLobby(now);
      last_lobby_s = now;
    }
  }
  if (stopped()) return {};
  startRace();

  // The race, at the fixed tick on the wall clock.
  RaceField& field = *impl_->field;
  const double dt = 1.0 / 240.0;
  const double race_start_s = nowS();
  const std::uint64_t sent_before = host_->totalSentData;
  std::vector<DriverInput> inputs(field.cars());
  stats_.starved_ai_ticks.assign(field.cars(), 0);
  // Each car at the start of its lap in progress, for RacedLapHook's rule: the ticks the AI drove
  // it since lights out (for want of the client's inputs), its put-backs and its wall contacts.
  struct LapStart {
    std::int64_t ai_ticks = 0;
    int resets = 0, wall_hits = 0;
  };
  std::vector<LapStart> lap_start(field.cars());
  std::vector<std::int64_t> ai_ticks_racing(field.cars(), 0);
  stats_.trace.assign(field.cars(), {});
  double cpu_total_s = 0;
  std::int64_t tick = 0;
  const double give_up_s = kGiveUpSPerLap * settings_.laps;
  while (!stopped() && !field.over() && field.sim().clock().seconds() < give_up_s) {
    const double due = race_start_s + static_cast<double>(tick + 1) * dt;
    serveUntil(due, [this] { return nowS(); }, service, [] { return true; });
    const double now = nowS();
    const bool late = now - due > dt;
    if (late) ++stats_.late_ticks;
    // A host far behind (suspended, overloaded) starts again from now rather than race
    // through the backlog: the clients see a pause, not a car in fast forward.
    if (now - due > 0.25) {
      const auto caught_up = static_cast<std::int64_t>(std::floor((now - race_start_s) / dt));
      stats_.skipped_ticks += caught_up - tick;
      tick = caught_up;
      // Nor is the time this host did not look its clients' silence.
      for (Client* c : impl_->by_grid) {
        if (c) c->last_heard_s += now - due;
      }
    }
    // Silent for silent_drop_s: gone (killed, unplugged), and told so in case it can still hear.
    // Judged on a tick on time only, whose wait read the network (a late one's did not).
    for (Client* c : impl_->by_grid) {
      if (late || !c || c->gone || !c->peer || now - c->last_heard_s <= settings_.silent_drop_s) continue;
      enet_peer_disconnect_now(c->peer, 0);
      if (leaderboard_gone_) leaderboard_gone_(c->id);
      dropped(*c);
      c->peer = nullptr;
    }
    const double cpu0 = threadCpuS();
    field.observe();
    for (std::size_t i = 0; i < field.cars(); ++i) {
      Client* c = impl_->by_grid[i];
      if (!c || c->gone) {
        inputs[i] = field.aiInput(i);
      } else if (const std::optional<DriverInput> in = takeInput(*c)) {
        inputs[i] = *in;
      } else {
        inputs[i] = field.aiInput(i);
        ++stats_.starved_ai_ticks[i];
        if (field.control()->mayDrive()) ++ai_ticks_racing[i];
      }
    }
    const std::vector<std::optional<LapRecord>>& laps = field.step(inputs);
    for (std::size_t i = 0; i < field.cars(); ++i) {
      if (!laps[i]) continue;
      const CarRaceResult& so_far = field.result(i);
      const Client* c = impl_->by_grid[i];
      const LapStart& from = lap_start[i];
      if (raced_lap_ && c && !c->gone && ai_ticks_racing[i] == from.ai_ticks && so_far.resets == from.resets) {
        raced_lap_({static_cast<int>(i), c->name, c->bot, *laps[i], so_far.wall_hits - from.wall_hits});
      }
      lap_start[i] = {ai_ticks_racing[i], so_far.resets, so_far.wall_hits};
    }
    ++stats_.ticks;
    if (field.sim().clock().count() % 240 == 0) {
      for (std::size_t i = 0; i < field.cars(); ++i) {
        const VehicleState& v = field.state(i);
        const TrackProgress& p = field.progress(i);
        const Vec3& tangent = track_->centerline[p.index()].tangent;
        const Vec3 forward = forwardAxis(v);
        stats_.trace[i].push_back({field.sim().clock().seconds(), field.control()->standing(static_cast<int>(i)).distance_m,
                                   p.distanceTravelledM(), groundSpeedMps(v), forward.x * tangent.x + forward.y * tangent.y,
                                   p.wrongWay(), v.gear});
      }
    }
    ++tick;
    if (field.sim().clock().count() % settings_.snapshot_every_ticks == 0) {
      Snapshot snap;
      snap.tick = static_cast<std::uint32_t>(field.sim().clock().count());
      snap.phase = field.control()->phase();
      snap.lights_lit = static_cast<std::uint8_t>(field.control()->lightsLit());
      for (std::size_t i = 0; i < field.cars(); ++i) {
        const Client* c = impl_->by_grid[i];
        snap.cars.push_back(carSnapshotOf(field, i, !c || c->gone || c->starved_ticks > kStarvedTicks));
      }
      for (Client* c : impl_->by_grid) {
        if (!c || c->gone) continue;
        // The client's tick its car has reached: the input last taken, and a tick more for each
        // since that held it (none waiting); the window client compares its prediction there.
        snap.input_ack = c->applied_tick == 0 ? 0 : c->applied_tick + static_cast<std::uint32_t>(c->starved_ticks);
        stats_.snapshot_bytes = sendBytes(c->peer, kRaceChannel, encodeMessage(snap), false);
      }
    }
    const double cpu = threadCpuS() - cpu0;
    cpu_total_s += cpu;
    stats_.tick_cpu_max_us = std::max(stats_.tick_cpu_max_us, cpu * 1e6);
    enet_host_flush(host_.get());
  }
  stats_.race_wall_s = nowS() - race_start_s;
  stats_.tick_cpu_mean_us = stats_.ticks > 0 ? cpu_total_s / static_cast<double>(stats_.ticks) * 1e6 : 0;
  if (stats_.clients_at_start > 0 && stats_.race_wall_s > 0) {
    stats_.bytes_per_client_per_s = static_cast<double>(host_->totalSentData - sent_before) / stats_.clients_at_start / stats_.race_wall_s;
  }

  race_over = true;
  stats_.cars = field.results();
  stats_.inputs.assign(field.cars(), {});
  for (std::size_t i = 0; i < field.cars(); ++i) {
    if (const Client* c = impl_->by_grid[i]) stats_.inputs[i] = c->tally;
  }
  RaceClassification result = field.control()->classification();
  const std::vector<std::uint8_t> bytes = encodeMessage(result);
  auto waiting = [this](const auto& c) { return c->peer && !c->gone && c->grid >= 0; };
  for (const auto& c : clients_) {
    if (waiting(c)) sendBytes(c->peer, kControlChannel, bytes, true);
  }
  // Until every client has its results and has gone, or the linger is up. Not
  // enet_peer_disconnect_later: a peer waiting to disconnect takes no more packets, not even
  // the copies. The copies on the race channel, which carries nothing reliable: an unreliable
  // packet on a channel with reliable ones waits behind the reliable one before it.
  const double linger_until = nowS() + kLingerS;
  double next_copy_s = nowS() + kResultsEveryS;
  while (nowS() < linger_until && !stopped()) {
    service(10);
    if (std::none_of(clients_.begin(), clients_.end(), waiting)) break;
    if (nowS() >= next_copy_s) {
      for (const auto& c : clients_) {
        if (waiting(c)) sendBytes(c->peer, kRaceChannel, bytes, false);
      }
      enet_host_flush(host_.get());
      next_copy_s += kResultsEveryS;
    }
  }
  for (const auto& c : clients_) {
    if (!waiting(c)) continue;
    stats_.results_unconfirmed.push_back(c->grid);
    enet_peer_disconnect(c->peer, 0);  // Told, at least, that the server is going.
  }
  enet_host_flush(host_.get());
  return result;
}

}  // namespace redline::net
