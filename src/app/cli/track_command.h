#pragma once
// `redline track info T` and `redline track build SPEC --out DIR` (shared/CLI.md, "Tracks").

#include <string>

#include "app/cli/common_options.h"

namespace redline {

int runTrackInfo(const std::string& track, const CommonOptions& options);
int runTrackBuild(const std::string& spec, const std::string& out_dir, const CommonOptions& options);

}  // namespace redline
