// When a LAN race's peer is gone (issue 20 item 4): judged by whether its messages still come,
// not by ENet's acknowledgements alone. A server and one headless client through the tests' relay
// (lossy_relay.h), no loss, no delay, with a fault put on the link once the race has started.
//
// ENet's timeout watches only acknowledgements of its reliable commands, and mid-race the only
// reliable command either side sends is ENet's own ping (once 0.5 s pass without an
// acknowledgement, one at a time): so it watches one ping and its resends, whose interval
// doubles at each loss. The relay here loses every ping; the inputs and snapshots still flow.

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <optional>
#include <thread>

#include "app/net/race_client.h"
#include "app/net/race_server.h"
#include "lossy_relay.h"
#include "test_car.h"
#include "test_track.h"

namespace redline {
namespace {

const std::string kShortLoop = std::string(REDLINE_TEST_DATA_DIR) + "/tracks/short_loop.toml";

struct SilenceRun {
  net::ServerStats stats;
  std::optional<Result<net::ClientOutcome>> client;
  std::int64_t pings_dropped = 0;
};

// One client races through the relay; a second after the race started `fault` is put on the link,
// and both ends run on for `for_s` before they are stopped.
SilenceRun raceWithAFault(const net::ServerSettings& settings, const net::ClientSettings& client_settings,
                          const std::function<void(test::LossyRelay&)>& fault, double for_s) {
  net::RaceServer server(test::shortLoop(), test::shippedR8(), settings);
  EXPECT_TRUE(server.open().ok());
  test::LossyRelay relay(server.port(), 0.0, 0.0, 1);
  std::atomic<bool> stop{false};
  std::thread host([&] { server.run(&stop); });
  SilenceRun run;
  std::thread client([&] {
    net::ClientSettings s = client_settings;
    s.connect = "127.0.0.1:" + std::to_string(relay.port());
    run.client = net::RaceClient(s).run(&stop);
  });
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (!server.racing() && std::chrono::steady_clock::now() < give_up) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  EXPECT_TRUE(server.racing());
  // RaceStart on its way (racing() is true as it is sent): a second for it to arrive, lossless.
  std::this_thread::sleep_for(std::chrono::seconds(1));
  fault(relay);
  std::this_thread::sleep_for(std::chrono::duration<double>(for_s));
  stop = true;
  client.join();
  host.join();
  run.stats = server.stats();
  run.pings_dropped = relay.pingsDropped();
  return run;
}

net::ServerSettings oneClientServer() {
  net::ServerSettings s;
  s.port = 0;
  s.track = kShortLoop;
  s.laps = 1;
  s.min_clients = 1;
  // ENet's own timeout, short: a server that left it on in the race would drop the client in
  // about 1-3 s of lost pings (after a doubling resend interval reached 32 times its start).
  s.drop_timeout_min_ms = 1000;
  s.drop_timeout_max_ms = 3000;
  return s;
}

TEST(PeerSilence, AClientWhosePingsAloneAreLostIsNotDropped) {
  net::ClientSettings c;
  c.name = "Pingless";
  const SilenceRun run = raceWithAFault(oneClientServer(), c, [](test::LossyRelay& r) { r.dropEnetPings(true); }, 8.0);
  // ENet did ping mid-race, both ways, and lost them all: the fault this test is about happened.
  EXPECT_GT(run.pings_dropped, 2);
  EXPECT_TRUE(run.stats.handed_to_ai.empty()) << "dropped after " << (run.stats.handed_to_ai_tick.empty() ? -1 : run.stats.handed_to_ai_tick[0])
                                              << " race ticks, silent for "
                                              << (run.stats.handed_to_ai_silent_s.empty() ? -1.0 : run.stats.handed_to_ai_silent_s[0]) << " s";
  // The client raced on to the stop, its server never lost.
  ASSERT_TRUE(run.client.has_value());
  ASSERT_FALSE(run.client->ok());
  EXPECT_NE(run.client->error().message().find("stopped"), std::string::npos) << run.client->error().message();
}

// ENet's timeout being off in the race, a client that is really gone (the link cut both ways)
// is dropped by the server's own rule, silent_drop_s after its last message, and the client
// gives the server up by its own, silence_timeout_s.
TEST(PeerSilence, AClientCutOffIsDroppedAfterSilentDropS) {
  net::ServerSettings settings = oneClientServer();
  settings.silent_drop_s = 2;
  net::ClientSettings c;
  c.name = "Unplugged";
  c.silence_timeout_s = 3;
  const SilenceRun run = raceWithAFault(settings, c, [](test::LossyRelay& r) { r.cut(true); }, 5.0);
  ASSERT_EQ(run.stats.handed_to_ai.size(), 1u);
  EXPECT_EQ(run.stats.handed_to_ai[0], 0);
  // Not before 2 s of silence (and within the 5 s the test waited).
  EXPECT_GE(run.stats.handed_to_ai_silent_s[0], 2.0);
  ASSERT_TRUE(run.client.has_value());
  ASSERT_FALSE(run.client->ok());
  EXPECT_NE(run.client->error().message().find("none for 3 s"), std::string::npos) << run.client->error().message();
}

}  // namespace
}  // namespace redline
