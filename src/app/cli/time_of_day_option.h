#pragma once
// --time-of-day's value (render and play): one of render/time_of_day.h's names, else the one-line
// bad-input message (exit 2, shared/CLI.md) printed here.

#include <iostream>
#include <optional>
#include <string>

#include "render/time_of_day.h"

namespace redline {

/// The time `value` names; nullopt, with the error on stderr, for anything else.
inline std::optional<TimeOfDay> parseTimeOfDayOption(const std::string& value) {
  const std::optional<TimeOfDay> t = parseTimeOfDay(value);
  if (!t) std::cerr << "redline: key '--time-of-day': expected morning, noon or evening, got '" << value << "'\n";
  return t;
}

}  // namespace redline
