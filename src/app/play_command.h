#pragma once
// `redline` / `redline play`: the game window; where none can be opened, the headless fallback
// of shared/CLI.md (one AI lap, exit 1).

#include "app/common_options.h"

namespace redline {

struct PlayOptions {
  std::string camera = "chase";
  bool fullscreen = false;
  int fps_cap = 60;
  bool fps_cap_given = false;  ///< --fps-cap was given (it then overrides settings.toml).
  int max_frames = 0;  ///< --frames N: quit after N frames (start-up timing, tests).
};

int runPlayCommand(const PlayOptions& play, const CommonOptions& options);

}  // namespace redline
