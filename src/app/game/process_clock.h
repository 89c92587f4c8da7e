#pragma once
// When this run of redline started, for "start to first frame": the first line of main(),
// carried across the re-execution that asks for huge pages (huge_pages.h) so that the figure
// counts both processes.

#include <chrono>

namespace redline {

/// Call first thing in main(): takes the carried start time if there is one (and removes it
/// from the environment), else now.
void markProcessStart();

/// The time markProcessStart() fixed (now, where it was never called).
std::chrono::steady_clock::time_point processStart();

/// Puts processStart() into the environment for the next image of this process (execv).
void carryProcessStart();
/// Takes it out again (execv failed).
void dropCarriedProcessStart();

}  // namespace redline
