#pragma once
// A driver's name as the leaderboard keeps it (`redline drive --name`).

#include <string>

#include "core/error.h"

namespace redline {

inline constexpr int kMaxDriverNameChars = 32;

/// Accepts 1 to 32 printable characters (UTF-8; no control characters) with no space at either
/// end, so "Alice" and "Alice " cannot become two drivers. Returns the name unchanged.
Result<std::string> validDriverName(const std::string& name);

}  // namespace redline
