#include "app/cli/leaderboard_command.h"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <system_error>

#include "app/cli/car_selection.h"
#include "app/records/records_path.h"
#include "app/cli/result_json.h"
#include "assets/records/lap_store.h"
#include "assets/track_spec.h"
#include "core/state_hash.h"

namespace redline {
namespace {

int badInput(const Error& e) {
  std::cerr << "redline: " << e.message() << '\n';
  return kExitBadInput;
}

Json round3(double v) { return std::round(v * 1000) / 1000; }

Json entryJson(const LeaderboardEntry& e) {
  Json sectors = Json::array();
  for (double s : e.lap.sectors_s) sectors.push_back(round3(s));
  return {{"rank", e.rank},          {"driver", e.lap.driver},      {"lap_s", round3(e.lap.lap_s)},
          {"car", e.lap.car},        {"date", e.lap.date},          {"model", e.lap.model},
          {"modified", e.lap.modified}, {"setup_hash", toHex64(e.lap.setup_hash)},
          {"sectors_s", sectors},    {"wall_hits", e.lap.wall_hits}};
}

void printTable(const std::string& track, const std::vector<LeaderboardEntry>& entries) {
  std::cout << "leaderboard  " << track << '\n';
  if (entries.empty()) std::cout << "  no laps yet\n";
  for (const LeaderboardEntry& e : entries) {
    char line[256];
    std::snprintf(line, sizeof line, "  %3d  %-32s %9.3f s  %-12s %-7s %s%s\n", e.rank,
                  e.lap.driver.c_str(), e.lap.lap_s, e.lap.car.c_str(), e.lap.model.c_str(),
                  e.lap.date.c_str(), e.lap.modified ? "  (modified setup)" : "");
    std::cout << line;
  }
}

}  // namespace

int runLeaderboardCommand(const LeaderboardOptions& board, const CommonOptions& options) {
  // Laps are stored under the track's own name, so --track is read as every other command reads
  // it (a shipped name or a spec path) and its spec gives the name.
  const Result<TrackSpec> spec = loadTrackSpec(selectedTrackPath(options.track));
  if (!spec) return badInput(spec.error());
  const Result<std::filesystem::path> db_path = recordsDatabasePath(board.db, false);
  if (!db_path) return badInput(db_path.error());

  std::vector<LeaderboardEntry> entries;
  std::error_code ec;
  // No records yet at the default place is an empty board; a --db that names nothing is a typo.
  if (!board.db.empty() || std::filesystem::exists(db_path.value(), ec)) {
    Result<LapStore> store = LapStore::open(db_path.value(), LapStore::Mode::ExistingOnly, "--db");
    if (!store) return badInput(store.error());
    Result<std::vector<LeaderboardEntry>> read =
        store.value().leaderboard({spec.value().name, board.stock_only});
    if (!read) return badInput(read.error());  // A damaged file: the user's data, not our run.
    entries = std::move(read.value());
  }
  if (options.json) {
    Json j;
    j["track"] = spec.value().name;
    Json list = Json::array();
    for (const LeaderboardEntry& e : entries) list.push_back(entryJson(e));
    j["entries"] = list;
    std::cout << jsonLine(j) << '\n';
  } else {
    printTable(spec.value().name, entries);
  }
  return kExitOk;
}

}  // namespace redline
