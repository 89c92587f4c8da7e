// redline: the command line of shared/CLI.md.

#include <CLI/CLI.hpp>
#include <cmath>
#include <iostream>

#include "app/cli/bench_command.h"
#include "app/cli/common_options.h"
#include "app/cli/drive_command.h"
#include "app/cli/drive_connect.h"
#include "app/cli/server_command.h"
#include "app/cli/leaderboard_command.h"
#include "app/cli/leaderboard_server_command.h"
#include "app/cli/play_command.h"
#include "app/game/process_clock.h"
#include "app/cli/render_command.h"
#include "app/cli/replay_command.h"
#include "app/cli/soak_rollover.h"
#include "app/cli/test_command.h"
#include "app/cli/track_command.h"
#include "app/cli/track_laptime_command.h"
#include "app/cli/track_import_command.h"
#include "app/cli/version.h"

namespace {

using namespace redline;

// CLI11's ranges let NaN through ("nan" parses as a number and compares false both ways).
const CLI::Validator kFinite(
    [](std::string& text) {
      try {
        std::size_t used = 0;
        const double v = std::stod(text, &used);
        if (used == text.size() && std::isfinite(v)) return std::string();
      } catch (const std::exception&) {
      }
      return "expected a finite number, got '" + text + "'";
    },
    "FINITE");

// CLI11 reads "-3" into an unsigned seed by wrapping it round; a seed is digits only.
const CLI::Validator kUnsigned64(
    [](std::string& text) {
      const bool digits = !text.empty() && text.find_first_not_of("0123456789") == std::string::npos;
      try {
        if (digits) {
          (void)std::stoull(text);
          return std::string();
        }
      } catch (const std::exception&) {
      }
      return "expected a whole number from 0 to 18446744073709551615, got '" + text + "'";
    },
    "UINT64");

void addCommonFlags(CLI::App& app, CommonOptions& o) {
  app.add_option("--car", o.car, "Car name in data/cars or path to a car .toml")->capture_default_str();
  app.add_option("--track", o.track, "Track name in data/tracks or path to a track spec .toml");
  app.add_option("--model", o.model, "Vehicle model: " + vehicleModelChoices())->capture_default_str();
  app.add_option("--seed", o.seed, "Seed for anything random")->check(kUnsigned64);
  app.add_flag("--json", o.json, "Print one JSON object on stdout");
}

}  // namespace

int main(int argc, char** argv) {
  markProcessStart();
  CLI::App app{"Redline: a racing game and driving simulator on Bullet Physics", "redline"};
  app.set_version_flag("--version", std::string("redline ") + kRedlineVersion);
  app.require_subcommand(0, 1);
  app.fallthrough();  // Common flags may follow the subcommand: `redline test accel --json`.

  CommonOptions common;
  addCommonFlags(app, common);

  PlayOptions play;
  CLI::App* play_cmd = app.add_subcommand("play", "Open the game window (the default command)");
  play_cmd->add_option("--camera", play.camera, "chase|inside|bumper")
      ->check(CLI::IsMember({"chase", "inside", "bumper"}));
  play_cmd->add_flag("--fullscreen", play.fullscreen, "Start fullscreen");
  CLI::Option* fps_cap = play_cmd->add_option("--fps-cap", play.fps_cap, "30|60|0 (uncapped); default: settings.toml")
      ->check(CLI::IsMember({0, 30, 60}));
  play_cmd->add_option("--frames", play.max_frames, "Quit after N frames (start-up timing)")
      ->check(CLI::Range(1, 100000000));
  play_cmd->add_option("--name", play.name, "Driver name the laps are stored under (remembered)");
  play_cmd->add_option("--server", play.server, "Also submit each lap to this leaderboard server (HOST:PORT)");
  play_cmd->add_option("--connect", play.connect, "Race on a `redline server` at HOST:PORT in the window");
  play_cmd->add_option("--db", play.db, "Lap records database (default: $XDG_DATA_HOME/redline/records.db)");
  play_cmd->add_option("--record", play.record, "Save the session as a replay file here on quitting");
  play_cmd->add_option("--replay", play.replay, "Watch a replay file (pause, seek, speed, camera)");
  play_cmd->add_option("--quality", play.quality, "auto|low|medium|high|ultra (default: settings.toml's display.quality)");
  play_cmd->add_option("--render-scale", play.render_scale,
                       "0.25..1: the scene drawn at this fraction of the window's width and height, then scaled up "
                       "(default: settings.toml's display.render_scale, else the preset's)");
  play_cmd->add_option("--time-of-day", play.time_of_day,
                       "morning|noon|evening (default: settings.toml's display.time_of_day; a replay: noon)");
  play_cmd->add_option("--mode", play.mode, "race|trial|practice: AI opponents, the ghost, or alone")->capture_default_str();
  play_cmd->add_option("--opponents", play.opponents, "AI opponents in a race (0..23)")
      ->check(CLI::Range(0, 23))
      ->capture_default_str();
  play_cmd->add_option("--grid", play.grid, "Your grid slot in a race: 1 (pole) to opponents + 1; 0: last")
      ->check(CLI::Range(0, 24))
      ->capture_default_str();
  play_cmd->add_option("--laps", play.laps, "Laps of a race")->check(CLI::Range(1, 1000))->capture_default_str();
  play_cmd->add_option("--difficulty", play.difficulty, "How hard the AI drives: novice|amateur|pro|alien")
      ->capture_default_str();
  play_cmd->add_option("--driver", play.driver, "Who drives your car: person, or scr (an SCR client over UDP, in real time)")
      ->check(CLI::IsMember({"person", "scr"}))->capture_default_str();
  play_cmd->add_option("--port", play.port, "--driver scr: the client's UDP port")->check(CLI::Range(1, 65535))->capture_default_str();
  play_cmd->add_option("--scr-address", play.scr_address, "--driver scr: the address to listen on (loopback unless given)")
      ->capture_default_str();
  play_cmd->add_option("--players", play.players, "People at the wheel, 1..4: 2 to 4 race in split screen");
  play_cmd->add_option("--names", play.names, "Split screen: the players' names, comma-separated (A,B,...)");
  play_cmd->add_flag("--autopilot", play.autopilot,
                     "The AI drives your car through the game's loop; no menus; quits after the results");

  ServerOptions server;
  CLI::App* server_cmd = app.add_subcommand("server", "Host a LAN race: lobby, race, results (headless)");
  server_cmd->add_option("--port", server.port, "UDP port to listen on")->check(CLI::Range(1, 65535))->capture_default_str();
  server_cmd->add_option("--laps", server.laps, "Laps of the race")->check(CLI::Range(1, 1000))->capture_default_str();
  server_cmd->add_option("--opponents", server.opponents, "The server's own AI cars, after the clients (0..23)")
      ->check(CLI::Range(0, 23))
      ->capture_default_str();
  server_cmd->add_option("--start-after", server.start_after_s,
                         "Start this long after the first client joined, whoever is ready (s)")
      ->check(CLI::Range(1.0, 3600.0))
      ->capture_default_str();
  server_cmd->add_option("--races", server.races, "Races one after another, each from a new lobby; 0: until stopped")
      ->check(CLI::Range(0, 100000))
      ->capture_default_str();
  server_cmd->add_flag("--board", server.board, "Also serve the verified leaderboard (laps re-simulated, then stored)");
  server_cmd->add_option("--board-config", server.board_options.config, "--board: a TOML file with a [records] table");
  server_cmd->add_option("--records", server.board_options.records, "--board: records backend, sqlite or postgresql")
      ->check(CLI::IsMember({"sqlite", "postgresql"}));
  server_cmd->add_option("--db", server.board_options.db, "--board: SQLite records file (default: $XDG_DATA_HOME/redline/records.db)");
  server_cmd->add_option("--postgresql", server.board_options.postgresql, "--board: libpq connection string");
  server_cmd->add_option("--verify-track", server.board_options.tracks, "--board: a track spec laps may be driven on (repeatable)");
  server_cmd->add_option("--clients", server.clients, "Start before --start-after once this many clients are in, all ready")
      ->check(CLI::Range(1, 24))
      ->capture_default_str();

  RenderOptions render;
  CLI::App* render_cmd = app.add_subcommand("render", "Draw frames offscreen; write a PNG and frame times");
  render_cmd->add_option("--out", render.out, "PNG file to write the last frame to")->required();
  render_cmd->add_option("--frames", render.frames, "Frames to draw and time")->check(CLI::Range(1, 100000));
  render_cmd->add_option("--width", render.width, "Width (pixels)")->check(CLI::Range(16, 7680));
  render_cmd->add_option("--height", render.height, "Height (pixels)")->check(CLI::Range(16, 4320));
  render_cmd->add_option("--camera", render.camera, "chase|inside|bumper")
      ->check(CLI::IsMember({"chase", "inside", "bumper"}));
  render_cmd->add_flag("--naive", render.naive, "Draw everything at full detail, no culling");
  bool no_hud = false;
  render_cmd->add_flag("--no-hud", no_hud, "Draw the scene without the HUD");
  bool no_shadows = false, no_aa = false;
  render_cmd->add_flag("--no-shadows", no_shadows, "Without the sun's shadow map");
  render_cmd->add_flag("--no-aa", no_aa, "Without edge antialiasing");
  render_cmd->add_flag("--mirror", render.mirror, "With the rear-view mirror");
  render_cmd->add_option("--warmup-s", render.warmup_s, "Seconds of the AI's lap before the first frame (default 3)")
      ->check(CLI::Range(0.0, 3600.0));
  render_cmd->add_flag("--smooth-sky", render.smooth_sky, "Run the smoothing pass over the open sky too");
  bool no_occlusion = false;
  render_cmd->add_flag("--no-occlusion", no_occlusion, "Draw the chunks hidden behind buildings too");
  render_cmd->add_option("--view-distance-m", render.view_distance_m,
                         "Look at the car from this far (m) instead of the chase camera's place (0: off)")
      ->check(CLI::Range(0.0, 100.0));
  render_cmd->add_option("--view-bearing-deg", render.view_bearing_deg,
                         "With --view-distance-m: the bearing from the car's heading (0 behind, 90 its right)")
      ->check(CLI::Range(-360.0, 360.0));
  render_cmd->add_option("--submit-parts", render.submit_parts, "Runs the scene is flushed to the rasteriser in (default 8)")
      ->check(CLI::Range(1, 64));
  render_cmd->add_flag("--shader-smoothing", render.shader_smoothing,
                       "Run the smoothing pass as a shader on a software rasteriser too");
  render_cmd->add_option("--quality", render.quality,
                         "auto|low|medium|high|ultra (auto: low on a software rasteriser, high on a GPU)");
  render_cmd->add_option("--time-of-day", render.time_of_day, "morning|noon|evening: where the sun stands (default noon)");
  render_cmd->add_option("--render-scale", render.render_scale,
                         "0.25..1: the scene drawn at this fraction of the window's width and height, then scaled up "
                         "(default: the preset's)");
  render_cmd->add_option("--upscale-sharpness", render.upscale_sharpness,
                         "0..1: the upscale's contrast-adaptive sharpening (0: bilinear alone; default 0.5)")
      ->check(CLI::Range(0.0, 1.0));

  std::string test_name;
  CLI::App* test_cmd = app.add_subcommand("test", "Proving-ground road tests (headless)");
  test_cmd->add_option("scenario", test_name, "accel|brake|skidpad|topspeed|drift|fishhook|lanechange|stepsteer|ingear|soak-rollover|all")
      ->required()
      ->check(CLI::IsMember(std::vector<std::string>(std::begin(kTestNames), std::end(kTestNames))));
  int soak_sequences = 1000;
  test_cmd->add_option("--sequences", soak_sequences, "soak-rollover: random steering sequences to run (default 1000)")
      ->check(CLI::Range(1, 1000000));
  int soak_only = -1;
  test_cmd->add_option("--only", soak_only, "soak-rollover: run sequence K alone (0-based, as rolled_sequences names it)")
      ->check(CLI::Range(0, 999999));
  std::string soak_trace;
  test_cmd->add_option("--trace", soak_trace, "soak-rollover: write each tick (roll, wheels, chassis contacts) as CSV here");

  BenchOptions bench;
  CLI::App* bench_cmd = app.add_subcommand("bench", "Time the sim against stock btRaycastVehicle");
  bench_cmd->add_option("--cars", bench.cars, "Cars in the scene")->check(CLI::Range(1, 256));
  bench_cmd->add_option("--seconds", bench.seconds, "Sim seconds per timed round")
      ->check(kFinite & CLI::Range(0.1, 3600.0));
  bench_cmd->add_option("--rounds", bench.rounds, "Alternating timed rounds")->check(CLI::Range(1, 50));
  bench_cmd->add_flag("--race", bench.race, "Time a race's tick: the AI, track progress, the cars and Bullet");
  bench_cmd->add_option("--laps", bench.laps, "Laps of the race with --race")->check(CLI::Range(1, 100));
  bench_cmd->add_flag("--scr", bench.scr, "Time a race through the SCR protocol, a built-in client answering on loopback");
  bench_cmd->add_option("--port", bench.port, "The SCR server's port with --scr")->check(CLI::Range(1, 65535));
  bench_cmd->add_flag("--server", bench.server, "Time a LAN race server's tick with --clients headless clients");
  bench_cmd->add_option("--clients", bench.clients, "Headless clients with --server")->check(CLI::Range(1, 24));

  DriveOptions drive;
  CLI::App* drive_cmd = app.add_subcommand("drive", "A headless race with the AI driver");
  drive_cmd->add_option("--laps", drive.laps, "Laps to race")->check(CLI::Range(1, 1000));
  drive_cmd->add_option("--cars", drive.cars, "Cars in the race")->check(CLI::Range(1, 64));
  drive_cmd->add_option("--telemetry", drive.telemetry, "Write the first car's telemetry CSV here");
  drive_cmd->add_option("--telemetry-car", drive.telemetry_car, "--telemetry: whose, car N (1-based; default 1)")
      ->check(CLI::Range(1, 64));
  drive_cmd->add_option("--ffb-log", drive.ffb_log, "Write the first car's force-feedback signal CSV here");
  drive_cmd->add_option("--feedback", drive.feedback,
                        "The --ffb-log's device: none, or falcon-sim (adds the simulated Falcon's force columns)")
      ->check(CLI::IsMember({"none", "falcon-sim"}))
      ->capture_default_str();
  drive_cmd->add_option("--driver", drive.driver, "Who drives: auto (the AI) or scr (SCR clients over UDP)")
      ->check(CLI::IsMember({"auto", "scr"}));
  drive_cmd->add_option("--port", drive.scr.port, "--driver scr: client i's UDP port is PORT + i")
      ->check(CLI::Range(1, 65535))->capture_default_str();
  drive_cmd->add_option("--scr-clients", drive.scr.clients, "--driver scr: the first M cars are the clients'")
      ->check(CLI::Range(1, 64))->capture_default_str();
  drive_cmd->add_option("--scr-address", drive.scr.address, "--driver scr: the address to listen on (loopback unless given)")
      ->capture_default_str();
  drive_cmd->add_option("--scr-timeout-ms", drive.scr.answer_timeout_ms, "--driver scr: the wait for each answer (ms)")
      ->check(CLI::Range(1, 600000))->capture_default_str();
  drive_cmd->add_option("--scr-hand-over-after", drive.scr.hand_over_after,
                        "--driver scr: missed answers in a row before the AI takes the car")
      ->check(CLI::Range(1, 1000000))->capture_default_str();
  int scr_connect_s = drive.scr.connect_timeout_ms / 1000;
  drive_cmd->add_option("--scr-connect-timeout-s", scr_connect_s, "--driver scr: the wait for every client to identify (s)")
      ->check(CLI::Range(1, 3600))->capture_default_str();
  drive_cmd->add_option("--name", drive.name, "Driver name the laps are stored under")->capture_default_str();
  drive_cmd->add_option("--db", drive.db, "Lap records database (default: $XDG_DATA_HOME/redline/records.db)");
  drive_cmd->add_option("--record", drive.record, "Save the run as a replay file here");
  drive_cmd->add_flag("--standing-start", drive.standing_start,
                      "Start from the grid under the start lights and run the race flow (adds \"race\" to the JSON)");
  drive_cmd->add_option("--connect", drive.connect, "Race on a `redline server` at HOST:PORT (the AI drives)");
  drive_cmd->add_option("--server", drive.server, "Also submit the first car's laps to this leaderboard server (HOST:PORT)");
  drive_cmd->add_option("--difficulty", drive.difficulty, "How hard the AI drives: novice|amateur|pro|alien")
      ->capture_default_str();

  std::string replay_path;
  CLI::App* replay_cmd = app.add_subcommand("replay", "Run a recorded race again from its inputs");
  replay_cmd->add_option("file", replay_path, "Replay file (from drive --record)")->required();

  LeaderboardOptions board;
  CLI::App* board_cmd = app.add_subcommand("leaderboard", "Each driver's best lap on a track");
  board_cmd->add_option("--db", board.db, "Lap records database (default: $XDG_DATA_HOME/redline/records.db)");
  board_cmd->add_flag("--stock-only", board.stock_only, "Only laps on the shipped car files' setups");
  board_cmd->add_option("--server", board.server, "Read a leaderboard server's board (HOST:PORT) instead of --db's");

  LeaderboardServerOptions board_server;
  CLI::App* board_server_cmd =
      app.add_subcommand("leaderboard-server", "Serve a verified leaderboard: laps re-simulated before they are stored");
  board_server_cmd->add_option("--port", board_server.port, "UDP port (0: any free one)")
      ->check(CLI::Range(0, 65535))->capture_default_str();
  board_server_cmd->add_option("--config", board_server.config, "Server config (TOML) with a [records] table");
  board_server_cmd->add_option("--records", board_server.records, "Records backend: sqlite or postgresql")
      ->check(CLI::IsMember({"sqlite", "postgresql"}));
  board_server_cmd->add_option("--db", board_server.db, "SQLite records file (default: $XDG_DATA_HOME/redline/records.db)");
  board_server_cmd->add_option("--postgresql", board_server.postgresql, "libpq connection string, with --records postgresql");
  board_server_cmd->add_option("--verify-track", board_server.tracks, "A track spec laps may be driven on, beside the shipped ones (repeatable)");

  CLI::App* track_cmd = app.add_subcommand("track", "Track information and export");
  track_cmd->require_subcommand(1);
  std::string track_name;
  CLI::App* info_cmd = track_cmd->add_subcommand("info", "Length, points and triangles of a track");
  info_cmd->add_option("track", track_name, "Track name or spec path (default: the default track)");
  std::string spec_path, out_dir;
  CLI::App* build_cmd = track_cmd->add_subcommand("build", "Write collision.dae, visual.obj, centerline.csv");
  build_cmd->add_option("spec", spec_path, "Track spec .toml")->required();
  build_cmd->add_option("--out", out_dir, "Directory to write to")->required();
  LaptimeOptions laptime;
  CLI::App* laptime_cmd =
      track_cmd->add_subcommand("laptime", "Quasi-steady-state lap time of the car on a track's racing or centre line");
  laptime_cmd->add_option("track", laptime.track, "Track name or spec path (default: the default track)");
  laptime_cmd->add_option("--line", laptime.line, "racing (the AI's line) or centre")->capture_default_str();
  laptime_cmd->add_option("--edge-margin-m", laptime.edge_margin_m,
                          "Racing line: closest the car's centre comes to the road's edge (m; default half its width)");
  laptime_cmd->add_option("--trace", laptime.trace, "Write the lap point by point (speed, gear, limit) to a CSV");
  TrackImportOptions track_import;
  CLI::App* import_cmd = track_cmd->add_subcommand("import", "Write a track spec from a TUMFTM .csv or a TORCS track .xml");
  import_cmd->add_option("file", track_import.file, "Track file to import (.csv: TUMFTM racetrack CSV; .xml: TORCS track)")->required();
  import_cmd->add_option("--out", track_import.out_dir, "Directory to write NAME.toml and its data to")->required();
  import_cmd->add_option("--name", track_import.name, "Track and file name (default: the file's stem)");
  import_cmd->add_flag("--force", track_import.force, "Overwrite NAME.toml and its data in --out");

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "redline: " << e.what() << " (see redline --help)\n";
    return kExitBadInput;
  }

  try {
    if (test_cmd->parsed() && test_name == "soak-rollover") return runSoakRolloverCommand(soak_sequences, common, soak_only, soak_trace);
    if (test_cmd->parsed()) return runTestCommand(test_name, common);
    if (bench_cmd->parsed()) {
      // A race bench is a field of cars: ten (TORCS's comparison) unless --cars says otherwise.
      if (bench.race && bench_cmd->get_option("--cars")->count() == 0) bench.cars = 10;
      return runBenchCommand(bench, common);
    }
    if (drive_cmd->parsed() && !drive.connect.empty()) {
      // The server sets the race: a flag of a local race's would be silently ignored.
      for (const char* flag : {"--laps", "--cars", "--telemetry", "--ffb-log", "--record", "--db", "--standing-start", "--difficulty", "--driver"}) {
        if (drive_cmd->get_option(flag)->count() > 0) {
          std::cerr << "redline: key '" << flag << "': expected no " << flag
                    << " with --connect (the server sets the race), got " << flag << '\n';
          return kExitBadInput;
        }
      }
      return runDriveConnect(drive.connect, drive.name == kDefaultDriverName ? "Bot" : drive.name, common);
    }
    if (server_cmd->parsed()) return runServerCommand(server, common);
    if (drive_cmd->parsed()) {
      drive.scr.connect_timeout_ms = scr_connect_s * 1000;
      return runDriveCommand(drive, common);
    }
    if (render_cmd->parsed()) {
      render.hud = !no_hud;
      render.shadows = !no_shadows;
      render.antialias = !no_aa;
      render.occlusion = !no_occlusion;
      return runRenderCommand(render, common);
    }
    if (replay_cmd->parsed()) {
      // A replay races what it was recorded with; a --car here would silently be ignored.
      for (const char* flag : {"--car", "--track", "--model"}) {
        if (app.get_option(flag)->count() > 0) {
          std::cerr << "redline: key '" << flag << "': expected no " << flag
                    << " with replay (it races the car, track and model it was recorded with)\n";
          return kExitBadInput;
        }
      }
      return runReplayCommand(replay_path, common);
    }
    if (board_cmd->parsed()) return runLeaderboardCommand(board, common);
    if (board_server_cmd->parsed()) return runLeaderboardServerCommand(board_server, common);
    if (info_cmd->parsed()) return runTrackInfo(track_name.empty() ? common.track : track_name, common);
    if (build_cmd->parsed()) return runTrackBuild(spec_path, out_dir, common);
    if (laptime_cmd->parsed()) return runTrackLaptime(laptime, common);
    if (import_cmd->parsed()) return runTrackImport(track_import, common);
    play.fps_cap_given = fps_cap->count() > 0;
    // `redline` alone opens the main menu; `redline play` goes straight to the track.
    play.menu = !play_cmd->parsed();
    if (!play.connect.empty()) {
      // The server sets the race: its track, car, laps and field.
      for (const char* flag : {"--car", "--track", "--model", "--mode", "--opponents", "--laps", "--grid", "--difficulty",
                               "--replay", "--record", "--server", "--driver", "--players", "--names"}) {
        const CLI::Option* given = app.get_option_no_throw(flag);
        if (!given) given = play_cmd->get_option_no_throw(flag);
        if (given && given->count() > 0) {
          std::cerr << "redline: key '" << flag << "': expected no " << flag << " with --connect (the server sets the race)\n";
          return kExitBadInput;
        }
      }
    }
    if (!play.replay.empty()) {
      // As `replay`: a replay shows the car, track and model it was recorded with.
      for (const char* flag : {"--car", "--track", "--model"}) {
        if (app.get_option(flag)->count() > 0) {
          std::cerr << "redline: key '" << flag << "': expected no " << flag
                    << " with --replay (it shows the car, track and model it was recorded with)\n";
          return kExitBadInput;
        }
      }
      for (const auto& [flag, value] : {std::pair<const char*, const std::string*>{"--record", &play.record},
                                        {"--name", &play.name}, {"--db", &play.db},
                                        {"--server", &play.server}}) {
        if (!value->empty()) {
          std::cerr << "redline: key '" << flag << "': expected no " << flag
                    << " with --replay (a replay is watched, not driven: no laps are stored)\n";
          return kExitBadInput;
        }
      }
    }
    return runPlayCommand(play, common);
  } catch (const std::exception& e) {
    // Our bug, not the user's: say so plainly rather than crash.
    std::cerr << "redline: internal error: " << e.what() << '\n';
    return kExitRuntime;
  }
}
