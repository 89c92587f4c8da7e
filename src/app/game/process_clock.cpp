#include "app/game/process_clock.h"

#include <cstdlib>
#include <optional>
#include <string>

namespace redline {

namespace {

using Clock = std::chrono::steady_clock;
constexpr const char* kVariable = "REDLINE_STARTED_NS";  // steady_clock ns: CLOCK_MONOTONIC on Linux.

std::optional<Clock::time_point>& started() {
  static std::optional<Clock::time_point> t;
  return t;
}

}  // namespace

void markProcessStart() {
  const Clock::time_point now = Clock::now();
  started() = now;
  if (const char* carried = std::getenv(kVariable)) {
    char* end = nullptr;
    const long long ns = std::strtoll(carried, &end, 10);
    const Clock::time_point then{std::chrono::nanoseconds(ns)};
    // Only a time before now and within a minute of it: anything else is not ours.
    if (end != carried && *end == '\0' && then <= now && now - then < std::chrono::minutes(1)) started() = then;
    unsetenv(kVariable);
  }
}

Clock::time_point processStart() {
  if (!started()) started() = Clock::now();
  return *started();
}

void carryProcessStart() {
  const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(processStart().time_since_epoch()).count();
  setenv(kVariable, std::to_string(ns).c_str(), 1);
}

void dropCarriedProcessStart() { unsetenv(kVariable); }

}  // namespace redline
