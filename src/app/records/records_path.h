#pragma once
// Where the lap records live: --db F, else $XDG_DATA_HOME/redline/records.db, else
// ~/.local/share/redline/records.db.

#include <filesystem>
#include <string>

#include "core/error.h"

namespace redline {

/// The --db path, or the default one. With `create_directories`, makes the default's directories
/// (never those of a path the user gave: a typo there should be an error, not a new folder).
Result<std::filesystem::path> recordsDatabasePath(const std::string& db_flag, bool create_directories);

}  // namespace redline
