#pragma once
// `redline replay F`: runs a recorded race again from its inputs (shared/CLI.md, "Replays and
// records") and prints the same JSON as `redline drive` did.

#include <string>

#include "app/cli/common_options.h"

namespace redline {

/// Exit 2 for a file that is not a replay this build can read, or whose track spec has changed;
/// exit 1 when the re-simulation does not reproduce the recorded lap times and state hash (a
/// different build of the sim).
int runReplayCommand(const std::string& path, const CommonOptions& options);

}  // namespace redline
