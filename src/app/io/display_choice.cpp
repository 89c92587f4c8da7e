#include "app/io/display_choice.h"

namespace redline {

DisplayChoice chooseDisplay(const DisplaySettings& s, const DisplayFlags& flags) {
  DisplayChoice c{s.width_px, s.height_px, s.fullscreen || flags.fullscreen, s.vsync, s.frame_cap_hz};
  if (flags.fps_cap_given) {
    c.vsync = flags.fps_cap == 60;
    c.frame_cap_hz = flags.fps_cap;
  }
  return c;
}

}  // namespace redline
