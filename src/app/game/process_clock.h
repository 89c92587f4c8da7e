#pragma once
// When this run of redline started, for "start to first frame": the first line of main().

#include <chrono>

namespace redline {

/// Call first thing in main().
void markProcessStart();

/// The time markProcessStart() took (or, if it was never called, the first call of this).
std::chrono::steady_clock::time_point processStart();

}  // namespace redline
