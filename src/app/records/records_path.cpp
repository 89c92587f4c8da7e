#include "app/records/records_path.h"

#include <system_error>

#include "assets/records/lap_store.h"

namespace redline {

Result<std::filesystem::path> recordsDatabasePath(const std::string& db_flag, bool create_directories) {
  if (!db_flag.empty()) return std::filesystem::path(db_flag);
  const std::filesystem::path path = defaultRecordsPath();
  if (path.empty()) {
    return Error{"", 0, "--db", "a database path (neither $XDG_DATA_HOME nor $HOME is set)", ""};
  }
  if (create_directories) {
    std::error_code ec;
    std::filesystem::create_directories(path.parent_path(), ec);
    if (ec) return Error{path.parent_path().string(), 0, "--db", "a directory that can be created", ec.message()};
  }
  return path;
}

}  // namespace redline
