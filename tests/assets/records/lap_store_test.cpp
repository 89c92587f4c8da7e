#include "assets/records/lap_store.h"
#include "scratch_dir.h"

#include <gtest/gtest.h>
#include <sqlite3.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace redline {
namespace {

namespace fs = std::filesystem;

class LapStoreTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::scratchDir(std::string("lap_store/") + ::testing::UnitTest::GetInstance()->current_test_info()->name(),
                            true);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path db() const { return dir_ / "records.db"; }
  LapStore open() {
    Result<LapStore> s = LapStore::open(db(), LapStore::Mode::CreateIfMissing, "--db");
    EXPECT_TRUE(s.ok()) << (s.ok() ? "" : s.error().message());
    return std::move(s.value());
  }

  fs::path dir_;
};

StoredLap lap(const std::string& driver, double lap_s, const std::string& track = "Greeble City",
              bool modified = false) {
  StoredLap l;
  l.driver = driver;
  l.car = "audi_r8";
  l.model = "sim";
  l.setup_hash = modified ? 0x8000000000000001ULL : 0x144da00b1370cfabULL;
  l.modified = modified;
  l.track = track;
  l.lap = 1;
  l.lap_s = lap_s;
  l.sectors_s = {lap_s * 0.25, lap_s * 0.35, lap_s * 0.4};
  l.wall_hits = 2;
  l.date = "2026-12-13T05:37:39Z";
  return l;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Runs SQL on a database with SQLite itself, outside the store: to make files the store must
// refuse.
void rawSql(const fs::path& path, const char* sql) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(db, sql, nullptr, nullptr, nullptr), SQLITE_OK) << sqlite3_errmsg(db);
  sqlite3_close(db);
}

std::string rawQuery(const fs::path& path, const char* sql) {
  sqlite3* db = nullptr;
  sqlite3_open(path.c_str(), &db);
  sqlite3_stmt* s = nullptr;
  std::string out;
  if (sqlite3_prepare_v2(db, sql, -1, &s, nullptr) == SQLITE_OK && sqlite3_step(s) == SQLITE_ROW) {
    out = reinterpret_cast<const char*>(sqlite3_column_text(s, 0));
  }
  sqlite3_finalize(s);
  sqlite3_close(db);
  return out;
}

}  // namespace

TEST_F(LapStoreTest, ALapComesBackAsItWasStored) {
  LapStore store = open();
  const StoredLap in = lap("Alice", 102.93749999999997);
  ASSERT_TRUE(store.insert(in).ok());
  const Result<std::vector<StoredLap>> all = store.allLaps();
  ASSERT_TRUE(all.ok());
  ASSERT_EQ(all.value().size(), 1u);
  const StoredLap& out = all.value()[0];
  EXPECT_EQ(out.driver, in.driver);
  EXPECT_EQ(out.car, in.car);
  EXPECT_EQ(out.model, in.model);
  EXPECT_EQ(out.setup_hash, in.setup_hash);
  EXPECT_EQ(out.modified, in.modified);
  EXPECT_EQ(out.track, in.track);
  EXPECT_EQ(out.lap, in.lap);
  EXPECT_EQ(out.lap_s, in.lap_s);  // A REAL is a double: exact.
  EXPECT_EQ(out.sectors_s, in.sectors_s);
  EXPECT_EQ(out.wall_hits, in.wall_hits);
  EXPECT_EQ(out.date, in.date);
}

TEST_F(LapStoreTest, TheSchemaIsVersionedAndTheJournalIsWal) {
  { LapStore store = open(); }
  EXPECT_EQ(rawQuery(db(), "PRAGMA user_version"), std::to_string(kLapStoreSchemaVersion));
  EXPECT_EQ(rawQuery(db(), "PRAGMA journal_mode"), "wal");
}

TEST_F(LapStoreTest, TheBoardHasEachDriversBestLapFastestFirst) {
  LapStore store = open();
  for (const StoredLap& l : {lap("Alice", 104.0), lap("Bob", 103.5), lap("Alice", 102.9),
                             lap("Carol", 110.0), lap("Bob", 105.0)}) {
    ASSERT_TRUE(store.insert(l).ok());
  }
  const Result<std::vector<LeaderboardEntry>> board = store.leaderboard({"Greeble City", false});
  ASSERT_TRUE(board.ok()) << board.error().message();
  const std::vector<LeaderboardEntry>& e = board.value();
  ASSERT_EQ(e.size(), 3u);
  EXPECT_EQ(e[0].lap.driver, "Alice");
  EXPECT_EQ(e[0].lap.lap_s, 102.9);
  EXPECT_EQ(e[0].rank, 1);
  EXPECT_EQ(e[1].lap.driver, "Bob");
  EXPECT_EQ(e[1].lap.lap_s, 103.5);
  EXPECT_EQ(e[1].rank, 2);
  EXPECT_EQ(e[2].lap.driver, "Carol");
  EXPECT_EQ(e[2].rank, 3);
  EXPECT_EQ(e[0].lap.sectors_s.size(), 3u);
}

TEST_F(LapStoreTest, EqualTimesShareARank) {
  LapStore store = open();
  ASSERT_TRUE(store.insert(lap("Alice", 100.0)).ok());
  ASSERT_TRUE(store.insert(lap("Bob", 100.0)).ok());
  ASSERT_TRUE(store.insert(lap("Carol", 101.0)).ok());
  const std::vector<LeaderboardEntry> e = store.leaderboard({"Greeble City", false}).value();
  ASSERT_EQ(e.size(), 3u);
  EXPECT_EQ(e[0].rank, 1);
  EXPECT_EQ(e[1].rank, 1);
  EXPECT_EQ(e[2].rank, 3);
  EXPECT_EQ(e[0].lap.driver, "Alice");  // The earlier of equal times first.
}

TEST_F(LapStoreTest, TracksAreSeparateAndModifiedSetupsCanBeLeftOut) {
  LapStore store = open();
  ASSERT_TRUE(store.insert(lap("Alice", 104.0)).ok());
  ASSERT_TRUE(store.insert(lap("Bob", 99.0, "Greeble City", true)).ok());
  ASSERT_TRUE(store.insert(lap("Bob", 101.0)).ok());
  ASSERT_TRUE(store.insert(lap("Dave", 50.0, "Hill Circuit")).ok());

  const std::vector<LeaderboardEntry> all = store.leaderboard({"Greeble City", false}).value();
  ASSERT_EQ(all.size(), 2u);
  EXPECT_EQ(all[0].lap.driver, "Bob");
  EXPECT_EQ(all[0].lap.lap_s, 99.0);
  EXPECT_TRUE(all[0].lap.modified);

  const std::vector<LeaderboardEntry> stock = store.leaderboard({"Greeble City", true}).value();
  ASSERT_EQ(stock.size(), 2u);
  EXPECT_EQ(stock[0].lap.driver, "Bob");
  EXPECT_EQ(stock[0].lap.lap_s, 101.0);  // His best on the stock setup.
  EXPECT_FALSE(stock[0].lap.modified);
  EXPECT_EQ(stock[1].lap.driver, "Alice");

  const std::vector<LeaderboardEntry> hill = store.leaderboard({"Hill Circuit", false}).value();
  ASSERT_EQ(hill.size(), 1u);
  EXPECT_EQ(hill[0].lap.driver, "Dave");
  EXPECT_TRUE(store.leaderboard({"Nowhere", false}).value().empty());
}

TEST_F(LapStoreTest, LapsSurviveClosingAndReopening) {
  { ASSERT_TRUE(open().insert(lap("Alice", 104.0)).ok()); }
  { ASSERT_TRUE(open().insert(lap("Bob", 103.0)).ok()); }
  EXPECT_EQ(open().allLaps().value().size(), 2u);
  EXPECT_EQ(open().integrityCheck(), "ok");
}

TEST_F(LapStoreTest, AFileThatIsNotADatabaseIsRefusedAndLeftAsItWas) {
  const std::string text = "My lap times, by hand:\n1:42.9 Alice\n" + std::string(5000, 'x') + "\n";
  std::ofstream(db(), std::ios::binary) << text;
  const Result<LapStore> s = LapStore::open(db(), LapStore::Mode::CreateIfMissing, "--db");
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().file, db().string());
  EXPECT_EQ(s.error().key, "--db");
  EXPECT_NE(s.error().message().find("not an SQLite database"), std::string::npos) << s.error().message();
  EXPECT_EQ(slurp(db()), text);
  EXPECT_FALSE(fs::exists(db().string() + "-wal"));
}

TEST_F(LapStoreTest, AnotherProgramsDatabaseIsRefusedAndLeftAsItWas) {
  rawSql(db(), "CREATE TABLE photos (id INTEGER PRIMARY KEY, path TEXT); INSERT INTO photos (path) VALUES ('a.jpg');");
  const std::string before = slurp(db());
  const Result<LapStore> s = LapStore::open(db(), LapStore::Mode::CreateIfMissing, "--db");
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().got.find("other tables"), std::string::npos) << s.error().message();
  EXPECT_EQ(slurp(db()), before);
  EXPECT_EQ(rawQuery(db(), "PRAGMA journal_mode"), "delete");
}

TEST_F(LapStoreTest, AOneByteFileIsRefusedAndLeftAsItWas) {
  // SQLite takes a file shorter than its header for an empty database and writes over it.
  std::ofstream(db(), std::ios::binary) << "x";
  const Result<LapStore> s = LapStore::open(db(), LapStore::Mode::CreateIfMissing, "--db");
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().got.find("not an SQLite database"), std::string::npos) << s.error().message();
  EXPECT_EQ(slurp(db()), "x");
}

TEST_F(LapStoreTest, AnEmptyFileBecomesADatabase) {
  std::ofstream(db(), std::ios::binary).flush();
  EXPECT_TRUE(LapStore::open(db(), LapStore::Mode::CreateIfMissing, "--db").ok());
}

TEST_F(LapStoreTest, ADatabaseClaimingVersionOneWithoutItsTablesIsRefusedAndLeftAsItWas) {
  rawSql(db(), "CREATE TABLE laps (x INTEGER); PRAGMA user_version = 1;");
  const std::string before = slurp(db());
  const Result<LapStore> s = LapStore::open(db(), LapStore::Mode::CreateIfMissing, "--db");
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().got.find("not Redline's"), std::string::npos) << s.error().message();
  EXPECT_EQ(slurp(db()), before);
}

TEST_F(LapStoreTest, ANewerSchemaIsRefused) {
  { LapStore store = open(); }
  rawSql(db(), "PRAGMA user_version = 99");
  const Result<LapStore> s = LapStore::open(db(), LapStore::Mode::CreateIfMissing, "--db");
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().got, "version 99");
}

TEST_F(LapStoreTest, ExistingOnlyDoesNotCreateAFile) {
  const Result<LapStore> s = LapStore::open(db(), LapStore::Mode::ExistingOnly, "--db");
  ASSERT_FALSE(s.ok());
  EXPECT_FALSE(fs::exists(db()));
}

TEST_F(LapStoreTest, ADirectoryIsNotADatabase) {
  const Result<LapStore> s = LapStore::open(dir_, LapStore::Mode::CreateIfMissing, "--db");
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().file, dir_.string());
}

TEST_F(LapStoreTest, TheDefaultPathFollowsXdgDataHome) {
  const char* old_xdg = std::getenv("XDG_DATA_HOME");
  const std::string saved = old_xdg != nullptr ? old_xdg : "";
  ::setenv("XDG_DATA_HOME", "/data/home", 1);
  EXPECT_EQ(defaultRecordsPath(), fs::path("/data/home/redline/records.db"));
  ::setenv("XDG_DATA_HOME", "relative/is/ignored", 1);  // The XDG spec: only absolute paths.
  ::setenv("HOME", ::getenv("HOME") != nullptr ? ::getenv("HOME") : "/root", 1);
  EXPECT_EQ(defaultRecordsPath(), fs::path(::getenv("HOME")) / ".local/share/redline/records.db");
  if (old_xdg != nullptr) {
    ::setenv("XDG_DATA_HOME", saved.c_str(), 1);
  } else {
    ::unsetenv("XDG_DATA_HOME");
  }
}

}  // namespace redline
