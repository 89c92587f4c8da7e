// The player's laps go into the records as the race runs, and a run killed at any moment keeps
// every lap it had reported stored.

#include "app/records/lap_recorder.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <map>
#include <random>
#include <set>
#include <thread>

#include "assets/track_builder.h"
#include "assets/track_spec.h"
#include "test_car.h"
#include "scratch_dir.h"
#include "test_track.h"

namespace redline {
namespace {

namespace fs = std::filesystem;

fs::path scratchDb(const std::string& name) {
  const fs::path dir = test::scratchDir("lap_recorder");
  const fs::path db = dir / name;
  for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(db.string() + suffix);
  return db;
}

LapStore openStore(const fs::path& db) {
  Result<LapStore> s = LapStore::open(db, LapStore::Mode::CreateIfMissing, "--db");
  EXPECT_TRUE(s.ok()) << (s.ok() ? "" : s.error().message());
  return std::move(s.value());
}

RunIdentity run(const std::string& driver) {
  return RunIdentity{driver, "audi_r8", "sim", 0x144da00b1370cfabULL, false, "Short Loop"};
}

LapRecord lapRecord(int n, double t) { return LapRecord{n, t, {t / 3, t / 3, t / 3}}; }

using test::shortLoop;

}  // namespace

TEST(LapRecorder, StoresThePlayersValidLapsOnly) {
  const fs::path db = scratchDb("valid.db");
  LapStore store = openStore(db);
  LapRecorder recorder(store, run("Alice"));
  CarRaceResult so_far;
  so_far.wall_hits = 1;
  recorder.onLap(0, lapRecord(1, 30.5), so_far);  // Clean but for one wall contact: stored.
  recorder.onLap(1, lapRecord(1, 29.0), so_far);  // Another car: the field, not the player.
  so_far.resets = 1;
  recorder.onLap(0, lapRecord(2, 45.0), so_far);  // Put back on the road during it: void.
  so_far.wall_hits = 4;
  recorder.onLap(0, lapRecord(3, 30.1), so_far);  // Three contacts, no reset: stored.
  EXPECT_EQ(recorder.committed(), 2);
  EXPECT_FALSE(recorder.error());

  const std::vector<StoredLap> laps = store.allLaps().value();
  ASSERT_EQ(laps.size(), 2u);
  EXPECT_EQ(laps[0].lap, 1);
  EXPECT_EQ(laps[0].lap_s, 30.5);
  EXPECT_EQ(laps[0].wall_hits, 1);
  EXPECT_EQ(laps[1].lap, 3);
  EXPECT_EQ(laps[1].wall_hits, 3);
  EXPECT_EQ(laps[1].driver, "Alice");
  EXPECT_EQ(laps[1].track, "Short Loop");
  EXPECT_EQ(laps[1].sectors_s.size(), 3u);
  EXPECT_EQ(laps[1].date.size(), 20u);  // 2026-12-13T05:37:39Z
  EXPECT_EQ(laps[1].date.back(), 'Z');
}

TEST(LapRecorder, EachLapIsOnDiskBeforeTheRaceGoesOn) {
  // During the race, right after each lap: a second connection already sees it.
  const fs::path db = scratchDb("during.db");
  LapStore store = openStore(db);
  LapRecorder recorder(store, run("Alice"));
  LapStore reader = openStore(db);
  std::vector<std::size_t> seen_by_reader;
  recorder.on_committed = [&](const StoredLap&, std::int64_t) {
    seen_by_reader.push_back(reader.allLaps().value().size());
  };
  RaceOptions options;
  options.laps = 3;
  options.on_lap = [&](int car, const LapRecord& lap, const CarRaceResult& so_far) {
    recorder.onLap(car, lap, so_far);
  };
  const RaceResult r = runRace(shortLoop(), test::shippedR8(), options);
  ASSERT_EQ(r.cars[0].laps.size(), 3u);
  EXPECT_EQ(seen_by_reader, (std::vector<std::size_t>{1, 2, 3}));
  const std::vector<StoredLap> laps = reader.allLaps().value();
  for (std::size_t k = 0; k < laps.size(); ++k) EXPECT_EQ(laps[k].lap_s, r.cars[0].laps[k].time_s);
}

// The child races the short loop for ever, storing each lap through the same recorder `drive`
// uses, and writes each committed lap's number down a pipe. The parent kills it with SIGKILL at
// a random moment after its first lap, fifty times into one database, then checks that the file
// is sound and that every lap any child reported is in it.
TEST(LapRecorder, KilledFiftyTimesMidRaceTheRecordsKeepEveryCommittedLap) {
  const fs::path db = scratchDb("killed.db");
  const Track& track = shortLoop();  // Built before forking, so each child starts racing at once.
  const CarSettings& car = test::shippedR8();
  std::mt19937 random(20261213);
  // Up to two laps' worth of wall time after the first lap, in microseconds, so that kills land
  // in the physics, between laps and inside commits alike.
  std::uniform_int_distribution<int> delay_us(0, 150000);
  std::map<std::string, std::set<int>> reported;  // Driver -> laps reported committed.
  constexpr int kRuns = 50;
  for (int k = 0; k < kRuns; ++k) {
    const std::string driver = "Killed " + std::to_string(k);
    int fds[2];
    ASSERT_EQ(::pipe(fds), 0);
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      ::close(fds[0]);
      Result<LapStore> store = LapStore::open(db, LapStore::Mode::CreateIfMissing, "--db");
      if (!store) ::_exit(3);
      LapRecorder recorder(store.value(), run(driver));
      recorder.on_committed = [fd = fds[1]](const StoredLap& lap, std::int64_t) {
        const std::int32_t n = lap.lap;
        if (::write(fd, &n, sizeof n) != sizeof n) ::_exit(4);
      };
      RaceOptions options;
      options.laps = 1000;
      options.on_lap = [&recorder](int i, const LapRecord& lap, const CarRaceResult& so_far) {
        recorder.onLap(i, lap, so_far);
        if (recorder.error()) ::_exit(5);
      };
      runRace(track, car, options);
      ::_exit(6);  // A thousand laps before the kill: the parent never waited that long.
    }
    ::close(fds[1]);
    std::set<int>& laps = reported[driver];
    const auto readReports = [&](int timeout_ms) {
      pollfd p{fds[0], POLLIN, 0};
      while (::poll(&p, 1, timeout_ms) > 0) {
        std::int32_t n = 0;
        if (::read(fds[0], &n, sizeof n) != sizeof n) return;  // EOF: the child is gone.
        laps.insert(n);
        timeout_ms = 0;
      }
    };
    // Wait for the first committed lap (a minute is far more than a lap ever takes).
    for (int waited_ms = 0; laps.empty() && waited_ms < 60000; waited_ms += 100) readReports(100);
    ASSERT_FALSE(laps.empty()) << "run " << k << ": the child reported no lap";
    std::this_thread::sleep_for(std::chrono::microseconds(delay_us(random)));
    ASSERT_EQ(::kill(child, SIGKILL), 0);
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFSIGNALED(status)) << "run " << k << ": the child exited " << WEXITSTATUS(status)
                                     << " before it was killed";
    readReports(0);  // What it wrote before it died is still in the pipe.
    ::close(fds[0]);
  }

  LapStore store = openStore(db);
  EXPECT_EQ(store.integrityCheck(), "ok");
  std::map<std::string, std::set<int>> stored;
  const std::vector<StoredLap> all = store.allLaps().value();
  for (const StoredLap& lap : all) {
    EXPECT_TRUE(stored[lap.driver].insert(lap.lap).second) << lap.driver << " lap " << lap.lap << " twice";
  }
  int reported_laps = 0;
  for (const auto& [driver, laps] : reported) {
    const std::set<int>& have = stored[driver];
    for (int lap : laps) EXPECT_TRUE(have.count(lap)) << driver << ": reported lap " << lap << " is lost";
    // At most the one lap committed in the instant between its commit and its report.
    EXPECT_LE(have.size(), laps.size() + 1) << driver;
    reported_laps += static_cast<int>(laps.size());
  }
  EXPECT_GE(reported_laps, kRuns);
  RecordProperty("laps_reported", reported_laps);
}

}  // namespace redline
