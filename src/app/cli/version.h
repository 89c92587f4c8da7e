#pragma once

namespace redline {
inline constexpr const char* kRedlineVersion = "0.1.0";
}  // namespace redline
