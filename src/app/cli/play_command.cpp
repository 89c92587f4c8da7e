#include "app/cli/play_command.h"

#include <iostream>
#include <utility>

#include "app/cli/drive_command.h"
#include "app/cli/drive_connect.h"
#include "app/net/enet_host.h"
#include "app/net/net_window.h"
#include "assets/records/driver_name.h"
#include "app/game/game_window.h"
#include "app/cli/replay_command.h"
#include "app/game/replay_window.h"
#include "app/cli/quality_option.h"
#include "app/cli/render_scale_option.h"
#include "app/cli/time_of_day_option.h"
#include "app/game/split_window.h"
#include "app/settings/settings_file.h"
#include "input/split_controls.h"
#include "sim/ai/difficulty.h"

namespace redline {

int runPlayCommand(const PlayOptions& play, const CommonOptions& options) {
  if (!play.quality.empty() && !parseQualityOption(play.quality)) return kExitBadInput;
  if (!play.time_of_day.empty() && !parseTimeOfDayOption(play.time_of_day)) return kExitBadInput;
  if (!play.render_scale.empty() && !parseRenderScaleOption(play.render_scale)) return kExitBadInput;
  const std::optional<GameMode> mode = parseGameMode(play.mode);
  if (!mode) {
    std::cerr << "redline: " << Error{"", 0, "--mode", "race, trial or practice", "'" + play.mode + "'"}.message() << '\n';
    return kExitBadInput;
  }
  const std::optional<Difficulty> difficulty = difficultyFromName(play.difficulty);
  if (!difficulty) {
    std::cerr << "redline: " << Error{"", 0, "--difficulty", difficultyNamesExpected(), "'" + play.difficulty + "'"}.message() << '\n';
    return kExitBadInput;
  }
  if (play.grid > play.opponents + 1) {
    std::cerr << "redline: "
              << Error{"", 0, "--grid", "a slot from 1 to --opponents + 1 (" + std::to_string(play.opponents + 1) + "), or 0 for last",
                       std::to_string(play.grid)}.message()
              << '\n';
    return kExitBadInput;
  }
  if (play.players < 1 || play.players > kMaxSplitPlayers) {
    std::cerr << "redline: " << Error{"", 0, "--players", "1 to 4 people at the wheel", std::to_string(play.players)}.message() << '\n';
    return kExitBadInput;
  }
  GameWindowOptions game;
  game.quality = play.quality;
  game.time_of_day = play.time_of_day;
  game.render_scale = play.render_scale;
  game.race = {*mode, play.opponents, play.laps, *difficulty, play.grid};
  game.autopilot = play.autopilot;
  game.menu = play.menu;
  game.camera = play.camera;
  game.fullscreen = play.fullscreen;
  game.fps_cap = play.fps_cap;
  game.fps_cap_given = play.fps_cap_given;
  game.max_frames = play.max_frames;
  game.competition.name = play.name;
  game.competition.db = play.db;
  game.competition.record = play.record;
  game.competition.server = play.server;
  if (play.driver == "scr") {
    ScrServerOptions scr;
    scr.port = play.port;
    scr.address = play.scr_address;
    game.scr = scr;
    // The client's laps go under its own name unless --name gives one (nobody is asked).
    if (game.competition.name.empty()) game.competition.name = "SCR client";
  }
  std::string why;
  if (!play.connect.empty()) {
    // A LAN race in the window (app/net/net_window.h); without a window, the AI drives it
    // headless as `drive --connect` does, and the exit says the window did not open.
    const std::string name = play.name.empty() ? (play.autopilot ? "Autopilot" : "Player") : play.name;
    if (const Result<std::string> valid = validDriverName(name); !valid) {
      std::cerr << "redline: " << valid.error().message() << '\n';
      return kExitBadInput;
    }
    if (const Result<ENetAddress> address = net::parseAddress(play.connect); !address) {
      std::cerr << "redline: " << address.error().message() << '\n';
      return kExitBadInput;
    }
    if (const std::optional<int> code = runNetWindow({play.connect, name}, game, options, why)) return *code;
    std::cerr << "redline: cannot open the game window (" << why << "); racing headless with the AI driver instead\n";
    const int drove = runDriveConnect(play.connect, name, options);
    return drove == kExitOk ? kExitRuntime : drove;
  }
  if (!play.replay.empty()) {
    if (const std::optional<int> code = runReplayWindow(play.replay, game, options, why)) return *code;
    // No window: the replay runs headless instead, as `redline replay` runs it.
    std::cerr << "redline: cannot open the game window (" << why << "); running the replay headless instead\n";
    const int code = runReplayCommand(play.replay, options);
    return code == kExitOk ? kExitRuntime : code;
  }
  // Split screen: its own window loop, a race (the ghost of a time trial is one driver's).
  const auto split = [&](const GameWindowOptions& g, const CommonOptions& o) -> std::optional<int> {
    const std::filesystem::path settings = defaultSettingsPath();
    const std::string known = settings.empty() ? "" : loadSettings(settings).settings.driver_name;
    const std::vector<std::string> names = splitPlayerNames(g.race.players, play.name, play.names, known);
    for (std::size_t a = 0; a < names.size(); ++a) {
      for (std::size_t b = a + 1; b < names.size(); ++b) {
        if (names[a] != names[b]) continue;
        std::cerr << "redline: " << Error{"", 0, "--names", "a different name for each player", "'" + names[a] + "' twice"}.message()
                  << '\n';
        return kExitBadInput;
      }
    }
    return runSplitWindow(g, o, names, why);
  };
  if (play.players > 1 && play.replay.empty()) {
    game.race.players = play.players;
    game.race.mode = GameMode::Race;
    if (std::optional<int> code = split(game, options)) return *code;
    std::cerr << "redline: cannot open the game window (" << why << ")\n";
    return kExitRuntime;
  }
  std::string replay_chosen;
  std::optional<SplitChoice> split_chosen;
  std::optional<int> code = runGameWindow(game, options, why, &replay_chosen, &split_chosen);
  // A replay picked in the main menu: watched in its own window, then back to the menu; a
  // split-screen race started there, raced in its own window, then back to the menu.
  while (code && *code == kExitOk && (!replay_chosen.empty() || split_chosen)) {
    if (split_chosen) {
      GameWindowOptions g = game;
      g.race = split_chosen->race;
      CommonOptions o = options;
      o.track = split_chosen->track;
      o.car = split_chosen->car;
      split_chosen.reset();
      if (const std::optional<int> raced = split(g, o); !raced || *raced == kExitBadInput) return raced.value_or(kExitRuntime);
      game.race = g.race;  // The menu opens again on the race just run.
    } else {
      const std::string file = std::exchange(replay_chosen, {});
      if (const std::optional<int> watched = runReplayWindow(file, game, options, why); !watched) break;
    }
    code = runGameWindow(game, options, why, &replay_chosen, &split_chosen);
  }
  if (code) return *code;
  // shared/CLI.md: with no display, say so in one line, run a one-lap headless race with the AI
  // driver, print its result, exit 1.
  std::cerr << "redline: cannot open the game window (" << why
            << "); racing one headless lap with the AI driver instead\n";
  DriveOptions one_lap;
  one_lap.laps = 1;
  const int drove = runDriveCommand(one_lap, options);
  return drove == kExitOk ? kExitRuntime : drove;
}

}  // namespace redline
