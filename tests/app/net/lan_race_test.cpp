// LAN races on loopback (issue 20 items 2 and 4): a RaceServer and headless RaceClients in this
// process's threads, directly or through a lossy relay (lossy_relay.h); a client process killed
// mid-race; a hostile client's bytes. Every client's classification must be the server's, field
// for field, and every car must finish. Real time: a lap of the short loop is about 30 s.

#include <gtest/gtest.h>
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <chrono>
#include <random>
#include <thread>

#include "app/cli/race_json.h"
#include "app/net/enet_host.h"
#include "app/net/message_codec.h"
#include "app/net/race_client.h"
#include "app/net/race_server.h"
#include "lossy_relay.h"
#include "app/run_redline.h"
#include "test_car.h"
#include "test_track.h"

extern char** environ;

namespace redline {
namespace {

const std::string kShortLoop = std::string(REDLINE_TEST_DATA_DIR) + "/tracks/short_loop.toml";

net::ServerSettings shortLoopServer(int laps, int clients) {
  net::ServerSettings s;
  s.port = 0;
  s.track = kShortLoop;
  s.laps = laps;
  s.start_after_s = 60;
  s.min_clients = clients;
  return s;
}

struct LanRun {
  RaceClassification server;
  net::ServerStats stats;
  std::vector<Result<net::ClientOutcome>> clients;
};

// A server and `clients` headless clients racing `laps`; the clients connect to `port_of(server
// port)` (the server's own, or a relay's in front of it).
LanRun race(int clients, int laps, const std::function<std::uint16_t(std::uint16_t)>& port_of = nullptr) {
  net::RaceServer server(test::shortLoop(), test::shippedR8(), shortLoopServer(laps, clients));
  EXPECT_TRUE(server.open().ok());
  const std::uint16_t port = port_of ? port_of(server.port()) : server.port();
  LanRun run;
  std::thread host([&] { run.server = server.run(); });
  std::vector<std::optional<Result<net::ClientOutcome>>> outcomes(static_cast<std::size_t>(clients));
  std::vector<std::thread> threads;
  for (int i = 0; i < clients; ++i) {
    threads.emplace_back([&outcomes, port, i] {
      net::ClientSettings s;
      s.connect = "127.0.0.1:" + std::to_string(port);
      s.name = "Client " + std::to_string(i + 1);
      s.connect_timeout_s = 20;
      outcomes[static_cast<std::size_t>(i)] = net::RaceClient(s).run();
    });
  }
  for (std::thread& t : threads) t.join();
  host.join();
  run.stats = server.stats();
  for (auto& o : outcomes) run.clients.push_back(std::move(*o));
  return run;
}

// Every car takes the flag (none retired, none dropped) and every client has the server's
// classification. `all_on_the_lead_lap`: every car has the leader's laps too (on loopback).
// Through the lossy relay a car may be lapped: it takes the flag a lap down and is classified
// so, as in any race. The bots drive 300 ms from their cars there, and a tangle in the field
// (a spin in a hairpin, the cars behind queued for the 4 s that put a stopped car back on the
// road) costs a car some 10 s a time of a 27 s lap: in 1 of 8 runs of 3 laps on 2026-12-21
// (load 2.5-3.3) a car so put back twice was lapped, every client's classification the server's.
void expectEveryClientHasTheServersClassification(const LanRun& run, int clients, int laps, bool all_on_the_lead_lap = true) {
  ASSERT_TRUE(run.server.finished);
  ASSERT_EQ(run.server.cars.size(), static_cast<std::size_t>(clients));
  // What the run was like, for the log (never judged: timings).
  std::printf("lan race: %d clients, %d laps: winner %.3f s, last %.3f s, best lap %.3f s; server %.1f us/tick CPU, "
              "%.0f bytes/client/s, %lld late ticks\n",
              clients, laps, run.server.cars.front().time_s.value_or(-1), run.server.cars.back().time_s.value_or(-1),
              run.server.fastest_lap ? run.server.fastest_lap->time_s : -1.0, run.stats.tick_cpu_mean_us,
              run.stats.bytes_per_client_per_s, static_cast<long long>(run.stats.late_ticks));
  // Each car's race as the server saw it and each client's as it ended, for the log: when a car
  // did not finish, these say whether it crashed (resets, walls, contacts), was starved of its
  // client's inputs, or its client never confirmed the results.
  std::printf("server: %lld ticks, %lld skipped, results unconfirmed by %zu\n", static_cast<long long>(run.stats.ticks),
              static_cast<long long>(run.stats.skipped_ticks), run.stats.results_unconfirmed.size());
  for (const ClassifiedCar& c : run.server.cars) {
    const auto g = static_cast<std::size_t>(c.car);
    const CarRaceResult* r = g < run.stats.cars.size() ? &run.stats.cars[g] : nullptr;
    std::printf("  P%d %s (grid %d): %s, %d laps, %.3f s; resets %d (off road %d), walls %d, contacts %d, %.0f m, "
                "wrong way %d times; AI for want of inputs %lld ticks; inputs held %lld ticks, never received %lld, dropped from bursts %lld\n",
                c.position, c.name.c_str(), c.car, carRaceStatusName(c.status), c.laps, c.time_s.value_or(-1),
                r ? r->resets : -1, r ? r->off_road_resets : -1, r ? r->wall_hits : -1, r ? r->car_contacts : -1,
                r ? r->distance_m : -1.0, r ? r->wrong_way_events : -1,
                static_cast<long long>(g < run.stats.starved_ai_ticks.size() ? run.stats.starved_ai_ticks[g] : -1),
                static_cast<long long>(g < run.stats.inputs.size() ? run.stats.inputs[g].held : -1),
                static_cast<long long>(g < run.stats.inputs.size() ? run.stats.inputs[g].missing : -1),
                static_cast<long long>(g < run.stats.inputs.size() ? run.stats.inputs[g].dropped : -1));
  }
  // Where each car that did not finish, or was put back on the road, went, second by second.
  for (const ClassifiedCar& c : run.server.cars) {
    const auto g = static_cast<std::size_t>(c.car);
    if (g >= run.stats.trace.size()) continue;
    if (c.status == CarRaceStatus::Finished && (g >= run.stats.cars.size() || run.stats.cars[g].resets == 0)) continue;
    std::printf("  grid %d, every second: race m, odometer m, speed m/s, heading along the road (cos), wrong way, gear\n", c.car);
    for (const net::ServerStats::CarTraceSample& t : run.stats.trace[g]) {
      std::printf("    %5.0f s %7.1f m %7.1f m %5.1f m/s %+5.2f %s g%d\n", t.t_s, t.race_m, t.odometer_m, t.speed_mps, t.along_road,
                  t.wrong_way ? "WRONG WAY" : "-", t.gear);
    }
  }
  for (const Result<net::ClientOutcome>& o : run.clients) {
    if (o.ok()) {
      const net::PredictionStats& p = o.value().prediction;
      std::printf("  client %s (grid %d): %lld snapshots, %lld input batches, ping %.0f ms; prediction: %lld compared, "
                  "%lld corrected, %lld ticks resimulated, error mean %.3f max %.2f m, %lld missed, gear other than the server's at %lld "
                  "(%lld put right); %d rejoins (%d put back in neutral); %lld ticks skipped\n",
                  o.value().name.c_str(), o.value().grid, static_cast<long long>(o.value().snapshots),
                  static_cast<long long>(o.value().inputs_sent), o.value().ping_ms, static_cast<long long>(p.compared),
                  static_cast<long long>(p.corrections), static_cast<long long>(p.resimulated_ticks),
                  p.compared > 0 ? p.sum_error_m / static_cast<double>(p.compared) : 0.0, p.max_error_m,
                  static_cast<long long>(p.missed), static_cast<long long>(p.gear_mismatched),
                  static_cast<long long>(p.gear_corrections), o.value().rejoins, o.value().put_back_in_neutral, static_cast<long long>(o.value().skipped_ticks));
    } else {
      std::printf("  client failed: %s\n", o.error().message().c_str());
    }
  }
  std::fflush(stdout);
  const Json server = raceClassificationJson(run.server);
  for (const ClassifiedCar& c : run.server.cars) {
    EXPECT_EQ(c.status, CarRaceStatus::Finished) << c.name;
    if (all_on_the_lead_lap) {
      EXPECT_EQ(c.laps, laps) << c.name;
    } else {
      EXPECT_GE(c.laps, 1) << c.name;
      EXPECT_LE(c.laps, laps) << c.name;
    }
  }
  // A client the server dropped as silent would fail below as "no snapshots"; say so first.
  EXPECT_TRUE(run.stats.handed_to_ai.empty()) << run.stats.handed_to_ai.size() << " dropped, the first at grid slot "
                                              << (run.stats.handed_to_ai.empty() ? -1 : run.stats.handed_to_ai[0]) << " at race tick "
                                              << (run.stats.handed_to_ai_tick.empty() ? -1 : run.stats.handed_to_ai_tick[0])
                                              << ", silent for "
                                              << (run.stats.handed_to_ai_silent_s.empty() ? -1.0 : run.stats.handed_to_ai_silent_s[0])
                                              << " s";
  std::vector<bool> grid_seen(static_cast<std::size_t>(clients), false);
  for (const Result<net::ClientOutcome>& o : run.clients) {
    ASSERT_TRUE(o.ok()) << o.error().message();
    EXPECT_EQ(raceClassificationJson(o.value().race), server) << o.value().name;
    grid_seen[static_cast<std::size_t>(o.value().grid)] = true;
    // Snapshots come at 30 Hz; of the race's time, at least half arrived (a tenth is lost on
    // the lossy relay, and those before the client's start and after its flag are not counted).
    EXPECT_GT(static_cast<double>(o.value().snapshots), 0.5 * 30 * run.stats.race_wall_s) << o.value().name;
  }
  for (bool seen : grid_seen) EXPECT_TRUE(seen);  // Each client drove a car of its own.
  EXPECT_EQ(run.stats.malformed, 0);
}

TEST(LanRace, EightClientsRaceThreeLapsAndEachHasTheServersClassification) {
  const LanRun run = race(8, 3);
  expectEveryClientHasTheServersClassification(run, 8, 3);
}

TEST(LanRace, TenPercentLossAnd150msEachWayStillFinishWithTheServersClassification) {
  std::unique_ptr<test::LossyRelay> relay;
  // 3 laps, as the issue asks (issue 20's Must show): a race long enough for the bots' driving
  // through 300 ms of round trip, and the results' delivery at its end, to be what is tested.
  // REDLINE_LAN_LOSSY_LAPS races fewer (scripts/lan-lossy's third argument): the start, where
  // the field is tangled, comes round more often per minute.
  const char* laps_env = std::getenv("REDLINE_LAN_LOSSY_LAPS");
  const int laps = laps_env ? std::clamp(std::atoi(laps_env), 1, 3) : 3;
  // REDLINE_LAN_LOSSY_LOSS (scripts/lan-lossy's fourth argument) loses more, to make a rare
  // failure of the link frequent; the loss check below follows it.
  const char* loss_env = std::getenv("REDLINE_LAN_LOSSY_LOSS");
  const double loss = loss_env ? std::clamp(std::atof(loss_env), 0.0, 0.5) : 0.10;
  const LanRun run = race(8, laps, [&relay, loss](std::uint16_t server_port) {
    relay = std::make_unique<test::LossyRelay>(server_port, loss, 0.150, 20);
    return relay->port();
  });
  std::printf("relay: %.1f s of CPU over the race's %.1f s; %lld datagrams carried an ENet ping\n", relay->cpuS(),
              run.stats.race_wall_s, static_cast<long long>(relay->pingsSeen()));
  expectEveryClientHasTheServersClassification(run, 8, laps, false);
  EXPECT_EQ(run.server.cars.front().laps, laps);  // The winner raced the distance.
  EXPECT_TRUE(run.stats.results_unconfirmed.empty()) << run.stats.results_unconfirmed.size() << " clients never confirmed the results";
  // The relay did lose about a tenth of what it carried, so the run above was a lossy one.
  const double lost = static_cast<double>(relay->dropped()) / static_cast<double>(relay->dropped() + relay->delivered());
  EXPECT_GT(lost, loss - 0.02);
  EXPECT_LT(lost, loss + 0.02);
  for (const auto& o : run.clients) {
    if (o.ok()) {
      EXPECT_GT(o.value().ping_ms, 290.0);  // 150 ms each way.
    }
  }
}

// `redline drive --connect` as a user runs it, stdout to `out`.
pid_t spawnClient(std::uint16_t port, const std::string& name, const std::filesystem::path& out) {
  const std::string connect = "127.0.0.1:" + std::to_string(port);
  std::vector<std::string> args{REDLINE_BINARY, "drive", "--connect", connect, "--name", name, "--json"};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_addopen(&files, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&files, 2, (out.string() + ".err").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = -1;
  EXPECT_EQ(posix_spawn(&pid, REDLINE_BINARY, &files, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&files);
  return pid;
}

// The server's RacedLapHook sees every lap its clients drove themselves, as the field counted
// them, and none of its own AI car's (server_command puts them on its board).
TEST(LanRace, TheRacedLapHookSeesEachClientsOwnLapsAndNoneOfTheServersAi) {
  net::ServerSettings settings = shortLoopServer(1, 2);
  settings.opponents = 1;
  net::RaceServer server(test::shortLoop(), test::shippedR8(), settings);
  ASSERT_TRUE(server.open().ok());
  std::vector<net::RacedLap> raced;  // Written on run()'s thread only, read after it is joined.
  server.setRacedLapHook([&raced](const net::RacedLap& lap) { raced.push_back(lap); });
  RaceClassification result;
  std::thread host([&] { result = server.run(); });
  std::vector<std::thread> clients;
  for (int i = 0; i < 2; ++i) {
    clients.emplace_back([port = server.port(), i] {
      net::ClientSettings s;
      s.connect = "127.0.0.1:" + std::to_string(port);
      s.name = "Client " + std::to_string(i + 1);
      s.connect_timeout_s = 20;
      (void)net::RaceClient(s).run();
    });
  }
  for (std::thread& t : clients) t.join();
  host.join();
  ASSERT_TRUE(result.finished);
  ASSERT_EQ(result.cars.size(), 3u);
  const net::ServerStats& stats = server.stats();
  for (const ClassifiedCar& c : result.cars) {
    std::vector<double> times;
    for (const net::RacedLap& lap : raced) {
      if (lap.slot != c.car) continue;
      EXPECT_EQ(lap.driver, c.name);
      EXPECT_TRUE(lap.bot) << "a headless client's AI";
      times.push_back(lap.lap.time_s);
    }
    const bool clients_car = c.name.rfind("Client ", 0) == 0;
    if (!clients_car) {
      EXPECT_TRUE(times.empty()) << c.name << ": the server's own AI car";
      continue;
    }
    // Each of its laps, unless the AI drove the car for a tick for want of its inputs.
    const auto g = static_cast<std::size_t>(c.car);
    const bool starved = g < stats.starved_ai_ticks.size() && stats.starved_ai_ticks[g] > 0;
    EXPECT_LE(times.size(), static_cast<std::size_t>(c.laps)) << c.name;
    if (!starved) {
      ASSERT_EQ(times.size(), static_cast<std::size_t>(c.laps)) << c.name;
      EXPECT_EQ(*std::min_element(times.begin(), times.end()), c.best_lap_s.value_or(-1)) << c.name;
    }
  }
}

TEST(LanRace, AClientKilledMidRaceLeavesTheRaceRunningItsCarDrivenByTheAi) {
  const std::filesystem::path dir = test::scratch("lan_kill");
  net::RaceServer server(test::shortLoop(), test::shippedR8(), shortLoopServer(1, 3));
  ASSERT_TRUE(server.open().ok());
  RaceClassification result;
  std::thread host([&] { result = server.run(); });
  std::vector<pid_t> pids;
  for (int i = 0; i < 3; ++i) pids.push_back(spawnClient(server.port(), "Proc " + std::to_string(i + 1), dir / ("c" + std::to_string(i))));
  while (!server.racing()) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  // Past the lights (about 9 s), racing.
  std::this_thread::sleep_for(std::chrono::seconds(15));
  ASSERT_EQ(::kill(pids[1], SIGKILL), 0);
  int status = 0;
  ::waitpid(pids[1], &status, 0);
  EXPECT_TRUE(WIFSIGNALED(status));
  for (pid_t p : {pids[0], pids[2]}) {
    ::waitpid(p, &status, 0);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  }
  host.join();
  ASSERT_TRUE(result.finished);
  const std::vector<int> handed = server.stats().handed_to_ai;
  ASSERT_EQ(handed.size(), 1u);
  // The killed client's car finished too: the AI drove it home.
  for (const ClassifiedCar& c : result.cars) EXPECT_EQ(c.status, CarRaceStatus::Finished) << c.name;
  const Json expected = raceClassificationJson(result);
  for (int i : {0, 2}) {
    const Json client = Json::parse(test::slurp(dir / ("c" + std::to_string(i))));
    EXPECT_EQ(client["race"], expected);
  }
}

// A client that sends every kind of wrong thing, from garbage to another's messages; the server
// counts and drops them all, refuses what is not its to ask, and races on.
TEST(LanRace, AHostileClientCannotStopOrChangeTheRace) {
  net::ServerSettings settings = shortLoopServer(1, 1);
  net::RaceServer server(test::shortLoop(), test::shippedR8(), settings);
  ASSERT_TRUE(server.open().ok());
  RaceClassification result;
  std::thread host([&] { result = server.run(); });
  std::optional<Result<net::ClientOutcome>> honest;
  std::thread client([&] {
    net::ClientSettings s;
    s.connect = "127.0.0.1:" + std::to_string(server.port());
    s.name = "Honest";
    honest = net::RaceClient(s).run();
  });
  ASSERT_TRUE(net::ensureEnet());
  net::HostPtr hostile(enet_host_create(nullptr, 1, net::kChannelCount, 0, 0));
  ENetAddress address{};
  enet_address_set_host(&address, "127.0.0.1");
  address.port = server.port();
  ENetPeer* peer = enet_host_connect(hostile.get(), &address, net::kChannelCount, 0);
  ENetEvent event;
  ASSERT_GT(enet_host_service(hostile.get(), &event, 5000), 0);
  ASSERT_EQ(event.type, ENET_EVENT_TYPE_CONNECT);
  std::mt19937 rng(7);
  std::vector<std::string> refusals;
  auto pump = [&](int ms) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(ms);
    while (std::chrono::steady_clock::now() < until) {
      while (enet_host_service(hostile.get(), &event, 5) > 0) {
        if (event.type == ENET_EVENT_TYPE_RECEIVE) {
          const Result<net::Message> m = net::decodeMessage({event.packet->data, event.packet->dataLength});
          if (m) {
            if (const auto* r = std::get_if<net::Refused>(&m.value())) refusals.push_back(r->reason);
          }
          enet_packet_destroy(event.packet);
        }
      }
    }
  };
  // Garbage of every length on every channel, faster than any rate allows.
  for (int i = 0; i < 600; ++i) {
    std::vector<std::uint8_t> junk(static_cast<std::size_t>(rng() % 64));
    for (std::uint8_t& b : junk) b = static_cast<std::uint8_t>(rng());
    if (junk.empty()) junk.push_back(0);
    net::sendBytes(peer, static_cast<std::uint8_t>(rng() % net::kChannelCount), junk, rng() % 2 == 0);
  }
  pump(1500);  // The rate limits' buckets refill.
  // Inputs before it has a car, a server's message, a leaderboard message with no board wired.
  net::InputBatch full_throttle;
  full_throttle.last_tick = 1000;
  full_throttle.inputs.assign(8, DriverInput{0.0f, 1.0f, 0.0f, 0.0f, false, GearRequest::None});
  net::sendBytes(peer, net::kRaceChannel, net::encodeMessage(full_throttle), false);
  net::sendBytes(peer, net::kControlChannel, net::encodeMessage(RaceClassification{}), true);
  net::sendBytes(peer, net::kLeaderboardChannel, {0x40, 1, 2, 3}, true);
  pump(1500);
  // The honest client's name is taken.
  net::Hello copy;
  copy.name = "Honest";
  net::sendBytes(peer, net::kControlChannel, net::encodeMessage(copy), true);
  pump(1500);
  client.join();
  host.join();
  ASSERT_TRUE(honest && honest->ok()) << (honest ? honest->error().message() : "no run");
  ASSERT_TRUE(result.finished);
  ASSERT_EQ(result.cars.size(), 1u);  // The hostile client never got a car.
  EXPECT_EQ(result.cars[0].name, "Honest");
  EXPECT_EQ(raceClassificationJson(honest->value().race), raceClassificationJson(result));
  const net::ServerStats& s = server.stats();
  EXPECT_GT(s.malformed + s.rate_limited, 0);
  EXPECT_GT(s.out_of_turn, 0);
  EXPECT_EQ(s.leaderboard_unhandled + s.rate_limited > 0, true);
  EXPECT_EQ(refusals.size(), 1u);
}

}  // namespace
}  // namespace redline

namespace redline {
namespace {

// The LAN commands' bad input: one line naming the flag, exit 2; a server that is not there is
// no bad input (exit 1).
TEST(LanCli, BadInputIsOneLineAndExitCode2) {
  const std::filesystem::path dir = test::scratch("lan_cli");
  for (const std::string args : {"server --model classic", "server --car ../audi_r8", "server --clients 20 --opponents 10",
                                 "server --port 70000", "drive --connect nohostport", "drive --connect 127.0.0.1:0",
                                 "drive --connect 127.0.0.1:99999", "drive --connect 127.0.0.1:24680 --name ' spaced'",
                                 "drive --connect 127.0.0.1:24680 --laps 3", "drive --connect 127.0.0.1:24680 --record r.rlr",
                                 "play --connect nohostport", "play --connect 127.0.0.1:24680 --laps 3",
                                 "play --connect 127.0.0.1:24680 --track default", "play --connect 127.0.0.1:24680 --mode race",
                                 "play --connect 127.0.0.1:24680 --name ' spaced'"}) {
    const test::CommandRun r = test::runRedline(dir, args);
    EXPECT_EQ(r.code, 2) << args << ": " << r.err;
    EXPECT_EQ(test::lines(r.err), 1) << args << ": " << r.err;
  }
}

TEST(LanCli, NoServerThereIsARuntimeFailure) {
  const std::filesystem::path dir = test::scratch("lan_cli_none");
  // A port on loopback nobody listens on (UDP: no refusal comes back, the connect times out).
  const test::CommandRun r = test::runRedline(dir, "drive --connect 127.0.0.1:9 --json");
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_NE(r.err.find("no answer"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty());
}

}  // namespace
}  // namespace redline

namespace redline {
namespace {

// The seam with the leaderboard service (app/net/leaderboard_hook.h): a 0x40-0x4F message on
// channel 2 reaches the hook undecoded with its sender's id, and the hook's reply comes back
// on channel 2; on another channel it is not the hook's.
TEST(LanServer, LeaderboardMessagesOnChannel2GoToTheHookAndItsReplyComesBack) {
  net::ServerSettings settings = shortLoopServer(1, 2);
  settings.start_after_s = 3600;  // Held in the lobby: the hook serves there too.
  net::RaceServer server(test::shortLoop(), test::shippedR8(), settings);
  ASSERT_TRUE(server.open().ok());
  std::vector<std::pair<std::uint32_t, std::vector<std::uint8_t>>> seen;
  server.setLeaderboardHook([&seen](std::uint32_t id, std::span<const std::uint8_t> m) {
    seen.emplace_back(id, std::vector<std::uint8_t>(m.begin(), m.end()));
    return std::optional<std::vector<std::uint8_t>>(std::vector<std::uint8_t>{0x41, m.back()});
  });
  std::atomic<bool> stop{false};
  std::thread host([&] { server.run(&stop); });
  ASSERT_TRUE(net::ensureEnet());
  net::HostPtr client(enet_host_create(nullptr, 1, net::kChannelCount, 0, 0));
  ENetAddress address{};
  enet_address_set_host(&address, "127.0.0.1");
  address.port = server.port();
  ENetPeer* peer = enet_host_connect(client.get(), &address, net::kChannelCount, 0);
  ENetEvent event;
  ASSERT_GT(enet_host_service(client.get(), &event, 5000), 0);
  ASSERT_EQ(event.type, ENET_EVENT_TYPE_CONNECT);
  net::sendBytes(peer, net::kControlChannel, {0x40, 9}, true);      // Wrong channel: not the hook's.
  net::sendBytes(peer, net::kLeaderboardChannel, net::encodeMessage(net::Ping{5}), true);  // Not its type.
  net::sendBytes(peer, net::kLeaderboardChannel, {0x4F, 1, 2, 7}, true);
  std::vector<std::uint8_t> reply;
  std::uint8_t reply_channel = 255;
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (reply.empty() && std::chrono::steady_clock::now() < until) {
    if (enet_host_service(client.get(), &event, 10) > 0 && event.type == ENET_EVENT_TYPE_RECEIVE) {
      reply.assign(event.packet->data, event.packet->data + event.packet->dataLength);
      reply_channel = event.channelID;
      enet_packet_destroy(event.packet);
    }
  }
  stop = true;
  host.join();
  ASSERT_EQ(seen.size(), 1u);
  EXPECT_EQ(seen[0].second, (std::vector<std::uint8_t>{0x4F, 1, 2, 7}));
  EXPECT_GT(seen[0].first, 0u);
  EXPECT_EQ(reply, (std::vector<std::uint8_t>{0x41, 7}));
  EXPECT_EQ(reply_channel, net::kLeaderboardChannel);
  EXPECT_EQ(server.stats().out_of_turn, 2);
}

}  // namespace
}  // namespace redline

namespace redline {
namespace {

// Issue 20 item 2's window client: `play --connect --autopilot --json` offscreen, its car
// predicted and corrected, beside a `drive --connect` bot, 1 lap: the race finishes, and the
// window's classification is the server's, key for key; its prediction was compared with the
// server's snapshots.
TEST(LanRace, TheWindowClientRacesABotAndHasTheServersClassification) {
  const std::filesystem::path dir = test::scratch("lan_window");
  net::RaceServer server(test::shortLoop(), test::shippedR8(), shortLoopServer(1, 2));
  ASSERT_TRUE(server.open().ok());
  RaceClassification result;
  std::thread host([&] { result = server.run(); });
  const pid_t bot = spawnClient(server.port(), "Bot", dir / "bot");
  // As every windowed test's: the GL driver (Mesa) keeps allocations to the process's end, which
  // LeakSanitizer would report as the game's.
  const std::string env = "SDL_VIDEODRIVER=offscreen SDL_AUDIODRIVER=dummy ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 XDG_CONFIG_HOME=" +
                          (dir / "config").string();
  const test::CommandRun play =
      test::runRedline(dir, "play --connect 127.0.0.1:" + std::to_string(server.port()) + " --autopilot --json --name Window", env);
  int status = 0;
  ::waitpid(bot, &status, 0);
  host.join();
  if (play.err.find("cannot open the game window") != std::string::npos) GTEST_SKIP() << play.err;
  ASSERT_EQ(play.code, 0) << play.err;
  ASSERT_TRUE(result.finished);
  ASSERT_EQ(result.cars.size(), 2u);
  // The bot finishes. The window's car runs its ticks in the frame loop (net_window.cpp): on a
  // machine starved enough for a few frames a second its inputs leave in bursts, the server holds
  // the last one between them, and the car may end retired (seen once, in the suite at -j 2 with a
  // game played beside it). What it must show either way is the server's classification, key for
  // key.
  for (const ClassifiedCar& c : result.cars) {
    if (c.name == "Bot") {
      EXPECT_EQ(c.status, CarRaceStatus::Finished) << c.name;
    }
    std::printf("%s: %s\n", c.name.c_str(), carRaceStatusName(c.status));
  }
  const Json j = Json::parse(play.out);
  EXPECT_EQ(j["race"], raceClassificationJson(result));
  EXPECT_EQ(j["name"], "Window");
  // Snapshots at 30 Hz over a lap of some 40 s: hundreds compared with our history.
  const Json& p = j["prediction"];
  std::printf("window client: %s\n", p.dump().c_str());
  // How near it stayed depends on the frame rate (ticks run in the frame loop: a slow machine
  // sends its inputs in bursts, and the server holds the last one meanwhile), so it is printed,
  // not judged; that it compared and counted is.
  EXPECT_GT(p["compared"].get<int>(), 0);
  EXPECT_LE(p["corrections"].get<int>(), p["compared"].get<int>());
  EXPECT_GT(p["ticks"].get<int>(), 240 * 20);  // A lap of the short loop is over 20 s.
  EXPECT_GT(j["ping_ms"].get<double>(), 0.0);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  EXPECT_EQ(Json::parse(test::slurp(dir / "bot"))["race"], raceClassificationJson(result));
}

}  // namespace
}  // namespace redline
