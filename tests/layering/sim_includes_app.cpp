// A sim file that includes an app header: the build must refuse it (sim does not link app).
#include "sim/simulation.h"
#include "app/cli/common_options.h"

namespace redline {
bool layeringProbeSimSeesApp() { return CommonOptions{}.json; }
}  // namespace redline
