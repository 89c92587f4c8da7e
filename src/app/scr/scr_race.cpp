#include "app/scr/scr_race.h"

#include <algorithm>
#include <chrono>
#include <memory>

#include "app/scr/scr_driver_input.h"
#include "app/scr/scr_udp.h"
#include "sim/race/race_field.h"
#include "sim/sensors/control_step.h"

namespace redline {
namespace {

using Clock = std::chrono::steady_clock;

// The race gives up after this many seconds per lap (s), as runRace does.
constexpr double kMaxSecondsPerLap = 600;

constexpr std::string_view kIdentified = "***identified***";
constexpr std::string_view kRestart = "***restart***";
constexpr std::string_view kShutdown = "***shutdown***";

// scr_server sends its strings with their terminating NUL (strlen + 1); clients written for it
// strip it, and those that split on ')(' do not mind it.
std::string withNul(std::string_view s) {
  std::string out(s);
  out += '\0';
  return out;
}

struct Client {
  UdpSocket socket;
  std::optional<UdpPeer> peer;
  ScrActuators actuators;
  ScrSensorSettings sensors;
  ScrClientReport report;
  int missed_in_row = 0;
  bool ai = false;              // Handed to the AI (or never identified).
  bool answered = false;        // This step.
  std::string last_sensors;     // This step's, sent again to a client that identifies again.
};

int msUntil(Clock::time_point deadline) {
  const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
  return static_cast<int>(std::max<long long>(0, left));
}

class ScrRace {
 public:
  ScrRace(const Track& track, const CarSettings& car, const RaceOptions& race, const ScrServerOptions& server,
          std::vector<Client>& clients)
      : track_(track), car_(car), race_(race), server_(server), clients_(clients) {}

  ScrRaceResult run() {
    const Clock::time_point start = Clock::now();
    ScrRaceResult result;
    newField();
    identifyAll(true);
    Clock::time_point race_start = Clock::now();
    const double give_up_s = kMaxSecondsPerLap * race_.laps;
    ControlStep step;  // The protocol's step (its default), on this race's tick.
    step.tick_hz = race_.tick_hz;
    result.step_ms = step.step_ms;
    std::vector<DriverInput> inputs(field_->cars());
    std::int64_t k = 0;
    while (!field_->over() && field_->sim().clock().seconds() < give_up_s) {
      if (race_.max_ticks > 0 && field_->sim().clock().count() >= race_.max_ticks) break;
      const Requests asked = exchange(result);
      if (asked.shutdown_by) {
        result.shutdown_by = asked.shutdown_by;
        break;
      }
      if (asked.restart) {
        if (result.restarts < server_.max_restarts) {
          ++result.restarts;
          for (Client& c : clients_) {
            if (c.peer) c.socket.send(withNul(kRestart), *c.peer);
          }
          newField();
          identifyAll(false);
          inputs.assign(field_->cars(), DriverInput{});
          k = 0;
          race_start = Clock::now();
          result.sensors_wall_s = result.answers_wall_s = result.sim_wall_s = 0;
          continue;
        }
        ++result.restarts_refused;
      }
      const Clock::time_point sim_start = Clock::now();
      const int ticks = step.ticks(k);
      for (int t = 0; t < ticks && !field_->over(); ++t) {
        field_->observe();
        for (std::size_t i = 0; i < field_->cars(); ++i) {
          if (i < clients_.size() && !clients_[i].ai) {
            const RaceControl* rc = field_->control();
            // Under race control's lights a client's car is held as the AI's are; it drives
            // from lights out (its own reaction is the client's).
            inputs[i] = rc && !rc->mayDrive()
                            ? RaceControl::holdOnGrid()
                            : driverInputFromScr(clients_[i].actuators, field_->state(i));
          } else {
            inputs[i] = field_->aiInput(i);
          }
        }
        field_->step(inputs);
      }
      result.sim_wall_s += std::chrono::duration<double>(Clock::now() - sim_start).count();
      ++k;
    }
    for (Client& c : clients_) {
      if (c.peer) c.socket.send(withNul(kShutdown), *c.peer);
    }
    const Clock::time_point end = Clock::now();
    result.wall_s = std::chrono::duration<double>(end - start).count();
    result.race_wall_s = std::chrono::duration<double>(end - race_start).count();
    result.control_steps = k;
    RaceResult& r = result.race;
    r.track = track_.name;
    r.sim_seconds = field_->sim().clock().seconds();
    r.state_hash = field_->sim().stateHash();
    r.cars = field_->results();
    if (field_->control()) r.race = field_->control()->classification();
    for (const Client& c : clients_) result.clients.push_back(c.report);
    return result;
  }

 private:
  struct Requests {
    bool restart = false;
    std::optional<int> shutdown_by;
  };

  // A fresh field: the clients' cars on a manual box (the client names its gear), put back on
  // the road only when upset (as a person's: a client that stops, stops).
  void newField() {
    FieldOptions f;
    f.cars = race_.cars;
    f.model = race_.model;
    f.tick_hz = race_.tick_hz;
    f.rolling_start = race_.rolling_start;
    f.laps = race_.laps;
    f.ai = race_.ai;
    f.race_control = race_.race_control;
    f.names = race_.names;
    f.driven_by_person.assign(static_cast<std::size_t>(race_.cars), false);
    for (std::size_t i = 0; i < clients_.size(); ++i) f.driven_by_person[i] = true;
    field_.reset();
    field_ = std::make_unique<RaceField>(track_, car_, f);
    CarSettings manual = car_;
    manual.gearbox.mode = ShiftMode::Manual;
    for (std::size_t i = 0; i < clients_.size(); ++i) {
      Client& c = clients_[i];
      c.actuators = ScrActuators{};
      c.actuators.gear = field_->state(i).gear;
      c.missed_in_row = 0;
      if (!c.ai) field_->queueSettings(i, manual);
    }
    // After a restart, a client the AI took over stays the AI's.
    for (std::size_t i = 0; i < clients_.size(); ++i) {
      if (clients_[i].ai) handOver(i, false);
    }
  }

  // The AI's own box for a car it takes over, as RaceField gives its AI cars.
  void handOver(std::size_t i, bool report) {
    Client& c = clients_[i];
    c.ai = true;
    if (report && !c.report.handed_to_ai) {
      c.report.handed_to_ai = true;
      c.report.handed_to_ai_at_s = field_->sim().clock().seconds();
    }
    CarSettings own = car_;
    if (race_.model == VehicleModel::Sim) own.gearbox.shift_map = true;
    own.gearbox.mode = race_.ai.chooses_gear ? ShiftMode::Manual : ShiftMode::Automatic;
    field_->queueSettings(i, own);
  }

  int topGear() const { return car_.gearbox.topGear(); }

  // One datagram from client i. Returns true when it answers the step.
  bool handle(std::size_t i, const std::string& datagram, const UdpPeer& from, Requests& asked) {
    Client& c = clients_[i];
    std::array<double, 19> angles{};
    const ScrMessageKind kind = readScrClientMessage(datagram, topGear(), c.actuators, c.report.faults, angles);
    if (kind == ScrMessageKind::Identify) {
      c.socket.send(withNul(kIdentified), from);
      // The same client again (its init repeated while the server was busy, or our reply
      // lost): the reply again, nothing more.
      if (c.peer && *c.peer == from && c.report.identified) return false;
      // A client (perhaps started again, on a new port of its own) identifying: it drives from
      // here on, with its rangefinders; during a step it is sent that step's sensors again.
      c.peer = from;
      c.sensors.track_angles_deg = angles;
      c.report.track_angles_deg = angles;
      ++c.report.identifications;
      c.report.identified = true;
      if (!c.last_sensors.empty()) c.socket.send(c.last_sensors, from);
      return false;
    }
    if (!c.peer || !(*c.peer == from)) return false;  // Not the identified client's.
    if (kind == ScrMessageKind::Restart) asked.restart = true;
    if (kind == ScrMessageKind::Shutdown) asked.shutdown_by = static_cast<int>(i);
    if (c.actuators.meta) {
      asked.restart = true;
      c.actuators.meta = false;
    }
    return true;
  }

  void drain(std::size_t i, Requests& asked) {
    Client& c = clients_[i];
    UdpPeer from;
    while (c.socket.receive(buffer_, from)) {
      if (c.ai) continue;  // Handed over (or never identified): no longer listened to.
      if (handle(i, buffer_, from, asked)) c.answered = true;
    }
  }

  // Waits for every client to identify (the first time: `connect_timeout_ms`; after a restart
  // the same), replying ***identified***. A client that does not is the AI's; one that sends
  // actuators from its known address instead is taken as identified (it did not re-identify).
  void identifyAll(bool first) {
    for (Client& c : clients_) {
      c.last_sensors.clear();
      c.answered = false;
      if (!c.ai) c.report.identified = false;
    }
    const Clock::time_point deadline = Clock::now() + std::chrono::milliseconds(server_.connect_timeout_ms);
    Requests ignored;
    while (true) {
      std::vector<const UdpSocket*> waiting;
      std::vector<std::size_t> which;
      for (std::size_t i = 0; i < clients_.size(); ++i) {
        Client& c = clients_[i];
        if (c.ai || c.report.identified) continue;
        const long before = c.report.identifications;
        drain(i, ignored);
        if (c.report.identifications > before || c.answered) {
          c.report.identified = true;
          continue;
        }
        waiting.push_back(&c.socket);
        which.push_back(i);
      }
      if (waiting.empty()) break;
      const int left = msUntil(deadline);
      if (left == 0) break;
      waitReadable(waiting, std::min(left, 100));
    }
    for (std::size_t i = 0; i < clients_.size(); ++i) {
      Client& c = clients_[i];
      c.answered = false;
      if (!c.ai && !c.report.identified) {
        // Never there (or not back after the restart): the AI drives it.
        handOver(i, !first);
      }
    }
  }

  // Sends every client its sensors and waits for the answers (lockstep).
  Requests exchange(ScrRaceResult& timing) {
    const Clock::time_point start = Clock::now();  // The answers' time is the exchange less the sensors'.
    Requests asked;
    double read_s = 0;
    std::vector<std::size_t> live;
    for (std::size_t i = 0; i < clients_.size(); ++i) {
      Client& c = clients_[i];
      c.answered = false;
      if (c.ai || !c.peer) continue;
      const Clock::time_point read_start = Clock::now();
      c.last_sensors = withNul(formatScrSensors(readScrSensors(*field_, i, c.sensors, c.actuators.focus_deg)));
      read_s += std::chrono::duration<double>(Clock::now() - read_start).count();
      // Sent at once: the client thinks while the next one's sensors are read.
      c.socket.send(c.last_sensors, *c.peer);
      live.push_back(i);
    }
    timing.sensors_wall_s += read_s;
    const Clock::time_point deadline = Clock::now() + std::chrono::milliseconds(server_.answer_timeout_ms);
    while (true) {
      std::vector<const UdpSocket*> waiting;
      for (std::size_t i : live) {
        drain(i, asked);
        if (!clients_[i].answered) waiting.push_back(&clients_[i].socket);
      }
      if (waiting.empty()) break;
      const int left = msUntil(deadline);
      if (left == 0) break;
      waitReadable(waiting, left);
    }
    for (std::size_t i : live) {
      Client& c = clients_[i];
      if (c.answered) {
        ++c.report.answers;
        c.missed_in_row = 0;
      } else {
        ++c.report.missed_answers;
        if (++c.missed_in_row >= server_.hand_over_after) handOver(i, true);
      }
    }
    timing.answers_wall_s += std::chrono::duration<double>(Clock::now() - start).count() - read_s;
    return asked;
  }

  const Track& track_;
  const CarSettings& car_;
  const RaceOptions& race_;
  const ScrServerOptions& server_;
  std::vector<Client>& clients_;
  std::unique_ptr<RaceField> field_;
  std::string buffer_;
};

}  // namespace

Result<ScrRaceResult> runScrRace(const Track& track, const CarSettings& car, const RaceOptions& race,
                                 const ScrServerOptions& server) {
  if (server.clients < 1 || server.clients > race.cars) {
    return Error{"", 0, "--scr-clients", "1.." + std::to_string(race.cars) + " (no more clients than --cars)",
                 std::to_string(server.clients)};
  }
  if (server.port < 1 || server.port + server.clients - 1 > 65535) {
    return Error{"", 0, "--port", "a UDP port with room for every client (1..65535)", std::to_string(server.port)};
  }
  std::vector<Client> clients;
  for (int i = 0; i < server.clients; ++i) {
    Result<UdpSocket> s = UdpSocket::bind(server.address, server.port + i);
    if (!s) return s.error();
    Client c{std::move(s.value()), {}, {}, {}, {}, 0, false, false, {}};
    c.report.car = i;
    c.report.port = server.port + i;
    c.report.track_angles_deg = c.sensors.track_angles_deg;
    clients.push_back(std::move(c));
  }
  ScrRace scr(track, car, race, server, clients);
  return scr.run();
}

}  // namespace redline
