#pragma once
// One car's tick as a line of text, for looking at one rollover-soak sequence tick by tick
// (`redline test soak-rollover --only K --trace FILE`): the body's roll, each wheel's load,
// suspension length and lift, the ground under each hub, and every contact point the chassis
// had with the world this tick (which child shape, where on the body, its normal, the impulse
// the solver applied). Strings only: the sim writes no files.

#include <cstddef>
#include <string>

#include "sim/simulation.h"

namespace redline {

/// The column names of traceTick's lines, comma separated.
std::string traceHeader();

/// Car `car` of `sim` after tick `tick`, comma separated (contacts as one ';'-joined field).
std::string traceTick(Simulation& sim, std::size_t tick, int car = 0);

}  // namespace redline
