#pragma once
// `redline` / `redline play`: the game window; where none can be opened, the headless fallback
// of shared/CLI.md (one AI lap, exit 1).

#include "app/cli/common_options.h"

namespace redline {

struct PlayOptions {
  std::string camera = "chase";
  bool fullscreen = false;
  int fps_cap = 60;
  bool fps_cap_given = false;  ///< --fps-cap was given (it then overrides settings.toml).
  int max_frames = 0;  ///< --frames N: quit after N frames (start-up timing, tests).
  std::string name;    ///< --name: the driver the laps are stored under (remembered in settings).
  std::string db;      ///< --db: the lap records (default $XDG_DATA_HOME/redline/records.db).
  std::string record;  ///< --record F: save the session as a replay on quitting.
  std::string replay;  ///< --replay F: watch a replay instead of driving.
  std::string quality; ///< --quality auto|low|medium|high|ultra; empty: settings.toml's.
  std::string time_of_day;  ///< --time-of-day morning|noon|evening; empty: settings.toml's.
  std::string render_scale;  ///< --render-scale 0.25..1 (render/render_scale.h); empty: settings.toml's.
  std::string mode = "trial";          ///< --mode race|trial|practice.
  int opponents = 11;                  ///< --opponents K (0..23), in a race.
  int laps = 3;                        ///< --laps N, in a race.
  int grid = 0;                        ///< --grid SLOT: 1 pole .. opponents + 1; 0 last.
  std::string difficulty = "pro";      ///< --difficulty novice|amateur|pro|alien.
  bool autopilot = false;              ///< --autopilot: the AI drives the player's car; no menus.
  bool menu = false;                   ///< `redline` alone: open on the main menu.
  std::string driver = "person";       ///< --driver person|scr: scr, an SCR client in real time.
  int port = 3001;                     ///< --port, with --driver scr.
  std::string scr_address = "127.0.0.1";  ///< --scr-address, with --driver scr.
  std::string server;                  ///< --server HOST:PORT: each lap also to this leaderboard server.
  std::string connect;                 ///< --connect HOST:PORT: race on a `redline server` (app/net/net_window.h).
  int players = 1;                     ///< --players N (1..4): more than 1 races in split screen.
  std::string names;                   ///< --names A,B,..: the split-screen players' names.
};

int runPlayCommand(const PlayOptions& play, const CommonOptions& options);

}  // namespace redline
