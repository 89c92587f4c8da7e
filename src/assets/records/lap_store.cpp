#include "assets/records/lap_store.h"

#include <sqlite3.h>

#include <cstdlib>
#include <system_error>
#include <utility>

#include "assets/io/regular_file.h"
#include "assets/xdg_paths.h"
#include "core/state_hash.h"
#include "core/utf8.h"

namespace redline {
namespace {

// Version 1. Sectors have their own table so that a track with any number of them fits; a lap
// and its sectors go in in one transaction. setup_hash is text ("0x" and 16 hex digits) because
// SQLite's integers are signed and a hash is not a number anyone should compare by size.
constexpr const char* kSchemaV1 = R"sql(
CREATE TABLE laps (
  id         INTEGER PRIMARY KEY,
  driver     TEXT NOT NULL,
  car        TEXT NOT NULL,
  model      TEXT NOT NULL,
  setup_hash TEXT NOT NULL,
  modified   INTEGER NOT NULL CHECK (modified IN (0, 1)),
  track      TEXT NOT NULL,
  lap        INTEGER NOT NULL,
  lap_s      REAL NOT NULL CHECK (lap_s > 0),
  wall_hits  INTEGER NOT NULL,
  date       TEXT NOT NULL
);
CREATE TABLE sectors (
  lap_id  INTEGER NOT NULL REFERENCES laps(id) ON DELETE CASCADE,
  sector  INTEGER NOT NULL,
  time_s  REAL NOT NULL,
  PRIMARY KEY (lap_id, sector)
);
CREATE INDEX laps_by_track_time ON laps(track, lap_s);
PRAGMA user_version = 1;
)sql";

constexpr const char* kLapColumns =
    "id, driver, car, model, setup_hash, modified, track, lap, lap_s, wall_hits, date";

// A prepared statement that finalizes itself.
class Statement {
 public:
  Statement(sqlite3* db, const char* sql) { rc_ = sqlite3_prepare_v2(db, sql, -1, &stmt_, nullptr); }
  ~Statement() { sqlite3_finalize(stmt_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  [[nodiscard]] bool prepared() const { return rc_ == SQLITE_OK; }
  void bind(int at, const std::string& s) { sqlite3_bind_text(stmt_, at, s.c_str(), -1, SQLITE_TRANSIENT); }
  void bind(int at, double v) { sqlite3_bind_double(stmt_, at, v); }
  void bind(int at, std::int64_t v) { sqlite3_bind_int64(stmt_, at, v); }
  void bind(int at, int v) { sqlite3_bind_int(stmt_, at, v); }
  /// SQLITE_ROW, SQLITE_DONE or an error code.
  int step() { return sqlite3_step(stmt_); }
  void reset() {
    sqlite3_reset(stmt_);
    sqlite3_clear_bindings(stmt_);
  }
  [[nodiscard]] std::int64_t integer(int col) const { return sqlite3_column_int64(stmt_, col); }
  [[nodiscard]] double real(int col) const { return sqlite3_column_double(stmt_, col); }
  /// The column as UTF-8: SQLite hands back whatever bytes were stored, and a database written
  /// by another program (or an older Redline) may hold any; they would break the JSON.
  [[nodiscard]] std::string text(int col) const {
    const unsigned char* p = sqlite3_column_text(stmt_, col);
    if (p == nullptr) return "";
    return toValidUtf8({reinterpret_cast<const char*>(p), static_cast<std::size_t>(sqlite3_column_bytes(stmt_, col))});
  }

 private:
  sqlite3_stmt* stmt_ = nullptr;
  int rc_ = SQLITE_ERROR;
};

bool exec(sqlite3* db, const char* sql) { return sqlite3_exec(db, sql, nullptr, nullptr, nullptr) == SQLITE_OK; }

StoredLap lapFromRow(const Statement& s) {
  StoredLap lap;
  lap.driver = s.text(1);
  lap.car = s.text(2);
  lap.model = s.text(3);
  lap.setup_hash = std::strtoull(s.text(4).c_str(), nullptr, 16);
  lap.modified = s.integer(5) != 0;
  lap.track = s.text(6);
  lap.lap = static_cast<int>(s.integer(7));
  lap.lap_s = s.real(8);
  lap.wall_hits = static_cast<int>(s.integer(9));
  lap.date = s.text(10);
  return lap;
}

const std::string kExpectedDatabase = "an SQLite database of Redline lap records";

// The columns of version 1's tables, in order, as PRAGMA table_info reports them.
const char* const kLapsColumnsV1[] = {"id", "driver", "car", "model", "setup_hash", "modified",
                                      "track", "lap", "lap_s", "wall_hits", "date"};
const char* const kSectorsColumnsV1[] = {"lap_id", "sector", "time_s"};

// An SQLite file starts with these 16 bytes (sqlite.org/fileformat.html, 1.3). A non-empty file
// without them is not a database at all, and SQLite would treat a very short one as empty and
// write a new database over it.
constexpr char kSqliteMagic[16] = {'S', 'Q', 'L', 'i', 't', 'e', ' ', 'f', 'o', 'r', 'm', 'a', 't', ' ', '3', '\0'};

// True when `table` has exactly `columns`, in order.
template <std::size_t N>
bool hasColumns(sqlite3* db, const char* table, const char* const (&columns)[N]) {
  const std::string sql = std::string("PRAGMA table_info(") + table + ")";
  Statement info(db, sql.c_str());
  if (!info.prepared()) return false;
  std::size_t i = 0;
  while (info.step() == SQLITE_ROW) {
    if (i >= N || info.text(1) != columns[i]) return false;
    ++i;
  }
  return i == N;
}

}  // namespace

LapStore::LapStore(sqlite3* db, std::filesystem::path path) : db_(db), path_(std::move(path)) {}

LapStore::LapStore(LapStore&& other) noexcept
    : db_(std::exchange(other.db_, nullptr)), path_(std::move(other.path_)) {}

LapStore& LapStore::operator=(LapStore&& other) noexcept {
  if (this != &other) {
    sqlite3_close(db_);
    db_ = std::exchange(other.db_, nullptr);
    path_ = std::move(other.path_);
  }
  return *this;
}

LapStore::~LapStore() { sqlite3_close(db_); }

Error LapStore::sqliteError(const std::string& doing) const {
  return Error{path_.string(), 0, "", "to be able to " + doing, sqlite3_errmsg(db_)};
}

Result<LapStore> LapStore::open(const std::filesystem::path& path, Mode mode, const std::string& key) {
  std::error_code ec;
  const bool exists = std::filesystem::exists(path, ec);
  if (mode == Mode::ExistingOnly && !exists) {
    return Error{path.string(), 0, key, "an existing records database", "no such file"};
  }
  if (exists) {
    // Checked before SQLite sees the path: it must be a regular file, and one that is not empty
    // must already be an SQLite database, or it is refused and left byte for byte as it was.
    const Result<bool> regular = checkRegularFile(path, kExpectedDatabase, key);
    if (!regular) return regular.error();
    // SQLite opens its journal, log and shared-memory files beside the database by name, and
    // blocks for ever on one that is a FIFO.
    for (const char* suffix : {"-journal", "-wal", "-shm"}) {
      const std::filesystem::path beside = path.string() + suffix;
      if (std::filesystem::exists(std::filesystem::symlink_status(beside, ec))) {
        const Result<bool> ok = checkRegularFile(beside, "SQLite's " + std::string(suffix + 1) + " file beside the records database", key);
        if (!ok) return ok.error();
      }
    }
    const Result<std::string> head = readFileStart(path, sizeof kSqliteMagic, kExpectedDatabase, key);
    if (!head) return head.error();
    if (!head.value().empty() && head.value() != std::string_view(kSqliteMagic, sizeof kSqliteMagic)) {
      return Error{path.string(), 0, key, kExpectedDatabase, "a file that is not an SQLite database"};
    }
  }
  sqlite3* raw = nullptr;
  const int flags = SQLITE_OPEN_READWRITE | (mode == Mode::CreateIfMissing ? SQLITE_OPEN_CREATE : 0);
  const int rc = sqlite3_open_v2(path.c_str(), &raw, flags, nullptr);
  // From here the store owns the handle, which closes it on every return.
  LapStore store(raw, path);
  if (rc != SQLITE_OK) {
    return Error{path.string(), 0, key, "a records database that can be opened for writing",
                 raw != nullptr ? sqlite3_errmsg(raw) : sqlite3_errstr(rc)};
  }
  sqlite3_extended_result_codes(raw, 1);
  // Another `redline drive` may be committing a lap; wait for it rather than fail (ms).
  sqlite3_busy_timeout(raw, 5000);

  // Read before writing anything: a file that is not a database, or not ours, must be left
  // exactly as it was. The first read is where SQLite finds a file is not a database.
  int version = 0;
  std::int64_t objects = 0;
  {
    Statement v(raw, "PRAGMA user_version");
    const int step = v.prepared() ? v.step() : sqlite3_errcode(raw);
    if (step != SQLITE_ROW) {
      return Error{path.string(), 0, key, kExpectedDatabase, sqlite3_errmsg(raw)};
    }
    version = static_cast<int>(v.integer(0));
    Statement n(raw, "SELECT count(*) FROM sqlite_master");
    if (!n.prepared() || n.step() != SQLITE_ROW) {
      return Error{path.string(), 0, key, kExpectedDatabase, sqlite3_errmsg(raw)};
    }
    objects = n.integer(0);
  }
  if (version > kLapStoreSchemaVersion) {
    return Error{path.string(), 0, key,
                 "records schema version " + std::to_string(kLapStoreSchemaVersion) +
                     " or older (a newer Redline wrote this database?)",
                 "version " + std::to_string(version)};
  }
  if (version == 0 && objects > 0) {
    return Error{path.string(), 0, key, kExpectedDatabase,
                 "an SQLite database with other tables in it"};
  }
  // A database that says it is version 1 must have version 1's tables, or a race would be
  // driven to the end only to find it cannot store the lap.
  if (version == 1 && (!hasColumns(raw, "laps", kLapsColumnsV1) || !hasColumns(raw, "sectors", kSectorsColumnsV1))) {
    return Error{path.string(), 0, key, kExpectedDatabase,
                 "a database whose tables are not Redline's (user_version 1 without its laps and sectors columns)"};
  }
  // Damage SQLite only finds when it writes (a page that does not parse) must be found by reading,
  // before the journal mode below rewrites the header: quick_check reads every page and writes
  // nothing (the records fuzzer's database with a broken first page was changed, then refused).
  {
    Statement check(raw, "PRAGMA quick_check(1)");
    const bool ran = check.prepared() && check.step() == SQLITE_ROW;
    if (!ran || check.text(0) != "ok") {
      return Error{path.string(), 0, key, kExpectedDatabase,
                   "a damaged SQLite database (" + (ran ? check.text(0) : std::string(sqlite3_errmsg(raw))) + ")"};
    }
  }
  // WAL: a writer appends to the log and readers keep reading, so `redline leaderboard` never
  // blocks a race that is storing a lap; and a commit is one append, so a crash mid-commit leaves
  // the last whole transaction. FULL sync makes "committed" mean on disk, power cut included;
  // a lap every minute or so can afford the fsync.
  {
    Statement wal(raw, "PRAGMA journal_mode = WAL");
    if (!wal.prepared() || wal.step() != SQLITE_ROW) return store.sqliteError("switch to WAL mode");
  }
  if (!exec(raw, "PRAGMA synchronous = FULL") || !exec(raw, "PRAGMA foreign_keys = ON")) {
    return store.sqliteError("set up the connection");
  }
  if (version == 0) {
    // Created under a write lock, checked again inside it: two first runs at once make it once.
    if (!exec(raw, "BEGIN IMMEDIATE")) return store.sqliteError("create the schema");
    Statement again(raw, "SELECT count(*) FROM sqlite_master");
    const bool empty = again.prepared() && again.step() == SQLITE_ROW && again.integer(0) == 0;
    if (empty && !exec(raw, kSchemaV1)) {
      const Error e = store.sqliteError("create the schema");
      exec(raw, "ROLLBACK");
      return e;
    }
    if (!exec(raw, "COMMIT")) {
      const Error e = store.sqliteError("create the schema");
      exec(raw, "ROLLBACK");
      return e;
    }
  }
  return store;
}

Result<std::int64_t> LapStore::insert(const StoredLap& lap) {
  if (!exec(db_, "BEGIN IMMEDIATE")) return sqliteError("start storing a lap");
  const auto fail = [&](const char* doing) {
    const Error e = sqliteError(doing);
    exec(db_, "ROLLBACK");
    return e;
  };
  Statement ins(db_,
                "INSERT INTO laps (driver, car, model, setup_hash, modified, track, lap, lap_s, "
                "wall_hits, date) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10)");
  if (!ins.prepared()) return fail("store a lap");
  ins.bind(1, lap.driver);
  ins.bind(2, lap.car);
  ins.bind(3, lap.model);
  ins.bind(4, toHex64(lap.setup_hash));
  ins.bind(5, lap.modified ? 1 : 0);
  ins.bind(6, lap.track);
  ins.bind(7, lap.lap);
  ins.bind(8, lap.lap_s);
  ins.bind(9, lap.wall_hits);
  ins.bind(10, lap.date);
  if (ins.step() != SQLITE_DONE) return fail("store a lap");
  const std::int64_t id = sqlite3_last_insert_rowid(db_);
  Statement sec(db_, "INSERT INTO sectors (lap_id, sector, time_s) VALUES (?1, ?2, ?3)");
  if (!sec.prepared()) return fail("store a lap's sectors");
  for (std::size_t k = 0; k < lap.sectors_s.size(); ++k) {
    sec.bind(1, id);
    sec.bind(2, static_cast<int>(k + 1));
    sec.bind(3, lap.sectors_s[k]);
    if (sec.step() != SQLITE_DONE) return fail("store a lap's sectors");
    sec.reset();
  }
  if (!exec(db_, "COMMIT")) return fail("commit a lap");
  return id;
}

namespace {

// Fills in each lap's sectors, in order; `ids` parallels `laps`.
bool loadSectors(sqlite3* db, const std::vector<std::int64_t>& ids, std::vector<StoredLap*>& laps) {
  Statement s(db, "SELECT time_s FROM sectors WHERE lap_id = ?1 ORDER BY sector");
  if (!s.prepared()) return false;
  for (std::size_t k = 0; k < ids.size(); ++k) {
    s.bind(1, ids[k]);
    int rc = 0;
    while ((rc = s.step()) == SQLITE_ROW) laps[k]->sectors_s.push_back(s.real(0));
    if (rc != SQLITE_DONE) return false;
    s.reset();
  }
  return true;
}

}  // namespace

Result<std::vector<LeaderboardEntry>> LapStore::leaderboard(const LeaderboardQuery& query) const {
  // Each driver's fastest lap (the earliest of equal ones), then ranked; RANK gives equal times
  // the same place and skips the next, as a timing sheet does.
  const std::string sql = std::string("SELECT ") + kLapColumns +
                          ", RANK() OVER (ORDER BY lap_s) FROM (SELECT *, ROW_NUMBER() OVER "
                          "(PARTITION BY driver ORDER BY lap_s, id) AS nth FROM laps WHERE track = ?1 "
                          "AND (?2 = 0 OR modified = 0)) WHERE nth = 1 ORDER BY lap_s, id";
  Statement s(db_, sql.c_str());
  if (!s.prepared()) return sqliteError("read the leaderboard");
  s.bind(1, query.track);
  s.bind(2, query.stock_only ? 1 : 0);
  std::vector<LeaderboardEntry> entries;
  std::vector<std::int64_t> ids;
  int rc = 0;
  while ((rc = s.step()) == SQLITE_ROW) {
    entries.push_back({static_cast<int>(s.integer(11)), lapFromRow(s)});
    ids.push_back(s.integer(0));
  }
  if (rc != SQLITE_DONE) return sqliteError("read the leaderboard");
  std::vector<StoredLap*> laps;
  for (LeaderboardEntry& e : entries) laps.push_back(&e.lap);
  if (!loadSectors(db_, ids, laps)) return sqliteError("read the leaderboard's sectors");
  return entries;
}

Result<std::vector<StoredLap>> LapStore::allLaps() const {
  const std::string sql = std::string("SELECT ") + kLapColumns + " FROM laps ORDER BY id";
  Statement s(db_, sql.c_str());
  if (!s.prepared()) return sqliteError("read the laps");
  std::vector<StoredLap> out;
  std::vector<std::int64_t> ids;
  int rc = 0;
  while ((rc = s.step()) == SQLITE_ROW) {
    out.push_back(lapFromRow(s));
    ids.push_back(s.integer(0));
  }
  if (rc != SQLITE_DONE) return sqliteError("read the laps");
  std::vector<StoredLap*> laps;
  for (StoredLap& l : out) laps.push_back(&l);
  if (!loadSectors(db_, ids, laps)) return sqliteError("read the laps' sectors");
  return out;
}

std::string LapStore::integrityCheck() const {
  Statement s(db_, "PRAGMA integrity_check");
  if (!s.prepared()) return sqlite3_errmsg(db_);
  std::string out;
  int rc = 0;
  while ((rc = s.step()) == SQLITE_ROW) out += (out.empty() ? "" : "; ") + s.text(0);
  if (rc != SQLITE_DONE) out += (out.empty() ? "" : "; ") + std::string(sqlite3_errmsg(db_));
  return out;
}

std::filesystem::path defaultRecordsPath() {
  const std::filesystem::path dir = xdgRedlineDir(XdgBase::Data);
  return dir.empty() ? dir : dir / "records.db";
}

}  // namespace redline
