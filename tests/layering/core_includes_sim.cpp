// A core file that includes a sim header: the build must refuse it (core depends on nothing).
#include "core/state_hash.h"
#include "sim/driver_input.h"

namespace redline {
float layeringProbeCoreSeesSim(const DriverInput& in) { return in.throttle; }
}  // namespace redline
