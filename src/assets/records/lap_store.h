#pragma once
// The lap records: every valid lap of a `redline drive` run, in an SQLite database
// (docs/design.md, "Lap records"). Each lap is its own transaction, committed the moment the lap is
// stored, in WAL mode with full sync, so a kill or a power cut mid-race keeps every earlier lap
// and the file stays a database.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "core/error.h"

struct sqlite3;

namespace redline {

/// The schema this build writes (PRAGMA user_version). A newer one is refused, not migrated down.
inline constexpr int kLapStoreSchemaVersion = 1;

struct StoredLap {
  std::string driver;
  std::string car;                ///< The car's file name without .toml, e.g. "audi_r8".
  std::string model;              ///< "sim" or "classic".
  std::uint64_t setup_hash = 0;   ///< contentHash of the car file's bytes.
  bool modified = false;          ///< The setup is not the shipped car file's.
  std::string track;              ///< The track's name, e.g. "Greeble City".
  int lap = 0;                    ///< 1-based, within its run.
  double lap_s = 0;
  std::vector<double> sectors_s;
  int wall_hits = 0;              ///< Wall contacts during the lap.
  std::string date;               ///< When it was stored, ISO 8601 UTC ("2026-12-13T05:37:39Z").
};

struct LeaderboardQuery {
  std::string track;
  bool stock_only = false;        ///< Leave out laps on a modified setup.
};

struct LeaderboardEntry {
  int rank = 0;                   ///< 1 for the fastest; equal times share a rank.
  StoredLap lap;                  ///< The driver's best lap (the earliest, of equal times).
};

class LapStore {
 public:
  enum class Mode { CreateIfMissing, ExistingOnly };

  /// Opens (or creates) the database at `path`. A file that is not an SQLite database, is
  /// damaged, holds other tables, or was written by a newer schema is an Error naming it, and is
  /// left exactly as it was. `key` names the option the path came from ("--db").
  static Result<LapStore> open(const std::filesystem::path& path, Mode mode, const std::string& key);

  LapStore(LapStore&&) noexcept;
  LapStore& operator=(LapStore&&) noexcept;
  ~LapStore();

  /// Stores one lap in its own transaction; when this returns, the lap is on disk. Returns the
  /// lap's row id.
  Result<std::int64_t> insert(const StoredLap& lap);

  /// Each driver's best lap on the track, fastest first.
  Result<std::vector<LeaderboardEntry>> leaderboard(const LeaderboardQuery& query) const;

  /// Every stored lap, in the order stored.
  Result<std::vector<StoredLap>> allLaps() const;

  /// SQLite's own check of the file: "ok", or what it found.
  [[nodiscard]] std::string integrityCheck() const;

  [[nodiscard]] const std::filesystem::path& path() const { return path_; }

 private:
  LapStore(sqlite3* db, std::filesystem::path path);
  [[nodiscard]] Error sqliteError(const std::string& doing) const;

  sqlite3* db_ = nullptr;
  std::filesystem::path path_;
};

/// --db's default: $XDG_DATA_HOME/redline/records.db, else ~/.local/share/redline/records.db.
/// Empty when neither $XDG_DATA_HOME nor $HOME is set.
std::filesystem::path defaultRecordsPath();

}  // namespace redline
