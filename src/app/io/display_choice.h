#pragma once
// How the window opens and frames are paced: the settings file's [display], with the command
// line's --fullscreen and --fps-cap (shared/CLI.md) taking precedence when given. --fps-cap 60
// is vsync with a 60 Hz cap, 30 is no vsync and a 30 Hz cap, 0 no vsync and no cap, as before
// there were settings.

#include "app/settings/settings.h"

namespace redline {

struct DisplayChoice {
  int width_px = 1280, height_px = 720;
  bool fullscreen = false;
  bool vsync = true;
  int frame_cap_hz = 0;  ///< 0: no cap (beyond vsync).
};

struct DisplayFlags {
  bool fullscreen = false;       ///< --fullscreen given.
  int fps_cap = 60;              ///< --fps-cap's value,
  bool fps_cap_given = false;    ///< when it was given.
};

DisplayChoice chooseDisplay(const DisplaySettings& settings, const DisplayFlags& flags);

}  // namespace redline
