// A file of the pure input library (tested headless, linked by the CLI) that includes one of
// its SDL backends' headers: the build must refuse it. The backends are redline_input_sdl, a
// library of their own; redline_input has no SDL on its include path, so SDL.h is not found.
#include "input/control_mapper.h"
#include "input/sdl/sdl_haptic_output.h"

namespace redline {
bool layeringProbeInputSeesSdl(SdlHapticOutput* output) { return output != nullptr; }
}  // namespace redline
