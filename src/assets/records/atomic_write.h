#pragma once
// Writes user data so that a crash mid-write never loses what was there (shared/DESIGN.md,
// "Errors"): the bytes go to a temporary file beside the target, are flushed to disk, and the
// temporary is renamed over the target, which POSIX makes atomic.

#include <filesystem>
#include <string>
#include <string_view>

#include "core/error.h"

namespace redline {

/// `key` names the option the path came from, for the error message (e.g. "--record").
Result<bool> writeFileAtomically(const std::filesystem::path& path, std::string_view bytes,
                                 const std::string& key);

}  // namespace redline
