#include "app/net/net_window_thread.h"

#include <pthread.h>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <functional>

#include "app/net/message_codec.h"
#include "app/net/net_window_ticks.h"
#include "app/net/race_car.h"
#include "app/net/put_back_watch.h"
#include "sim/ai/ai_driver.h"
#include "sim/ai/car_limits.h"
#include "sim/ai/difficulty.h"
#include "sim/ai/racing_line.h"
#include "sim/ai/speed_profile.h"
#include "sim/race/race_control.h"
#include "sim/track/track_progress.h"

namespace redline::net {
namespace {

using Clock = std::chrono::steady_clock;

// The thread's longest wait in ENet when no tick is due (the lobby, the results): short enough
// that a stop() or a ready pressed is taken within it (s).
constexpr double kIdleWaitS = 0.010;

// The autopilot: the field's AI (race_field.cpp) for the sim model, driving the predicted car.
struct Autopilot {
  AiDriverSettings ai = aiSettingsFor(Difficulty::Pro);
  RacingLine line;
  std::unique_ptr<AiDriver> driver;
  std::unique_ptr<TrackProgress> progress;
  std::vector<TrafficCar> traffic;
  /// The server putting our car back on the road: the AI rejoins its line (put_back_watch.h).
  std::unique_ptr<PutBackWatch> put_back;
};

}  // namespace

struct NetWindowThread::Own {
  explicit Own(WindowLink l) : link(std::move(l)) {}
  WindowLink link;
  // Kept at one address: Bullet's world and the AI hold references into them.
  std::unique_ptr<Track> track;
  std::unique_ptr<CarSettings> car;
  std::unique_ptr<OwnCarPrediction> prediction;
  std::unique_ptr<Autopilot> pilot;
  std::optional<TickClock> ticks;
  std::optional<Snapshot> latest;
  bool latest_new = false;
  double lap_started_tick = -1;
  std::uint16_t laps_seen = 0;
  bool placed = false, said_ready = false;
  double next_ping_s = 0;
  std::uint64_t published_version = ~std::uint64_t{0};
  std::size_t published_pongs = 0;
  double median_ping_ms = 0;
  std::optional<std::int64_t> ack_lag_ticks;  // The last snapshot's tick less its input_ack.
  NetThreadStats stats;
};

NetWindowThread::NetWindowThread(WindowLink link, Options options)
    : t0_(Clock::now()), options_(options), own_(std::make_unique<Own>(std::move(link))) {
  // The thread starts with SIGTERM and SIGINT blocked (a new thread inherits the mask), so the
  // process's stop signal always lands on this (the frame loop's) thread.
  sigset_t stops, before;
  sigemptyset(&stops);
  sigaddset(&stops, SIGTERM);
  sigaddset(&stops, SIGINT);
  pthread_sigmask(SIG_BLOCK, &stops, &before);
  thread_ = std::thread([this] { run(); });
  pthread_sigmask(SIG_SETMASK, &before, nullptr);
}

NetWindowThread::~NetWindowThread() { stop(); }

void NetWindowThread::stop() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
}

double NetWindowThread::nowS() const { return std::chrono::duration<double>(Clock::now() - t0_).count(); }

void NetWindowThread::prepare(Track track, CarSettings car) {
  const std::lock_guard<std::mutex> lock(mutex_);
  handed_.emplace(std::move(track), std::move(car));
}

void NetWindowThread::wantReady(bool ready) {
  const std::lock_guard<std::mutex> lock(mutex_);
  want_ready_ = ready;
}

NetWindowView NetWindowThread::view(double now_s) const {
  const std::lock_guard<std::mutex> lock(mutex_);
  NetWindowView v = view_;
  if (remote_) {
    v.cars = remote_->at(now_s);
    v.drawn_tick = remote_->drawnTick(now_s);
  }
  const double tick_s = v.drawn.tick_s;
  const double last_due_s = view_.drawn.tick == 0 ? now_s : tick_due_s_;
  v.alpha = tick_s > 0 ? std::clamp((now_s - last_due_s) / tick_s, 0.0, 1.0) : 1.0;
  return v;
}

void NetWindowThread::run() {
  Own& o = *own_;
  WindowLink& link = o.link;
  const std::function<double()> clock = [this] { return nowS(); };
  while (!stop_.load()) {
    double now = nowS();
    // Wake for the next tick, the next ping, or after the idle wait, whichever is first; a
    // packet that comes sooner wakes the wait in ENet at once.
    double wake = now + kIdleWaitS;
    const bool racing = o.ticks && link.phase() == WindowLink::Phase::Racing;
    if (racing) wake = std::min({wake, o.ticks->nextDueS(), o.next_ping_s});
    const double wait_s = std::max(0.0, wake - now);
    const auto wait_ms = static_cast<std::uint32_t>(std::floor(wait_s * 1000));
    link.pump(clock, wait_ms);
    // ENet waits in whole milliseconds: the rest of a tick's wait is slept, not spun.
    if (wait_ms == 0 && wait_s > 0) std::this_thread::sleep_for(std::chrono::duration<double>(wait_s));
    ++o.stats.wakes;

    // The track and car, once the frame loop has loaded them: the prediction, the autopilot's
    // line (its relaxation takes seconds; the lobby waits meanwhile, as it did in the frame loop).
    if (!o.prediction && link.welcome()) {
      std::optional<std::pair<Track, CarSettings>> handed;
      {
        const std::lock_guard<std::mutex> lock(mutex_);
        handed.swap(handed_);
        if (!remote_) remote_ = std::make_unique<RemoteCars>(1.0 / link.welcome()->tick_hz, options_.interpolation_delay_s);
      }
      if (handed) {
        o.track = std::make_unique<Track>(std::move(handed->first));
        o.car = std::make_unique<CarSettings>(std::move(handed->second));
        const AiDriverSettings ai = aiSettingsFor(Difficulty::Pro);
        o.prediction = std::make_unique<OwnCarPrediction>(*o.track, raceCarFor(*o.car, !options_.autopilot, ai),
                                                          o.track->gridPose(link.welcome()->slot), link.welcome()->tick_hz);
        if (options_.autopilot) {
          o.pilot = std::make_unique<Autopilot>();
          const Centerline& c = o.track->centerline;
          o.pilot->line = o.pilot->ai.minimum_curvature_line ? computeRacingLine(c, o.pilot->ai.edge_margin_m)
                                                             : shortestPathLine(c, o.pilot->ai.edge_margin_m);
          fillSpeedProfile(o.pilot->line, carLimits(*o.car, VehicleModel::Sim, o.pilot->ai.grip_margin));
          o.pilot->driver = std::make_unique<AiDriver>(c, o.pilot->line, *o.car, o.pilot->ai);
          o.pilot->put_back = std::make_unique<PutBackWatch>(*o.track, 1.0 / link.welcome()->tick_hz);
        }
      }
    }

    // The lobby: ready as the player says (the autopilot at once), once the car is built.
    if (link.phase() == WindowLink::Phase::Lobby && o.prediction) {
      bool want = options_.autopilot;
      {
        const std::lock_guard<std::mutex> lock(mutex_);
        want = want || want_ready_;
      }
      if (want != link.ready() || (want && !o.said_ready)) {
        link.setReady(want);
        o.said_ready = o.said_ready || want;
      }
    }

    if (link.start() && !o.placed && o.prediction) {
      // The grid's slot, the lobby's order: another where a client before us left the lobby.
      if (link.start()->your_slot != link.welcome()->slot) o.prediction->placeAt(o.track->gridPose(link.start()->your_slot));
      o.placed = true;
      o.ticks.emplace(link.startedAtS(), 1.0 / link.welcome()->tick_hz, options_.max_catch_up_s);
      o.next_ping_s = nowS();
    }

    if (o.placed) {
      const auto slot = static_cast<std::size_t>(link.start()->your_slot);
      std::vector<std::pair<Snapshot, double>> arrived = link.takeSnapshots();
      for (auto& [snap, at] : arrived) {
        if (snap.input_ack > 0 && slot < snap.cars.size()) {
          const CarSnapshot& mine = snap.cars[slot];
          bool near = false;
          for (std::size_t j = 0; j < snap.cars.size(); ++j) {
            const CarSnapshot& c = snap.cars[j];
            near = near || (j != slot && std::hypot(c.x_m - mine.x_m, c.y_m - mine.y_m, c.z_m - mine.z_m) < NetThreadStats::kNearM);
          }
          const std::int64_t corrections = o.prediction->stats().corrections;
          o.prediction->reconcile(snap.input_ack, mine);
          // Put back on the road in neutral (put_back_watch.h's second sign): the prediction too.
          if (o.pilot) {
            if (std::optional<Pose> road = o.pilot->put_back->onSnapshot(snap.tick, snap.phase, mine, o.prediction->state().gear)) {
              o.prediction->placeAt(*road);
            }
          }
          if (near) {
            ++o.stats.near_snapshots;
            o.stats.near_corrections += o.prediction->stats().corrections - corrections;
          }
          const std::int64_t lag = static_cast<std::int64_t>(snap.tick) - static_cast<std::int64_t>(snap.input_ack);
          if (o.ack_lag_ticks) {
            if (lag > *o.ack_lag_ticks) o.stats.server_held_ticks += lag - *o.ack_lag_ticks;
            if (lag < *o.ack_lag_ticks) o.stats.server_dropped_ticks += *o.ack_lag_ticks - lag;
          }
          o.ack_lag_ticks = lag;
        }
        // The lap clock: from lights out, then from each crossing the snapshots show (in the
        // server's ticks, which a snapshot carries).
        if (slot < snap.cars.size()) {
          const bool racing_now = snap.phase != RacePhase::Grid && snap.phase != RacePhase::Lights;
          if (racing_now && o.lap_started_tick < 0) o.lap_started_tick = snap.tick;
          if (snap.cars[slot].laps != o.laps_seen) {
            o.laps_seen = snap.cars[slot].laps;
            if (snap.cars[slot].status == CarRaceStatus::Running) o.lap_started_tick = snap.tick;
          }
          if (snap.cars[slot].status != CarRaceStatus::Running) o.lap_started_tick = -2;  // Flag taken: the clock stops.
        }
        if (o.pilot && o.pilot->progress) {
          o.pilot->traffic.clear();
          for (std::size_t j = 0; j < snap.cars.size(); ++j) {
            if (j == slot) continue;
            const CarSnapshot& c = snap.cars[j];
            const Vec3 p{c.x_m, c.y_m, c.z_m};
            o.pilot->traffic.push_back({c.lap_distance_m, o.track->centerline.lateralOffset(o.track->centerline.nearest(p), p),
                                        c.forward_speed_mps});
          }
        }
      }
      if (!arrived.empty()) {
        o.latest = arrived.back().first;
        o.latest_new = true;
        const std::lock_guard<std::mutex> lock(mutex_);
        for (const auto& [snap, at] : arrived) remote_->add(snap, at);
      }

      // The ticks due by now, each with the player's latest controls (or the autopilot's).
      const double dt = o.ticks->tickS();
      while (link.phase() == WindowLink::Phase::Racing) {
        const double t_now = nowS();
        const std::int64_t skipped_before = o.ticks->skipped();
        const std::optional<std::uint32_t> tick = o.ticks->next(t_now);
        if (!tick) break;
        o.stats.ticks_skipped += o.ticks->skipped() - skipped_before;
        const double late_s = t_now - o.ticks->dueS(*tick);
        if (late_s > dt) ++o.stats.late_ticks;
        o.stats.max_late_s = std::max(o.stats.max_late_s, late_s);
        DriverInput in = mailbox_.take();
        const bool on_grid = !o.latest || o.latest->phase == RacePhase::Grid || o.latest->phase == RacePhase::Lights;
        if (o.pilot) {
          in = RaceControl::holdOnGrid();
          if (!on_grid) {
            const VehicleState& s = o.prediction->state();
            if (!o.pilot->progress) {
              o.pilot->progress = std::make_unique<TrackProgress>(o.track->centerline, ProgressSettings{}, s.position, 0.0);
            }
            if (o.pilot->put_back->rejoinNow(s.position)) o.pilot->driver->rejoin();
            o.pilot->progress->update(s.position, s.velocity, static_cast<double>(*tick) * dt, dt);
            in = o.pilot->driver->drive(s, o.pilot->progress->index(), o.pilot->progress->lapDistanceM(), o.pilot->traffic, dt);
          }
        }
        in = asSent(in);  // Predicted from what the server will decode, to its rounding.
        link.sendInput(*tick, in);
        o.prediction->step(*tick, in);
        ++o.stats.ticks_run;
      }
      o.stats.input_messages = link.inputMessages();
      now = nowS();
      if (now >= o.next_ping_s) {
        link.ping(now);
        o.next_ping_s = now + options_.ping_every_s;
      }
      link.flush();  // What this pass sent leaves now, not at the next wait.
    }
    publish();
    // With the server gone ENet has nothing to wait on: the thread waits here instead.
    if (!link.connected() && !stop_.load()) std::this_thread::sleep_for(std::chrono::duration<double>(kIdleWaitS));
  }
  own_->link.leave();
  // The ENet host, Bullet's world and the AI end on the thread that used them.
  own_.reset();
}

void NetWindowThread::publish() {
  Own& o = *own_;
  const WindowLink& link = o.link;
  if (link.pongs() != o.published_pongs) {
    o.published_pongs = link.pongs();
    o.median_ping_ms = link.medianPingMs();
  }
  const std::lock_guard<std::mutex> lock(mutex_);
  NetWindowView& v = view_;
  if (link.version() != o.published_version) {
    o.published_version = link.version();
    v.phase = link.phase();
    v.failure = link.failure();
    v.welcome = link.welcome();
    v.lobby = link.lobby();
    v.start = link.start();
    v.results = link.results();
    v.ready = link.ready();
  }
  v.phase = link.phase();  // Silence fails the link without a message.
  v.prepared = o.prediction != nullptr;
  v.placed = o.placed;
  v.ping_ms = link.pingMs();
  v.median_ping_ms = o.median_ping_ms;
  if (o.prediction) {
    v.drawn = o.prediction->drawnCar();
    v.prediction = o.prediction->stats();
  }
  if (o.ticks) tick_due_s_ = o.ticks->dueS(o.ticks->tick());
  v.thread = o.stats;
  if (o.pilot) {
    v.thread.rejoins = o.pilot->put_back->rejoins();
    v.thread.put_back_in_neutral = o.pilot->put_back->putBackInNeutral();
  }
  if (o.latest_new) {
    v.latest = o.latest;
    o.latest_new = false;
  }
  v.lap_started_tick = o.lap_started_tick;
}

}  // namespace redline::net
