// The window client's network and sim thread (app/net/net_window_thread.h), its tick clock
// (net_window_ticks.h) and its input mailbox (net_window_input.h). The clock and the mailbox on a
// fake clock; the thread against a server of the test's own (it records when each input
// message came) and against the race server, with a frame loop that draws 5 frames a second.

#include "app/net/net_window_thread.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <thread>
#include <vector>

#include "app/net/enet_host.h"
#include "app/net/message_codec.h"
#include "app/net/net_window_input.h"
#include "app/net/net_window_ticks.h"
#include "app/net/race_server.h"
#include "app/run_redline.h"
#include "sim/race/race_control.h"
#include "test_car.h"
#include "test_track.h"

namespace redline::net {
namespace {

constexpr double kTickS = 1.0 / 240;
// The frame loop these tests stand for: the software rasteriser under load, 5 frames a second.
constexpr auto kSlowFrame = std::chrono::milliseconds(200);

TEST(TickClock, RunsOneTickPerTickOfItsClockFromTheStart) {
  TickClock ticks(10.0, kTickS, 0.25);
  const double e = 1e-9;  // A clock read a nanosecond past a tick's due time (10 + dt rounds).
  EXPECT_FALSE(ticks.next(10.0));  // Tick 1 is due a tick after the start.
  EXPECT_FALSE(ticks.next(10.0 + 0.5 * kTickS));
  EXPECT_EQ(ticks.next(10.0 + kTickS + e), 1u);
  EXPECT_FALSE(ticks.next(10.0 + 1.5 * kTickS));  // Once, however often it is asked.
  EXPECT_EQ(ticks.next(10.0 + 2 * kTickS + e), 2u);
  EXPECT_NEAR(ticks.nextDueS(), 10.0 + 3 * kTickS, 1e-12);
  EXPECT_NEAR(ticks.alpha(10.0 + 2.25 * kTickS), 0.25, 1e-6);
  EXPECT_DOUBLE_EQ(ticks.alpha(10.0 + 9 * kTickS), 1.0);  // Clamped: the car is not drawn ahead.
  EXPECT_EQ(ticks.skipped(), 0);
}

TEST(TickClock, AStallShorterThanTheCatchUpIsRunTickByTick) {
  TickClock ticks(0.0, kTickS, 0.25);
  ASSERT_EQ(ticks.next(kTickS), 1u);
  // Held up for 0.1 s (24 ticks): every tick owed is run, in order, at once.
  const double now = 0.1 + kTickS + 1e-9;
  std::vector<std::uint32_t> run;
  while (const std::optional<std::uint32_t> t = ticks.next(now)) run.push_back(*t);
  ASSERT_EQ(run.size(), 24u);
  for (std::size_t k = 0; k < run.size(); ++k) EXPECT_EQ(run[k], k + 2);
  EXPECT_EQ(ticks.skipped(), 0);
}

TEST(TickClock, AStallPastTheCatchUpSkipsTheTicksBeforeIt) {
  TickClock ticks(0.0, kTickS, 0.25);
  ASSERT_EQ(ticks.next(kTickS), 1u);
  // 2 s late: the 0.25 s (60 ticks) before now are run, the 419 before those skipped.
  const double now = 2.0 + 1e-9;
  std::vector<std::uint32_t> run;
  while (const std::optional<std::uint32_t> t = ticks.next(now)) run.push_back(*t);
  ASSERT_EQ(run.size(), 60u);
  EXPECT_EQ(run.front(), 421u);
  EXPECT_EQ(run.back(), 480u);
  EXPECT_EQ(ticks.skipped(), 419);
}

TEST(InputMailbox, ATickTakesTheLatestControlsAndAGearRequestOnce) {
  InputMailbox box;
  EXPECT_EQ(box.take().throttle, 0.0f);  // Nothing posted: no controls.
  DriverInput up;
  up.throttle = 0.4f;
  up.gear = GearRequest::Up;
  box.post(up);
  DriverInput later;
  later.throttle = 0.7f;
  later.steer = -0.2f;
  box.post(later);  // The next frame, no gear asked: the Up still waits.
  const DriverInput first = box.take();
  EXPECT_EQ(first.throttle, 0.7f);
  EXPECT_EQ(first.steer, -0.2f);
  EXPECT_EQ(first.gear, GearRequest::Up);
  const DriverInput second = box.take();  // The next tick: the same hands, the gear taken.
  EXPECT_EQ(second.throttle, 0.7f);
  EXPECT_EQ(second.gear, GearRequest::None);
  EXPECT_EQ(box.posted(), 2);
}

// A frame loop at 5 frames a second and the ticks at 240 Hz on one fake clock, as the thread
// runs them: every tick has an input, the latest posted before it, and a gear asked in a frame
// is taken by one tick.
TEST(InputMailbox, EveryTickOfASlowFrameLoopHasTheLatestFramesInput) {
  InputMailbox box;
  TickClock ticks(0.0, kTickS, 0.25);
  std::vector<float> taken;
  int gears = 0;
  float posted = 0;
  for (int frame = 0; frame < 10; ++frame) {
    const double frame_s = frame * 0.2;
    DriverInput in;
    posted = static_cast<float>(frame) / 10;
    in.steer = posted;
    in.gear = frame == 3 ? GearRequest::Down : GearRequest::None;
    box.post(in);
    // The thread's wakes until the next frame, one a tick.
    for (double now = frame_s; now < frame_s + 0.2 - 1e-9; now += kTickS) {
      while (const std::optional<std::uint32_t> t = ticks.next(now + 1e-9)) {
        const DriverInput got = box.take();
        EXPECT_EQ(got.steer, posted) << "tick " << *t;
        gears += got.gear == GearRequest::Down ? 1 : 0;
        taken.push_back(got.steer);
      }
    }
  }
  EXPECT_EQ(gears, 1);
  EXPECT_GE(taken.size(), 10u * 48 - 1);  // 48 ticks a frame: none waits for the frames.
  EXPECT_EQ(ticks.skipped(), 0);
}

// A server of the test's own: welcomes one client, starts the race at once, answers pings, and
// notes when each InputBatch came and which ticks it carried. No physics: the thread is judged
// on what it sends, not on a car.
struct InputLog {
  double start_s = 0;  ///< When RaceStart was sent (the log's clock).
  std::vector<double> arrived_s;
  std::vector<std::uint32_t> last_tick;
  std::vector<std::size_t> count;
};

InputLog serveInputs(ENetHost* host, const std::atomic<bool>& stop) {
  InputLog log;
  const auto t0 = std::chrono::steady_clock::now();
  auto now = [t0] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  ENetEvent event;
  while (!stop.load()) {
    if (enet_host_service(host, &event, 1) <= 0) continue;
    if (event.type == ENET_EVENT_TYPE_CONNECT) keepUnreliableFlowing(event.peer);
    if (event.type != ENET_EVENT_TYPE_RECEIVE) continue;
    const Result<Message> m = decodeMessage(std::span<const std::uint8_t>(event.packet->data, event.packet->dataLength));
    enet_packet_destroy(event.packet);
    if (!m) continue;
    if (std::holds_alternative<Hello>(m.value())) {
      Welcome w;
      w.track = "short loop";
      w.car = "audi_r8";
      sendBytes(event.peer, kControlChannel, encodeMessage(w), true);
    } else if (const Ready* r = std::get_if<Ready>(&m.value()); r && r->ready && log.start_s == 0) {
      RaceStart start;
      start.names = {"Window"};
      sendBytes(event.peer, kControlChannel, encodeMessage(start), true);
      enet_host_flush(host);
      log.start_s = now();
    } else if (const InputBatch* b = std::get_if<InputBatch>(&m.value())) {
      log.arrived_s.push_back(now());
      log.last_tick.push_back(b->last_tick);
      log.count.push_back(b->inputs.size());
    } else if (const Ping* p = std::get_if<Ping>(&m.value())) {
      sendBytes(event.peer, kRaceChannel, encodeMessage(Pong{p->client_ms, 0}), false);
      enet_host_flush(host);
    }
  }
  return log;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}

// The frame loop sleeps 200 ms between frames; the inputs still leave 60 times a second, each
// message with the 8 ticks before it, so every tick reaches the server, and each message comes
// a tick or so after its last tick was due, not a frame later; the ping is the wire's, not a
// frame's.
TEST(NetWindowThread, InputsLeaveAtTheTickCadenceWhileTheFrameLoopSleeps) {
  Result<HostPtr> host = listenOn(0, 4, kChannelCount);
  ASSERT_TRUE(host.ok());
  const std::uint16_t port = host.value()->address.port;
  std::atomic<bool> stop{false};
  InputLog log;
  std::thread server([&] { log = serveInputs(host.value().get(), stop); });

  Result<WindowLink> link = WindowLink::connect("127.0.0.1:" + std::to_string(port), "Window", false);
  ASSERT_TRUE(link.ok());
  NetWindowThread thread(std::move(link.value()), {});
  thread.prepare(test::shortLoop(), test::shippedR8());
  thread.wantReady(true);
  NetWindowView view;
  for (int frame = 0; frame < 60 && !view.placed; ++frame) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    view = thread.view(thread.nowS());
  }
  ASSERT_TRUE(view.placed) << "the race did not start";
  for (int frame = 0; frame < 15; ++frame) {  // 3 s of frames at 5 a second.
    DriverInput in;
    in.brake = 1;
    in.steer = static_cast<float>(frame % 3) / 4;
    thread.post(in);
    std::this_thread::sleep_for(kSlowFrame);
  }
  view = thread.view(thread.nowS());
  thread.stop();
  stop = true;
  server.join();

  ASSERT_GT(log.arrived_s.size(), 100u);
  // Every tick from the first to the last sent is in some message (8 a message, sent every 4).
  std::uint32_t covered = 0;
  for (std::size_t k = 0; k < log.last_tick.size(); ++k) {
    const std::uint32_t first = log.last_tick[k] + 1 - static_cast<std::uint32_t>(log.count[k]);
    EXPECT_LE(first, covered + 1) << "ticks " << covered + 1 << ".." << first - 1 << " never sent";
    covered = std::max(covered, log.last_tick[k]);
  }
  EXPECT_EQ(covered, log.last_tick.back());
  EXPECT_EQ(view.thread.ticks_skipped, 0);
  // Each message's lateness: its arrival less when its last tick was due (the race's start on
  // the server's clock, which leads the client's by the RaceStart's trip). Frame-bound sending
  // made the median about half a frame (100 ms); a thread of its own, a tick or two.
  std::vector<double> late_s;
  for (std::size_t k = 0; k < log.arrived_s.size(); ++k) late_s.push_back(log.arrived_s[k] - (log.start_s + log.last_tick[k] * kTickS));
  const double median_late_s = median(late_s);
  std::printf("inputs: %zu messages, ticks 1..%u; lateness median %.1f ms, max %.1f ms; ping %.1f ms (median %.1f); "
              "thread %lld ticks, %lld late, max %.1f ms late, %lld wakes\n",
              log.arrived_s.size(), covered, median_late_s * 1000, *std::max_element(late_s.begin(), late_s.end()) * 1000,
              view.ping_ms, view.median_ping_ms, static_cast<long long>(view.thread.ticks_run),
              static_cast<long long>(view.thread.late_ticks), view.thread.max_late_s * 1000,
              static_cast<long long>(view.thread.wakes));
  EXPECT_LT(median_late_s, 0.5 * kSlowFrame.count() / 1000.0);
  // Pongs are taken as they come: the ping is not a frame long.
  EXPECT_GT(view.median_ping_ms, 0.0);
  EXPECT_LT(view.median_ping_ms, 0.5 * static_cast<double>(kSlowFrame.count()));
}

// Against the race server, with the same slow frame loop: the player waits on the brakes for the
// lights, then drives off. The server takes the inputs a tick at a time as they come, so the
// prediction stays near it; corrections come where the server held or dropped an input (its
// queue empty or over full: a thread starved by the machine, either one), printed with them.
TEST(NetWindowThread, ASlowFrameLoopsCarStaysWhereTheRaceServerHasIt) {
  ServerSettings s;
  s.port = 0;
  s.track = "short loop";
  s.laps = 1;
  s.min_clients = 1;
  RaceServer server(test::shortLoop(), test::shippedR8(), s);
  ASSERT_TRUE(server.open().ok());
  std::atomic<bool> stop{false};
  std::thread host([&] { server.run(&stop); });

  Result<WindowLink> link = WindowLink::connect("127.0.0.1:" + std::to_string(server.port()), "Window", false);
  ASSERT_TRUE(link.ok());
  NetWindowThread thread(std::move(link.value()), {});
  thread.prepare(test::shortLoop(), test::shippedR8());
  thread.wantReady(true);
  NetWindowView view;
  PredictionStats at_lights_out;  // The comparisons before, of a car at rest on the grid, left out.
  int racing_frames = 0;
  for (int frame = 0; frame < 200 && racing_frames < 20; ++frame) {  // 4 s of driving.
    view = thread.view(thread.nowS());
    const bool racing = view.latest && view.latest->phase == RacePhase::Racing;
    DriverInput in = RaceControl::holdOnGrid();
    if (racing) {
      if (racing_frames == 0) at_lights_out = view.prediction;
      in = {};
      in.throttle = 0.6f;
      in.steer = static_cast<float>(0.05 * std::sin(racing_frames));
      ++racing_frames;
    }
    thread.post(in);
    std::this_thread::sleep_for(kSlowFrame);
  }
  view = thread.view(thread.nowS());
  thread.stop();
  stop = true;
  host.join();
  ASSERT_EQ(racing_frames, 20) << "the race did not start";
  EXPECT_GT(view.drawn.state.forward_speed_mps, 5.0);  // It drove off: the comparisons are of a car moving.
  PredictionStats p = view.prediction;
  p.compared -= at_lights_out.compared;
  p.corrections -= at_lights_out.corrections;
  p.sum_error_m -= at_lights_out.sum_error_m;
  const double mean_error_m = p.compared > 0 ? p.sum_error_m / static_cast<double>(p.compared) : 0;
  std::printf("prediction: %lld compared, %lld corrections, mean error %.3f m, max %.2f m; server held %lld ticks, "
              "dropped %lld; thread %lld late ticks (max %.1f ms)\n",
              static_cast<long long>(p.compared), static_cast<long long>(p.corrections), mean_error_m, p.max_error_m,
              static_cast<long long>(view.thread.server_held_ticks), static_cast<long long>(view.thread.server_dropped_ticks),
              static_cast<long long>(view.thread.late_ticks), view.thread.max_late_s * 1000);
  // 4 s of snapshots at 30 a second, nearly all matched to our history.
  EXPECT_GT(p.compared, 60);
  EXPECT_LE(p.corrections, p.compared);
  // A car a frame's burst of inputs behind (the frame loop's ticks: 48 at a time) is metres off
  // at 20 m/s; one whose inputs came a tick at a time is centimetres off, a tick's travel at worst
  // where the server held one.
  EXPECT_LT(mean_error_m, 0.5);
}

// `kill` on `play --connect` mid-race (the autopilot driving, offscreen): the frame loop sees the
// signal (stop_signal.h; the network thread has it blocked), the thread leaves the server and
// ends, and the game exits 0 saying so; the server hands the car to its AI. The bound on the
// wait only turns a hang into a failure.
TEST(PlayConnect, SigtermMidRaceLeavesTheServerAndExitsZero) {
  const std::filesystem::path dir = test::scratch("play_connect_stop");
  std::filesystem::create_directories(dir / "config");
  ServerSettings s;
  s.port = 0;
  s.track = std::string(REDLINE_TEST_DATA_DIR) + "/tracks/short_loop.toml";
  s.laps = 3;
  s.min_clients = 1;
  RaceServer server(test::shortLoop(), test::shippedR8(), s);
  ASSERT_TRUE(server.open().ok());
  std::atomic<bool> stop{false};
  std::thread host([&] { server.run(&stop); });
  const std::string connect = "127.0.0.1:" + std::to_string(server.port());
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    setenv("SDL_VIDEODRIVER", "offscreen", 1);
    setenv("SDL_AUDIODRIVER", "dummy", 1);
    setenv("ASAN_OPTIONS", "detect_leaks=0:abort_on_error=1", 1);
    setenv("XDG_CONFIG_HOME", (dir / "config").c_str(), 1);
    setenv("XDG_DATA_HOME", (dir / "xdg").c_str(), 1);
    const int out = open((dir / "out").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err = open((dir / "err").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(out, 1);
    dup2(err, 2);
    execl(REDLINE_BINARY, REDLINE_BINARY, "play", "--connect", connect.c_str(), "--autopilot", "--json", "--name", "Window",
          static_cast<char*>(nullptr));
    _exit(127);
  }
  int status = 0;
  bool exited = false;
  const auto began = std::chrono::steady_clock::now();
  // Racing, past the lights (about 9 s): the thread has ticks, inputs and snapshots in flight.
  while (!exited && (!server.racing() || std::chrono::steady_clock::now() - began < std::chrono::seconds(20)) &&
         std::chrono::steady_clock::now() - began < std::chrono::minutes(3)) {
    exited = waitpid(pid, &status, WNOHANG) == pid;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  if (exited) {
    stop = true;
    host.join();
    const std::string err = test::slurp(dir / "err");
    if (err.find("cannot open the game window") != std::string::npos) GTEST_SKIP() << err;
    FAIL() << "the game ended before it was sent SIGTERM:\n" << err;
  }
  ASSERT_TRUE(server.racing());
  ASSERT_EQ(kill(pid, SIGTERM), 0);
  const auto sent = std::chrono::steady_clock::now();
  while (!exited && std::chrono::steady_clock::now() - sent < std::chrono::seconds(60)) {
    exited = waitpid(pid, &status, WNOHANG) == pid;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  if (!exited) kill(pid, SIGKILL);
  std::printf("SIGTERM to exit: %.2f s\n", std::chrono::duration<double>(std::chrono::steady_clock::now() - sent).count());
  // The client waited for the server's answer to its disconnect before exiting; a moment more
  // for the server's loop, then its stats are read once it has returned.
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  stop = true;
  host.join();
  ASSERT_TRUE(exited) << "still running a minute after SIGTERM";
  const std::string err = test::slurp(dir / "err");
  ASSERT_TRUE(WIFEXITED(status)) << err;
  EXPECT_EQ(WEXITSTATUS(status), 0) << err;
  EXPECT_NE(err.find("SIGTERM: stopping"), std::string::npos) << err;
  const nlohmann::json j = nlohmann::json::parse(test::slurp(dir / "out"));
  EXPECT_EQ(j["stopped_by"], "SIGTERM");
  EXPECT_GT(j["thread"]["ticks_run"].get<int>(), 240 * 5);
  EXPECT_FALSE(j.contains("race"));  // Stopped before the flag: no classification.
  // The server saw the client go (a disconnect, not ENet's 10-30 s timeout) and gave its car to the AI.
  EXPECT_EQ(server.stats().handed_to_ai, std::vector<int>{0});
}

}  // namespace
}  // namespace redline::net
