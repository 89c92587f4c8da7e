// A sim file that includes an assets header: the build must refuse it. assets sits above sim
// (it loads files into sim's types); sim stays free of files.
#include "sim/simulation.h"
#include "assets/car_loader.h"

namespace redline {
bool layeringProbeSimSeesAssets() { return static_cast<bool>(loadCarFile("x.toml")); }
}  // namespace redline
