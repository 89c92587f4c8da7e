// Drivers, the leaderboard and replays through the redline binary, as a user runs them
// (shared/CLI.md, "Headless races" and "Replays and records").

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/run_redline.h"
#include "assets/records/replay_file.h"

namespace redline {
namespace {

namespace fs = std::filesystem;

using test::CommandRun;
using test::lines;
using test::slurp;

fs::path scratch() { return test::scratch("records_cli_test"); }

// Runs redline with the default records in the scratch directory, never the user's.
CommandRun redline(const std::string& args) { return test::runRedline(scratch(), args); }

fs::path fresh(const std::string& name) {
  const fs::path p = scratch() / name;
  for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(p.string() + suffix);
  return p;
}

const std::string kShortLoop = std::string(" --track ") + REDLINE_TEST_DATA_DIR + "/tracks/short_loop.toml";

void expectOneLineNaming(const CommandRun& r, const std::string& what) {
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find(what), std::string::npos) << r.err;
}

}  // namespace

TEST(RecordsCli, TheLeaderboardListsADriversBestLapFromDrive) {
  const fs::path db = fresh("alice.db");
  const CommandRun drive = redline("drive --laps 2 --name Alice --db " + db.string() + " --json");
  ASSERT_EQ(drive.code, 0) << drive.err;
  const nlohmann::json d = nlohmann::json::parse(drive.out);
  const CommandRun board = redline("leaderboard --db " + db.string() + " --json");
  ASSERT_EQ(board.code, 0) << board.err;
  const nlohmann::json b = nlohmann::json::parse(board.out);
  EXPECT_EQ(b["track"], d["track"]);
  ASSERT_EQ(b["entries"].size(), 1u);
  const nlohmann::json& e = b["entries"][0];
  EXPECT_EQ(e["rank"], 1);
  EXPECT_EQ(e["driver"], "Alice");
  EXPECT_EQ(e["lap_s"], d["best_lap_s"]);
  EXPECT_EQ(e["car"], "audi_r8");
  EXPECT_EQ(e["modified"], false);
  EXPECT_EQ(e["date"].get<std::string>().size(), 20u);
}

TEST(RecordsCli, WithoutDbTheLapsGoToXdgDataHome) {
  fs::remove_all(scratch() / "xdg");
  ASSERT_EQ(redline("drive --laps 1 --name Dora" + kShortLoop).code, 0);
  EXPECT_TRUE(fs::exists(scratch() / "xdg" / "redline" / "records.db"));
  const CommandRun board = redline("leaderboard --json" + kShortLoop);
  ASSERT_EQ(board.code, 0) << board.err;
  const nlohmann::json b = nlohmann::json::parse(board.out);
  ASSERT_EQ(b["entries"].size(), 1u);
  EXPECT_EQ(b["entries"][0]["driver"], "Dora");
  EXPECT_EQ(b["track"], "Short Loop");
}

TEST(RecordsCli, AModifiedSetupIsMarkedAndStockOnlyLeavesItOut) {
  const fs::path db = fresh("stock.db");
  const fs::path mine = scratch() / "audi_r8.toml";  // Same name, one comment more.
  std::ofstream(mine) << slurp(fs::path(REDLINE_DATA_DIR) / "cars" / "audi_r8.toml") << "# mine\n";
  ASSERT_EQ(redline("drive --laps 1 --name Stock --db " + db.string() + kShortLoop).code, 0);
  ASSERT_EQ(redline("drive --laps 1 --name Tuned --car " + mine.string() + " --db " + db.string() + kShortLoop).code, 0);
  const nlohmann::json all =
      nlohmann::json::parse(redline("leaderboard --json --db " + db.string() + kShortLoop).out);
  ASSERT_EQ(all["entries"].size(), 2u);
  for (const nlohmann::json& e : all["entries"]) EXPECT_EQ(e["modified"], e["driver"] == "Tuned");
  const nlohmann::json stock =
      nlohmann::json::parse(redline("leaderboard --stock-only --json --db " + db.string() + kShortLoop).out);
  ASSERT_EQ(stock["entries"].size(), 1u);
  EXPECT_EQ(stock["entries"][0]["driver"], "Stock");
}

TEST(RecordsCli, BadDriverNamesAreExitTwo) {
  expectOneLineNaming(redline("drive --name '' --db " + fresh("n.db").string()), "--name");
  expectOneLineNaming(redline("drive --name " + std::string(33, 'a')), "33 characters");
  expectOneLineNaming(redline("drive --name \"$(printf 'a\\tb')\""), "control character");
  expectOneLineNaming(redline("drive --name ' Alice'"), "--name");
  EXPECT_FALSE(fs::exists(scratch() / "n.db"));  // Refused before anything was written.
}

TEST(RecordsCli, ADbThatIsNotADatabaseIsExitTwoAndKept) {
  const fs::path db = fresh("notes.db");
  const std::string text = "not a database, but mine\n" + std::string(3000, '#');
  std::ofstream(db, std::ios::binary) << text;
  expectOneLineNaming(redline("drive --laps 1 --db " + db.string()), db.string());
  EXPECT_EQ(slurp(db), text);
  const CommandRun board = redline("leaderboard --db " + db.string());
  expectOneLineNaming(board, "not an SQLite database");
  EXPECT_EQ(slurp(db), text);
  expectOneLineNaming(redline("leaderboard --db " + fresh("missing.db").string()), "existing records database");
}

TEST(RecordsCli, AReplayReproducesTheRecordedRaceExactly) {
  const fs::path rlr = fresh("race.rlr");
  const CommandRun drive =
      redline("drive --laps 2 --cars 3 --record " + rlr.string() + " --db " + fresh("r.db").string() + " --json");
  ASSERT_EQ(drive.code, 0) << drive.err;
  const CommandRun replay = redline("replay " + rlr.string() + " --json");
  ASSERT_EQ(replay.code, 0) << replay.err;
  EXPECT_EQ(replay.out, drive.out);  // Every lap, every car, the state hash: the same JSON.
  const nlohmann::json j = nlohmann::json::parse(replay.out);
  EXPECT_EQ(j["cars"].size(), 3u);
  EXPECT_EQ(j["laps"].size(), 2u);
}

TEST(RecordsCli, AReplayKeepsTheCarItWasRecordedWith) {
  const fs::path car = scratch() / "heavy.toml";
  const std::string stock = slurp(fs::path(REDLINE_DATA_DIR) / "cars" / "audi_r8.toml");
  std::ofstream(car) << stock;
  const fs::path rlr = fresh("heavy.rlr");
  const CommandRun drive = redline("drive --laps 1 --car " + car.string() + " --record " + rlr.string() +
                                   " --db " + fresh("h.db").string() + " --json" + kShortLoop);
  ASSERT_EQ(drive.code, 0) << drive.err;
  std::ofstream(car) << "this car file has since been broken\n";
  const CommandRun replay = redline("replay " + rlr.string() + " --json");
  EXPECT_EQ(replay.code, 0) << replay.err;
  EXPECT_EQ(replay.out, drive.out);
}

TEST(RecordsCli, BrokenReplaysAreExitTwoNamingTheFile) {
  const fs::path rlr = fresh("good.rlr");
  ASSERT_EQ(redline("drive --laps 1 --record " + rlr.string() + " --db " + fresh("b.db").string() + kShortLoop).code, 0);
  const std::string good = slurp(rlr);

  const fs::path cut = fresh("cut.rlr");
  std::ofstream(cut, std::ios::binary) << good.substr(0, good.size() / 2);
  CommandRun r = redline("replay " + cut.string());
  expectOneLineNaming(r, cut.string());
  EXPECT_NE(r.err.find("truncated"), std::string::npos) << r.err;

  const fs::path junk = fresh("junk.rlr");
  std::ofstream(junk, std::ios::binary) << "GIF89a and so on";
  r = redline("replay " + junk.string());
  expectOneLineNaming(r, junk.string());
  EXPECT_NE(r.err.find("RLREPLAY"), std::string::npos) << r.err;

  const fs::path newer = fresh("newer.rlr");
  std::string bumped = good;
  bumped[8] = static_cast<char>(kReplayFormatVersion + 1);  // A newer format, little-endian, after the 8-byte magic.
  std::ofstream(newer, std::ios::binary) << bumped;
  r = redline("replay " + newer.string());
  expectOneLineNaming(r, "format_version");
  EXPECT_NE(r.err.find("newer"), std::string::npos) << r.err;

  expectOneLineNaming(redline("replay " + fresh("none.rlr").string()), "none.rlr");
  expectOneLineNaming(redline("replay " + rlr.string() + " --car audi_r8"), "--car");
  expectOneLineNaming(redline("drive --record /nonexistent/dir/r.rlr"), "--record");
}

}  // namespace redline
