#include "app/game/process_clock.h"

#include <optional>

namespace redline {
namespace {

std::optional<std::chrono::steady_clock::time_point>& started() {
  static std::optional<std::chrono::steady_clock::time_point> t;
  return t;
}

}  // namespace

void markProcessStart() { started() = std::chrono::steady_clock::now(); }

std::chrono::steady_clock::time_point processStart() {
  if (!started()) started() = std::chrono::steady_clock::now();
  return *started();
}

}  // namespace redline
