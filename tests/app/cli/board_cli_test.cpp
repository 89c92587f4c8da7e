// The verified leaderboard through the redline binary, as a class runs it: `redline
// leaderboard-server`, `drive --server` and `play --server` submitting laps, `leaderboard
// --server` reading the shared board; a server killed with SIGKILL right after acknowledging laps
// has every one of them (on SQLite and on a PostgreSQL server of the test's own); bad input is a
// one-line error naming the flag, exit 2.

#include <signal.h>
#include <sys/types.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <regex>
#include <thread>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "app/records/verified/postgres_records.h"
#include "app/records/verified/throwaway_postgres.h"
#include "app/run_redline.h"
#include "assets/records/lap_store.h"

namespace redline {
namespace {

using test::CommandRun;

const std::string kShortLoop = std::string(REDLINE_TEST_DATA_DIR) + "/tracks/short_loop.toml";

// A leaderboard server in the background; SIGKILLed (the kill test) or SIGTERMed at the end.
class BoardServer {
 public:
  /// `command`: the subcommand serving the board, `leaderboard-server --port 0` or a race
  /// server holding it (`server --board --port P`).
  BoardServer(const std::filesystem::path& dir, const std::string& args,
              const std::string& command = "leaderboard-server --port 0")
      : dir_(dir) {
    std::filesystem::remove(dir / "server.out");
    const std::string cmd = "XDG_DATA_HOME=" + (dir / "xdg").string() + " " + REDLINE_BINARY +
                            " " + command + " --verify-track " + kShortLoop + " " + args + " >" +
                            (dir / "server.out").string() + " 2>" + (dir / "server.err").string() +
                            " </dev/null & echo $! >" + (dir / "server.pid").string();
    if (std::system(cmd.c_str()) != 0) return;
    pid_ = std::stoi(test::slurp(dir / "server.pid"));
    // Its first line says the port it got.
    const std::regex line("UDP port ([0-9]+)");
    for (int i = 0; i < 600 && port_ == 0; ++i) {
      std::smatch m;
      const std::string out = test::slurp(dir / "server.out") + test::slurp(dir / "server.err");
      if (std::regex_search(out, m, line)) port_ = std::stoi(m[1]);
      else std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  }
  ~BoardServer() { stop(SIGTERM); }
  void stop(int signal) {
    if (pid_ <= 0) return;
    ::kill(pid_, signal);
    for (int i = 0; i < 200 && ::kill(pid_, 0) == 0; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
    pid_ = 0;
  }
  [[nodiscard]] std::string address() const { return "127.0.0.1:" + std::to_string(port_); }
  /// Waits (up to 60 s) for a server that ends by itself (`server --races N`).
  void waitForExit() {
    for (int i = 0; i < 1200 && pid_ > 0 && ::kill(pid_, 0) == 0; ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      (void)::waitpid(pid_, nullptr, WNOHANG);
    }
    pid_ = 0;
  }
  [[nodiscard]] int port() const { return port_; }
  [[nodiscard]] std::string err() const { return test::slurp(dir_ / "server.err"); }

 private:
  std::filesystem::path dir_;
  int pid_ = 0;
  int port_ = 0;
};

std::filesystem::path freshDir(const std::string& name) { return test::scratchDir("board_cli/" + name, true); }

CommandRun redline(const std::filesystem::path& dir, const std::string& args) { return test::runRedline(dir, args); }

TEST(BoardCli, DriveSubmitsEachLapAndTheBoardIsShared) {
  const std::filesystem::path dir = freshDir("shared");
  BoardServer server(dir, "--db " + (dir / "board.db").string());
  ASSERT_GT(server.port(), 0) << server.err();
  CommandRun r = redline(dir, "drive --laps 2 --name Alice --track " + kShortLoop + " --server " + server.address() + " --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json drive = nlohmann::json::parse(r.out);
  EXPECT_EQ(drive["board"]["submitted"], 2);
  EXPECT_EQ(drive["board"]["accepted"], 2) << r.err;
  r = redline(dir, "drive --laps 1 --name Bob --car audi_r8 --track " + kShortLoop + " --server " + server.address());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("stored: Bob is"), std::string::npos) << r.err;

  r = redline(dir, "leaderboard --server " + server.address() + " --track " + kShortLoop + " --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json board = nlohmann::json::parse(r.out);
  EXPECT_EQ(board["track"], "Short Loop");
  ASSERT_EQ(board["entries"].size(), 2u) << r.out;
  // Alice's best (lap 2, a flying lap after lap 1's) beats Bob's only lap.
  EXPECT_EQ(board["entries"][0]["driver"], "Alice");
  EXPECT_EQ(board["entries"][0]["rank"], 1);
  EXPECT_EQ(board["entries"][0]["lap_s"], drive["best_lap_s"]);
  EXPECT_EQ(board["entries"][1]["driver"], "Bob");
  EXPECT_EQ(board["entries"][0]["modified"], false);
  // The table, too.
  r = redline(dir, "leaderboard --server " + server.address() + " --track " + kShortLoop);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("Alice"), std::string::npos) << r.out;
}

// `redline server --board`: the LAN race's host serves the same board on its own port, in its
// lobby (a machine that only submits never joins the race).
TEST(BoardCli, TheRaceServerHoldsTheBoardToo) {
  const std::filesystem::path dir = freshDir("race_server");
  BoardServer server(dir, "--db " + (dir / "board.db").string() + " --track " + kShortLoop + " --start-after 600",
                     "server --board --port 24977");
  ASSERT_GT(server.port(), 0) << server.err();
  CommandRun r = redline(dir, "drive --laps 2 --name Alice --track " + kShortLoop + " --server " + server.address() + " --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json drive = nlohmann::json::parse(r.out);
  EXPECT_EQ(drive["board"]["accepted"], 2) << r.err << server.err();
  r = redline(dir, "leaderboard --server " + server.address() + " --track " + kShortLoop + " --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json board = nlohmann::json::parse(r.out);
  ASSERT_EQ(board["entries"].size(), 1u) << r.out;
  EXPECT_EQ(board["entries"][0]["driver"], "Alice");
  EXPECT_EQ(board["entries"][0]["lap_s"], drive["best_lap_s"]);
}

// The race's own laps go on the board of the server that hosted it, each as the server counted
// it: the client's (a headless client's AI, under its name), none of the server's own AI car's.
TEST(BoardCli, TheRaceServersOwnLapsGoOnItsBoard) {
  const std::filesystem::path dir = freshDir("race_laps");
  const std::filesystem::path db = dir / "board.db";
  BoardServer server(dir, "--db " + db.string() + " --track " + kShortLoop + " --laps 1 --clients 1 --opponents 1 --races 1",
                     "server --board --port 24979");
  ASSERT_GT(server.port(), 0) << server.err();
  const CommandRun r = redline(dir, "drive --connect " + server.address() + " --name Carol --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json race = nlohmann::json::parse(r.out)["race"];
  server.waitForExit();
  Result<LapStore> store = LapStore::open(db, LapStore::Mode::ExistingOnly, "--db");
  ASSERT_TRUE(store) << store.error().message();
  const std::vector<StoredLap> laps = store.value().allLaps().value();
  nlohmann::json carol;
  for (const nlohmann::json& c : race["classification"]) {
    if (c["name"] == "Carol") carol = c;
  }
  ASSERT_FALSE(carol.is_null()) << race.dump();
  // Every lap of Carol's that she drove herself: all of them, unless her inputs missed a tick
  // and the server's AI drove it then (on a starved machine), which is not her lap.
  ASSERT_GE(laps.size(), 1u) << server.err();
  EXPECT_LE(laps.size(), carol["laps"].get<std::size_t>());
  double best_s = 1e9;
  for (const StoredLap& lap : laps) {
    EXPECT_EQ(lap.driver, "Carol");
    EXPECT_EQ(lap.track, "Short Loop");
    EXPECT_EQ(lap.car, "audi_r8");
    EXPECT_FALSE(lap.modified);
    best_s = std::min(best_s, lap.lap_s);
  }
  if (laps.size() == carol["laps"].get<std::size_t>()) {
    EXPECT_NEAR(best_s, carol["best_lap_s"].get<double>(), 0.0005);  // the JSON's 3 decimals
  }
}

TEST(BoardCli, ATunedCarIsRankedAsModifiedNeverAsStock) {
  const std::filesystem::path dir = freshDir("tuned");
  BoardServer server(dir, "--db " + (dir / "board.db").string());
  ASSERT_GT(server.port(), 0) << server.err();
  // A copy of the R8 with a heavier body under its own name: a modified setup by definition.
  std::string toml = test::slurp(std::string(REDLINE_DATA_DIR) + "/cars/audi_r8.toml");
  toml.replace(toml.find("mass_kg = 1564.89"), 17, "mass_kg = 1664.89");
  {
    std::ofstream out(dir / "audi_r8.toml");
    out << toml;
  }
  CommandRun r = redline(dir, "drive --laps 1 --name Tuner --car " + (dir / "audi_r8.toml").string() + " --track " +
                                  kShortLoop + " --server " + server.address() + " --json");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["board"]["accepted"], 1) << r.err;
  r = redline(dir, "leaderboard --server " + server.address() + " --track " + kShortLoop + " --json");
  const nlohmann::json open = nlohmann::json::parse(r.out);
  ASSERT_EQ(open["entries"].size(), 1u);
  EXPECT_EQ(open["entries"][0]["modified"], true);
  r = redline(dir, "leaderboard --server " + server.address() + " --stock-only --track " + kShortLoop + " --json");
  EXPECT_EQ(nlohmann::json::parse(r.out)["entries"].size(), 0u);
}

// Every lap the server acknowledged was committed before the acknowledgement: SIGKILL right
// after loses none.
void expectKilledServerKeptItsLaps(const std::filesystem::path& dir, const std::string& records_args,
                                   const std::function<std::vector<LeaderboardEntry>()>& read_board) {
  BoardServer server(dir, records_args);
  ASSERT_GT(server.port(), 0) << server.err();
  const CommandRun r =
      redline(dir, "drive --laps 3 --name Alice --track " + kShortLoop + " --server " + server.address() + " --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json drive = nlohmann::json::parse(r.out);
  ASSERT_EQ(drive["board"]["accepted"], 3) << r.err;
  server.stop(SIGKILL);
  const std::vector<LeaderboardEntry> board = read_board();
  ASSERT_EQ(board.size(), 1u);
  EXPECT_EQ(board[0].lap.driver, "Alice");
  EXPECT_NEAR(board[0].lap.lap_s, drive["best_lap_s"].get<double>(), 0.0005);  // the JSON's 3 decimals
}

TEST(BoardCli, AServerKilledLosesNoLapItAcceptedOnSqlite) {
  const std::filesystem::path dir = freshDir("kill_sqlite");
  const std::filesystem::path db = dir / "board.db";
  expectKilledServerKeptItsLaps(dir, "--records sqlite --db " + db.string(), [&] {
    Result<LapStore> store = LapStore::open(db, LapStore::Mode::ExistingOnly, "--db");
    EXPECT_TRUE(store) << store.error().message();
    if (!store) return std::vector<LeaderboardEntry>{};
    EXPECT_EQ(store.value().allLaps().value().size(), 3u);
    EXPECT_EQ(store.value().integrityCheck(), "ok");
    return store.value().leaderboard({"Short Loop", false}).value();
  });
}

TEST(BoardCli, AServerKilledLosesNoLapItAcceptedOnPostgres) {
  if (!test::ThrowawayPostgres::binariesPresent()) {
    GTEST_SKIP() << "PostgreSQL's binaries are not at " << test::ThrowawayPostgres::kBin
                 << " (Debian's postgresql-15): the PostgreSQL server is not tested";
  }
  test::ThrowawayPostgres pg;
  ASSERT_TRUE(pg.ok()) << pg.error();
  const std::filesystem::path dir = freshDir("kill_pg");
  {
    // The backend chosen in the server's config file.
    std::ofstream config(dir / "server.toml");
    config << "[records]\nbackend = \"postgresql\"\npostgresql = \"" << pg.conninfo() << "\"\n";
  }
  expectKilledServerKeptItsLaps(dir, "--config " + (dir / "server.toml").string(), [&] {
    Result<std::unique_ptr<RecordsBackend>> records = openPostgresRecords(pg.conninfo(), "test");
    EXPECT_TRUE(records) << records.error().message();
    if (!records) return std::vector<LeaderboardEntry>{};
    return records.value()->leaderboard({"Short Loop", false}).value();
  });
}

TEST(BoardCli, PlaySubmitsEachLapOfTheGame) {
  const std::filesystem::path dir = freshDir("play");
  BoardServer server(dir, "--db " + (dir / "board.db").string());
  ASSERT_GT(server.port(), 0) << server.err();
  // The autopilot drives the game offscreen; its clock is real time, so a lap of the short loop
  // takes about 30 s whatever the frame rate. The board is read until the lap is there.
  const std::string cmd = "SDL_VIDEODRIVER=offscreen XDG_DATA_HOME=" + (dir / "xdg").string() +
                          " XDG_CONFIG_HOME=" + (dir / "config").string() + " " + REDLINE_BINARY +
                          " play --autopilot --mode trial --name Pupil --fps-cap 30 --track " + kShortLoop +
                          " --server " + server.address() + " >" + (dir / "play.out").string() + " 2>" +
                          (dir / "play.err").string() + " </dev/null & echo $! >" + (dir / "play.pid").string();
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  const pid_t play = std::stoi(test::slurp(dir / "play.pid"));
  nlohmann::json board;
  bool running = true;
  for (int i = 0; i < 120 && running; ++i) {
    std::this_thread::sleep_for(std::chrono::seconds(2));
    const CommandRun r = redline(dir, "leaderboard --server " + server.address() + " --track " + kShortLoop + " --json");
    ASSERT_EQ(r.code, 0) << r.err;
    board = nlohmann::json::parse(r.out);
    if (!board["entries"].empty()) break;
    running = ::kill(play, 0) == 0;
  }
  // The game prints the server's answer at its next tick after it arrives.
  std::string err;
  for (int i = 0; i < 50 && err.find("stored: Pupil") == std::string::npos; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    err = test::slurp(dir / "play.err");
  }
  ::kill(play, SIGKILL);
  if (err.find("cannot open the game window") != std::string::npos) GTEST_SKIP() << err;
  ASSERT_EQ(board["entries"].size(), 1u) << err;
  EXPECT_EQ(board["entries"][0]["driver"], "Pupil");
  EXPECT_EQ(board["entries"][0]["modified"], false);  // the game's car file, with its assists, is stock
  EXPECT_NE(err.find("stored: Pupil is 1st on the board"), std::string::npos) << err;
}

TEST(BoardCli, BadInputIsOneLineNamingTheFlag) {
  const std::filesystem::path dir = freshDir("bad");
  CommandRun r = redline(dir, "leaderboard --server nowhere");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--server"), std::string::npos) << r.err;
  EXPECT_EQ(test::lines(r.err), 1) << r.err;
  r = redline(dir, "leaderboard --server 127.0.0.1:99999");
  EXPECT_EQ(r.code, 2);
  r = redline(dir, "leaderboard --server 127.0.0.1:4747 --db x.db");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--db"), std::string::npos) << r.err;
  r = redline(dir, "drive --server 127.0.0.1 --laps 1");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--server"), std::string::npos) << r.err;
  r = redline(dir, "drive --server 127.0.0.1:4747 --standing-start");
  EXPECT_EQ(r.code, 2);
  r = redline(dir, "leaderboard-server --records postgresql --port 0");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("records.postgresql"), std::string::npos) << r.err;
  EXPECT_EQ(test::lines(r.err), 1) << r.err;
  r = redline(dir, "leaderboard-server --config " + (dir / "missing.toml").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("missing.toml"), std::string::npos) << r.err;
  // Nobody there: the network's failure (exit 1), said in one line.
  r = redline(dir, "leaderboard --server 127.0.0.1:9 --track " + kShortLoop);
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(test::lines(r.err), 1) << r.err;
}

}  // namespace
}  // namespace redline
