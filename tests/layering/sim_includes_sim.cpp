// The control: a sim file including sim's and core's own headers must compile with the same
// usage requirements as the refused probes, so those fail for the include and nothing else.
#include "core/state_hash.h"
#include "sim/simulation.h"

namespace redline {
int layeringProbeSimSeesSim() { return kDefaultTickHz; }
}  // namespace redline
