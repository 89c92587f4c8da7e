// A sim file that includes a render header. sim does not link render, so the build must refuse
// it: tests/layering/CMakeLists.txt compiles this with exactly redline_sim's usage requirements
// and passes only if the compiler says render/frustum.h is not found.
#include "sim/simulation.h"
#include "render/frustum.h"

namespace redline {
bool layeringProbeSimSeesRender(const Frustum& f, const Aabb& box) { return f.intersects(box); }
}  // namespace redline
