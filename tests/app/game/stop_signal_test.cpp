// `kill PID` (SIGTERM) on `redline play` mid-race: the game stops at once and cleanly rather
// than turning the signal into a window close that waits on the results screen. Offscreen, the
// autopilot driving, on the short test loop; the signal goes once the first lap is in the
// records database. Exit 0 (stop_signal.h says why), the player retired from the race, and the
// database intact with every lap the game said it stored. The time from the signal to the exit
// is printed, not judged (timings are never pass/fail here): the bound below only turns a game
// that no longer stops into a failure rather than a hung test.

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdlib>
#include <thread>

#include "app/run_redline.h"
#include "assets/records/lap_store.h"

namespace redline {
namespace {

using Clock = std::chrono::steady_clock;

std::size_t storedLaps(const std::filesystem::path& db) {
  if (!std::filesystem::exists(db)) return 0;
  const Result<LapStore> store = LapStore::open(db, LapStore::Mode::ExistingOnly, "records");
  if (!store) return 0;
  const Result<std::vector<StoredLap>> laps = store.value().allLaps();
  return laps ? laps.value().size() : 0;
}

TEST(PlayStopSignal, SigtermMidRaceStopsTheGameCleanlyWithTheLapsStored) {
  const std::filesystem::path dir = test::scratch("play_stop_signal");
  std::filesystem::create_directories(dir / "config");
  const std::filesystem::path db = dir / "xdg" / "redline" / "records.db";
  const std::string track = std::string(REDLINE_TEST_DATA_DIR) + "/tracks/short_loop.toml";
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    setenv("SDL_VIDEODRIVER", "offscreen", 1);
    setenv("ASAN_OPTIONS", "detect_leaks=0:abort_on_error=1", 1);
    setenv("XDG_CONFIG_HOME", (dir / "config").c_str(), 1);
    setenv("XDG_DATA_HOME", (dir / "xdg").c_str(), 1);
    const int out = open((dir / "out").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err = open((dir / "err").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int in = open("/dev/null", O_RDONLY);
    dup2(out, 1);
    dup2(err, 2);
    dup2(in, 0);
    execl(REDLINE_BINARY, REDLINE_BINARY, "play", "--mode", "race", "--opponents", "2", "--laps", "5", "--autopilot",
          "--json", "--fps-cap", "60", "--track", track.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  // Mid-race: the first lap stored (about 30 s of driving, a few minutes at most on a loaded
  // machine), the game still running.
  int status = 0;
  bool exited = false;
  const auto started = Clock::now();
  while (storedLaps(db) == 0 && Clock::now() - started < std::chrono::minutes(6)) {
    if (waitpid(pid, &status, WNOHANG) == pid) {
      exited = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(250));
  }
  if (exited) {
    const std::string err = test::slurp(dir / "err");
    if (err.find("cannot open the game window") != std::string::npos) GTEST_SKIP() << err;
    FAIL() << "the game ended before it was sent SIGTERM:\n" << err;
  }
  const std::size_t before = storedLaps(db);
  ASSERT_GE(before, 1u) << test::slurp(dir / "err");
  ASSERT_EQ(kill(pid, SIGTERM), 0);
  const auto sent = Clock::now();
  while (!exited && Clock::now() - sent < std::chrono::seconds(30)) {
    if (waitpid(pid, &status, WNOHANG) == pid) exited = true;
    else std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  if (!exited) {
    kill(pid, SIGKILL);
    waitpid(pid, &status, 0);
    FAIL() << "still running 30 s after SIGTERM (the results screen waiting?):\n" << test::slurp(dir / "err");
  }
  const double took_s = std::chrono::duration<double>(Clock::now() - sent).count();
  std::cout << "SIGTERM to exit: " << took_s << " s\n";
  RecordProperty("sigterm_to_exit_s", std::to_string(took_s));

  const std::string err = test::slurp(dir / "err");
  ASSERT_TRUE(WIFEXITED(status)) << "killed by the signal rather than stopping:\n" << err;
  EXPECT_EQ(WEXITSTATUS(status), 0) << err;
  EXPECT_NE(err.find("SIGTERM: stopping"), std::string::npos) << err;
  const nlohmann::json j = nlohmann::json::parse(test::slurp(dir / "out"));
  EXPECT_EQ(j["stopped_by"], "SIGTERM");
  // Out of the race, as by Quit: the player's car retired (a DNF), the race not finished.
  const nlohmann::json& race = j["race"];
  EXPECT_FALSE(race["finished"].get<bool>());
  const int me = race["player_position"].get<int>();
  ASSERT_GE(me, 1);
  EXPECT_EQ(race["classification"][static_cast<std::size_t>(me - 1)]["status"], "retired");
  // The database opens, intact, with every lap the game stored, the one seen before the signal
  // included.
  const std::size_t after = storedLaps(db);
  EXPECT_GE(after, before);
  EXPECT_EQ(static_cast<int>(after), j["laps_stored"].get<int>());
}

}  // namespace
}  // namespace redline
