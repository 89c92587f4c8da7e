#include "app/net/race_client.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "app/cli/car_selection.h"
#include "app/net/enet_host.h"
#include "app/net/input_batcher.h"
#include "app/net/message_codec.h"
#include "app/net/own_car_prediction.h"
#include "app/net/race_car.h"
#include "app/net/put_back_watch.h"
#include "app/net/tick_wait.h"
#include "sim/ai/ai_driver.h"
#include "sim/ai/car_limits.h"
#include "sim/ai/difficulty.h"
#include "sim/ai/racing_line.h"
#include "sim/ai/speed_profile.h"
#include "sim/track/track_progress.h"

namespace redline::net {
namespace {

using Clock = std::chrono::steady_clock;
constexpr double kTickS = 1.0 / 240;
constexpr double kPingEveryS = 0.5;
// A client this far behind its tick clock (its thread starved of CPU) starts again from now
// rather than run the backlog through (s), as the server does (race_server.cpp).
constexpr double kCatchUpS = 0.25;

Error netError(const std::string& expected, const std::string& got) { return Error{"", 0, "--connect", expected, got}; }

// The AI of a car raced on a server: the field's AI (race_field.cpp) for the sim model, fed
// from its own car as predicted here (own_car_prediction.h) and the others from snapshots.
//
// Why predicted, not the last snapshot carried forward at its speed and yaw rate (dead
// reckoning, as before): the input sent now reaches the server's car half a round trip later,
// and the snapshot showing its effect comes back half a trip after that; at 300 ms of round
// trip, a car seen carried forward on constant speed and yaw rate knows nothing of the 300 ms of
// steering and throttle already sent, so the AI corrected errors it had already corrected, and
// the loop through the server oscillated: in one lap through the 10 % / 150 ms relay the bots hit
// the walls 2 to 35 times each (one was put back on the road), where on loopback they did not.
// The prediction simulates those inputs: the car the AI drives is the one the server will have
// when this tick's input arrives, corrected whenever a snapshot disagrees (contacts with other
// cars, which the local world does not hold; a stall where the server held our last input).
struct Driver {
  Track track;
  CarSettings car;
  AiDriverSettings ai = aiSettingsFor(Difficulty::Pro);
  RacingLine line;
  std::unique_ptr<AiDriver> driver;
  std::unique_ptr<OwnCarPrediction> own;
  std::unique_ptr<TrackProgress> progress;
  /// The server putting our car back on the road: the AI rejoins its line (put_back_watch.h).
  std::unique_ptr<PutBackWatch> put_back;
  /// Every other car as the last snapshot had it, and as the AI sees it this tick: carried
  /// forward along the road by the horizon its own car is (predictState), so that all the cars
  /// it judges gaps between are at the same instant. Left at the snapshot's instant, a car
  /// running beside ours at 50 m/s would seem 15 m behind (a 300 ms horizon), and the bot would
  /// turn across it.
  std::vector<TrafficCar> traffic_at_snapshot, traffic;
};

}  // namespace

Result<ClientOutcome> RaceClient::run(const std::atomic<bool>* stop) {
  const Result<ENetAddress> address = parseAddress(settings_.connect);
  if (!address) return address.error();
  Result<HostPtr> host_result = clientHost(kChannelCount);
  if (!host_result) return host_result.error();
  HostPtr host = std::move(host_result.value());
  ENetPeer* server = enet_host_connect(host.get(), &address.value(), kChannelCount, 0);
  if (!server) return netError("a connection to start", "enet_host_connect failed");
  auto stopped = [stop] { return stop && stop->load(); };
  const Clock::time_point t0 = Clock::now();
  auto nowS = [t0] { return std::chrono::duration<double>(Clock::now() - t0).count(); };

  ClientOutcome out;
  out.name = settings_.name;
  std::optional<Welcome> welcome;
  std::optional<RaceStart> start;
  std::optional<Snapshot> latest;
  double latest_at_s = 0, last_heard_s = 0;
  std::optional<RaceClassification> result;
  std::optional<Error> failure;
  bool connected = false;
  std::vector<double> pings_ms;
  std::unique_ptr<Driver> d;

  auto onMessage = [&](std::span<const std::uint8_t> bytes, double now) {
    Result<Message> m = decodeMessage(bytes);
    if (!m) return;  // A malformed message from the server is ignored, as the server ignores ours.
    last_heard_s = now;
    if (const Welcome* w = std::get_if<Welcome>(&m.value())) {
      welcome = *w;
    } else if (const Refused* r = std::get_if<Refused>(&m.value())) {
      failure = netError("a place in the race", "refused: " + r->reason);
    } else if (const RaceStart* rs = std::get_if<RaceStart>(&m.value())) {
      if (welcome && !start) {
        start = *rs;
        // From here the race loop's silence_timeout_s judges whether the server is gone, by its
        // messages: ENet's timeout watches its pings alone (enet_host.h).
        if (server) judgeSilenceOurselves(server);
      }
    } else if (const Snapshot* s = std::get_if<Snapshot>(&m.value())) {
      if (!start || s->cars.size() != start->names.size()) return;
      if (latest && s->tick <= latest->tick) return;  // Sequenced, but a stale one is no use.
      latest = *s;
      latest_at_s = now;
      ++out.snapshots;
      const CarSnapshot& mine = s->cars[static_cast<std::size_t>(start->your_slot)];
      if (d && d->own && s->input_ack > 0) d->own->reconcile(s->input_ack, mine);
      if (d) {
        // Put back on the road in neutral (put_back_watch.h's second sign): the prediction too.
        if (std::optional<Pose> at = d->put_back->onSnapshot(s->tick, s->phase, mine, d->own->state().gear)) d->own->placeAt(*at);
      }
      if (d && d->progress) {
        // Every other car as the AI's traffic rules see it, once per snapshot.
        d->traffic_at_snapshot.clear();
        for (std::size_t j = 0; j < s->cars.size(); ++j) {
          if (static_cast<int>(j) == start->your_slot) continue;
          const CarSnapshot& c = s->cars[j];
          const Vec3 p{c.x_m, c.y_m, c.z_m};
          d->traffic_at_snapshot.push_back(
              {c.lap_distance_m, d->track.centerline.lateralOffset(d->track.centerline.nearest(p), p), c.forward_speed_mps});
        }
      }
    } else if (const Pong* p = std::get_if<Pong>(&m.value())) {
      const double sent_ms = static_cast<double>(p->client_ms);
      pings_ms.push_back(std::max(0.0, now * 1000 - sent_ms));
    } else if (const RaceClassification* c = std::get_if<RaceClassification>(&m.value())) {
      if (c->finished || c->cars.size() > 0) result = *c;
    }
  };
  auto service = [&](std::uint32_t wait_ms) {
    ENetEvent event;
    int got = enet_host_service(host.get(), &event, wait_ms);
    while (got > 0) {
      if (event.type == ENET_EVENT_TYPE_CONNECT) {
        connected = true;
        keepUnreliableFlowing(event.peer);
        // As lenient as the server's in the lobby (race_server.h); off once the race starts.
        enet_peer_timeout(event.peer, 0, 10000, 30000);
      } else if (event.type == ENET_EVENT_TYPE_RECEIVE) {
        onMessage(std::span<const std::uint8_t>(event.packet->data, event.packet->dataLength), nowS());
        enet_packet_destroy(event.packet);
      } else if (event.type == ENET_EVENT_TYPE_DISCONNECT) {
        if (!result && !failure) failure = netError("the server to stay until the results", "it disconnected");
        connected = false;
        server = nullptr;
      }
      if (!server) break;
      got = enet_host_check_events(host.get(), &event);
    }
  };

  while (!connected && !failure && nowS() < settings_.connect_timeout_s && !stopped()) service(20);
  if (stopped()) return netError("a race", "stopped");
  if (!connected) return netError("a server answering at " + settings_.connect, "no answer in " + std::to_string(static_cast<int>(settings_.connect_timeout_s)) + " s");
  Hello hello;
  hello.name = settings_.name;
  hello.bot = true;
  sendBytes(server, kControlChannel, encodeMessage(hello), true);
  last_heard_s = nowS();

  // The lobby: Welcome, then ready at once (a bot has nothing to wait for), then the start.
  bool said_ready = false;
  while (!start && !failure && server && !stopped()) {
    service(20);
    if (welcome && !said_ready) {
      CommonOptions o;
      o.car = welcome->car;
      Result<CarSettings> car = loadSelectedCar(o);
      if (!car) return Error{"", 0, "welcome.car", "a car this machine has", car.error().message()};
      Result<Track> track = loadSelectedTrack(welcome->track);
      if (!track) return Error{"", 0, "welcome.track", "a track this machine has", track.error().message()};
      d = std::make_unique<Driver>();
      d->track = std::move(track.value());
      d->car = car.value();
      const Centerline& c = d->track.centerline;
      d->line = d->ai.minimum_curvature_line ? computeRacingLine(c, d->ai.edge_margin_m) : shortestPathLine(c, d->ai.edge_margin_m);
      fillSpeedProfile(d->line, carLimits(d->car, VehicleModel::Sim, d->ai.grip_margin));
      d->driver = std::make_unique<AiDriver>(c, d->line, d->car, d->ai);
      // The car as the server makes it for a bot (race_car.h), on our lobby slot's grid place.
      d->own = std::make_unique<OwnCarPrediction>(d->track, raceCarFor(d->car, false, d->ai), d->track.gridPose(welcome->slot),
                                                  welcome->tick_hz);
      d->put_back = std::make_unique<PutBackWatch>(d->track, 1.0 / welcome->tick_hz);
      out.track = d->track.name;
      sendBytes(server, kControlChannel, encodeMessage(Ready{true}), true);
      said_ready = true;
    }
  }
  if (failure) return *failure;
  if (stopped() || !start) return netError("a race", "stopped before the start");
  out.grid = start->your_slot;
  // The grid's slot is the lobby's order: another where a client before us left the lobby.
  if (start->your_slot != welcome->slot) d->own->placeAt(d->track.gridPose(start->your_slot));

  // The race: a tick of our own every 1/240 s from the start's arrival.
  const double race_t0 = nowS();
  InputBatcher batcher;  // Every tick sent twice (input_batcher.h).
  std::uint32_t tick = 0;
  double next_ping_s = race_t0;
  while (!result && !failure && server && !stopped()) {
    double due = race_t0 + static_cast<double>(tick + 1) * kTickS;
    double now = nowS();
    // Behind, ENet is still read once a tick: before, a client behind ran its backlog of ticks
    // without a look at the network, and one starved for long enough (load 25 on 2 cores) never
    // caught up, read nothing, acknowledged nothing, and ENet or its silence timeout ended its
    // race ("none for 15 s", "the server disconnected").
    if (now >= due) service(0);
    if (now - due > kCatchUpS) {
      const auto caught_up = static_cast<std::uint32_t>(std::floor((now - race_t0) / kTickS));
      out.skipped_ticks += caught_up - 1 - tick;
      tick = caught_up - 1;
      due = race_t0 + static_cast<double>(tick + 1) * kTickS;
    }
    serveUntil(due, nowS, service, [&] { return server && !result; });
    now = nowS();
    if (!server || result) break;
    if (now - last_heard_s > settings_.silence_timeout_s) {
      // With when it went quiet, for the log of a lossy race: the client's own clock, or the server.
      failure = netError("snapshots from the server",
                         "none for " + std::to_string(static_cast<int>(settings_.silence_timeout_s)) + " s (at " +
                             std::to_string(static_cast<int>(now - race_t0)) + " s of the race, after " + std::to_string(out.snapshots) +
                             " snapshots, the last of server tick " + std::to_string(latest ? latest->tick : 0) + ", at client tick " +
                             std::to_string(tick) + ")");
      break;
    }
    ++tick;
    DriverInput in = RaceControl::holdOnGrid();
    if (latest && latest->phase != RacePhase::Grid && latest->phase != RacePhase::Lights) {
      // Our car after the last input we sent: as the server will have it when this one arrives.
      const VehicleState& s = d->own->state();
      if (!d->progress) d->progress = std::make_unique<TrackProgress>(d->track.centerline, ProgressSettings{}, s.position, 0.0);
      if (d->put_back->rejoinNow(s.position)) d->driver->rejoin();
      d->progress->update(s.position, s.velocity, static_cast<double>(tick) * kTickS, kTickS);
      // The others carried forward to that instant: the snapshot left the server half a round
      // trip before it arrived, and this input reaches it half a trip from now. By their speeds
      // along the road (their lateral places change little in that time, and the traffic rules
      // keep a lane's width between cars anyway).
      const double rtt_s = pings_ms.empty() ? server->roundTripTime / 1000.0 : pings_ms.back() / 1000.0;
      const double horizon_s = std::clamp(now - latest_at_s + rtt_s, 0.0, 1.0);
      const double lap_m = d->track.centerline.length();
      d->traffic = d->traffic_at_snapshot;
      for (TrafficCar& t : d->traffic) {
        t.lap_distance_m = std::fmod(t.lap_distance_m + std::max(0.0, t.speed_mps) * horizon_s, lap_m);
      }
      // Its gear requests see their gear at once, in the predicted car: no wait for a snapshot.
      in = d->driver->drive(s, d->progress->index(), d->progress->lapDistanceM(), d->traffic, kTickS);
    }
    d->own->step(tick, in);
    if (const std::optional<InputBatch> batch = batcher.add(tick, in)) {
      sendBytes(server, kRaceChannel, encodeMessage(*batch), false);
      ++out.inputs_sent;
    }
    if (now >= next_ping_s) {
      sendBytes(server, kRaceChannel, encodeMessage(Ping{static_cast<std::uint32_t>(now * 1000)}), false);
      next_ping_s = now + kPingEveryS;
    }
    enet_host_flush(host.get());
  }
  if (stopped()) return netError("a race", "stopped");  // The host goes without a word: a kill.
  if (!result) return failure ? *failure : netError("the results", "none");
  if (server) {
    // Leave politely: the server sees a disconnect, not a timeout, and stops sending the results
    // (race_server.cpp). ENet resends the disconnect while we wait: 3 s is several tries.
    enet_peer_disconnect(server, 0);
    const double until = nowS() + 3;
    while (server && nowS() < until) service(10);
  }
  out.race = *result;
  out.prediction = d->own->stats();
  out.rejoins = d->put_back->rejoins();
  out.put_back_in_neutral = d->put_back->putBackInNeutral();
  if (!pings_ms.empty()) {
    std::vector<double> sorted = pings_ms;
    std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2), sorted.end());
    out.ping_ms = sorted[sorted.size() / 2];
  }
  return out;
}

}  // namespace redline::net
