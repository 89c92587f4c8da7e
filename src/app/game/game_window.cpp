#include "app/game/game_window.h"

#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <thread>

#include "app/cli/car_selection.h"
#include "app/game/process_clock.h"
#include "assets/data_paths.h"
#include "app/game/game_competition.h"
#include "app/game/game_session.h"
#include "app/scr/scr_realtime.h"
#include "app/game/field_view.h"
#include "app/game/gl_window.h"
#include "app/io/controls_overlay.h"
#include "ui/menu_button.h"
#include "app/game/main_menu.h"
#include "app/game/stop_signal.h"
#include "app/game/window_loop_timing.h"
#include "app/game/opponents.h"
#include "app/game/race_view.h"
#include "app/game/render_scale_choice.h"
#include "app/io/game_io.h"
#include "render/interpolate.h"
#include "render/renderer.h"
#include "ui/hud.h"
#include "ui/imgui_layer.h"
#include "ui/pause_banner.h"
#include "ui/tuning_panel.h"

namespace redline {

namespace {

using Clock = std::chrono::steady_clock;

enum class MenuChoice { None, Resume, Restart, Settings, Controls, Quit };


MenuChoice pauseMenu() {
  MenuChoice choice = MenuChoice::None;
  const ImVec2 screen = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos({screen.x / 2, screen.y / 2}, ImGuiCond_Always, {0.5f, 0.5f});
  ImGui::Begin("Paused", nullptr, ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoCollapse);
  if (ImGui::IsWindowAppearing()) {
    ImGui::SetWindowFocus();
    ImGui::SetKeyboardFocusHere();  // Keyboard and pad navigation start on Resume.
  }
  if (menuButton("Resume (Esc)", {200, 0})) choice = MenuChoice::Resume;
  if (menuButton("Restart", {200, 0})) choice = MenuChoice::Restart;
  if (menuButton("Settings", {200, 0})) choice = MenuChoice::Settings;
  if (menuButton("Controls (F1)", {200, 0})) choice = MenuChoice::Controls;
  if (menuButton("Quit (results)", {200, 0})) choice = MenuChoice::Quit;
  ImGui::TextUnformatted("C camera, Tab tuning, T telemetry, F1 controls, F11 fullscreen, V vsync");
  ImGui::End();
  return choice;
}

// What one track and car need for a session at the wheel: the car, model and track, the
// records and ghost for them, the renderer of that track and the session itself. Picking another
// track or car in the tuning panel replaces the whole stage; the window, the devices and the
// settings stay.
struct Stage {
  CommonOptions options;
  SessionSelection selection;
  std::optional<GameCompetition> competition;
  std::unique_ptr<Renderer> renderer;
  std::unique_ptr<GameSession> session;
  CarSettings tuned;          ///< The tuning panel's copy of the car.
  bool tuned_before = false;  ///< Tuned in an earlier session of this stage (its laps are modified).
  RaceSetup race;             ///< Race, time trial or practice, and the race's make-up.
  std::optional<Minimap> minimap;  ///< The track's, made once per stage.
  std::uint64_t sessions = 0;  ///< Sessions started: each race's lights hold from seed + this.
  bool autopilot = false;      ///< --autopilot: the AI, not a person, drives the player's car.
};

// A new session of the stage's mode: in a race the player's car last on the grid behind the
// opponents, under race control; otherwise alone.
std::unique_ptr<GameSession> newSession(Stage& stage, const std::string& driver, std::uint64_t seed) {
  const bool person = !stage.autopilot;
  const SessionSelection& s = stage.selection;
  const CarSettings& car = stage.tuned_before ? stage.tuned : s.car;
  if (stage.race.mode != GameMode::Race) return std::make_unique<GameSession>(s.track, car, s.model, false, person);
  SessionField field;
  field.player_is_person = person;
  field.opponents = std::clamp(stage.race.opponents, 0, kMaxOpponents);
  field.ai = opponentAis(stage.race.difficulty, field.opponents);
  field.difficulty = stage.race.difficulty;
  field.names = opponentNames(field.opponents);
  field.player_slot = stage.race.grid_slot - 1;  // −1: last.
  RaceControlSettings rules;
  rules.laps = stage.race.laps;
  // Another hold before lights out in every race of the window (the first one's is --seed's).
  rules.seed = seed + stage.sessions++;
  rules.cooldown_s = kCoolDownS;
  field.race = rules;
  // The opponents drive the stock car; the player's own setup reaches its car at the first tick.
  auto session = std::make_unique<GameSession>(s.track, s.car, s.model, field, driver);
  if (stage.tuned_before) session->applySettings(stage.tuned);
  return session;
}

// Loads the selection and opens its records; a bad one is the Error (exit 2 at start).
Result<std::unique_ptr<Stage>> loadStage(const CommonOptions& options, const CompetitionOptions& competition) {
  auto stage = std::make_unique<Stage>();
  stage->options = options;
  Result<SessionSelection> selection = loadSessionSelection(options);
  if (!selection) return selection.error();
  stage->selection = std::move(selection.value());
  Result<GameCompetition> opened = GameCompetition::open(competition, options, stage->selection.track);
  if (!opened) return opened.error();
  stage->competition.emplace(std::move(opened.value()));
  stage->tuned = stage->selection.car;
  return stage;
}

// Needs the window's GL context current.
void startStage(Stage& stage, AssistPreset assists) {
  applyAssistPreset(assists, stage.selection.car.sim.assists);  // The player's (settings.toml).
  stage.tuned.sim.assists = stage.selection.car.sim.assists;
  // The player's automatic picks the gear for the road speed (Gearbox::shiftMapRules); the AI's
  // cars keep the report's rules their speed plan was measured with.
  stage.selection.car.gearbox.shift_map = true;
  stage.tuned.gearbox.shift_map = true;
  const SessionSelection& s = stage.selection;
  if (!stage.renderer) stage.renderer = std::make_unique<Renderer>(s.track, s.car, s.body ? &*s.body : nullptr);
  stage.session = newSession(stage, stage.competition->driver(), stage.options.seed);
  stage.competition->showGhost(stage.race.mode == GameMode::Trial);
  stage.competition->startSession(*stage.session, false);
  if (!stage.minimap) stage.minimap.emplace(s.track.centerline);
}

// The index of `current` in `names` by `same`, appending it where it is not one of them (a track
// spec or car file given by its path is offered beside the shipped ones).
template <typename Same>
int pickIn(std::vector<std::string>& names, const std::string& current, Same same) {
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (same(names[i])) return static_cast<int>(i);
  }
  names.push_back(current);
  return static_cast<int>(names.size()) - 1;
}

// The dropdowns' names, with the stage's own track and car picked ("default" is the default
// track's own name).
SessionChoice choiceFor(const CommonOptions& options) {
  SessionChoice choice{shippedTracks(), shippedCars(), 0, 0};
  const std::filesystem::path track = selectedTrackPath(options.track);
  choice.track = pickIn(choice.tracks, options.track,
                        [&](const std::string& name) { return selectedTrackPath(name) == track; });
  choice.car = pickIn(choice.cars, options.car, [&](const std::string& name) { return name == options.car; });
  return choice;
}

}  // namespace

std::optional<int> runGameWindow(const GameWindowOptions& game, const CommonOptions& options,
                                 std::string& why_no_window, std::string* replay_chosen,
                                 std::optional<SplitChoice>* split_chosen) {
  // From the first line of main().
  const auto started = processStart();
  CompetitionOptions competition_options = game.competition;
  // Under the autopilot nobody is at the keyboard to type a name.
  competition_options.ask_name = competition_options.ask_name && !game.autopilot && !game.scr;
  Result<std::unique_ptr<Stage>> loaded = loadStage(options, competition_options);
  if (!loaded) {
    std::cerr << "redline: " << loaded.error().message() << '\n';
    return kExitBadInput;
  }
  std::unique_ptr<Stage> stage = std::move(loaded.value());
  installStopSignals();  // Before GameIo and the window start SDL's subsystems.
  stage->race = game.race;
  stage->autopilot = game.autopilot;
  GameIo io({game.fullscreen, game.fps_cap, game.fps_cap_given});  // settings.toml, then the devices.
  const GlWindowSettings ws{io.display().width_px, io.display().height_px, false, io.display().fullscreen, io.display().vsync};
  const std::unique_ptr<GlWindow> window = GlWindow::open(ws, why_no_window);
  if (!window) return std::nullopt;
  io.start(*window);
  // By itself on the first start; never under --autopilot, which skips every menu and prompt.
  // Nor with an SCR client driving: the game would stand still under it until a key was pressed.
  ControlsOverlay help(io.settings().controls_help_seen || game.autopilot || game.scr.has_value(), io.settingsPath());

  ImGuiLayer imgui(window->window(), window->context());
  // The menus answer the keyboard (arrows, Enter, Esc) and a pad (d-pad, A, B) as well as the mouse.
  ImGui::GetIO().ConfigFlags |= ImGuiConfigFlags_NavEnableKeyboard | ImGuiConfigFlags_NavEnableGamepad;
  startStage(*stage, io.assistPreset());
  SessionChoice choice = choiceFor(stage->options);
  bool in_menu = game.menu && !game.autopilot;
  MainMenu menu(choice.tracks, choice.cars, choice.track, choice.car, game.race);
  CameraMode camera = parseCameraMode(game.camera).value_or(CameraMode::Chase);
  // The quality preset: --quality, else the settings' (changed in the menu, it applies at once);
  // auto resolved by the rasteriser (render/quality_preset.h).
  const auto wantedQuality = [&] {
    return resolveQualityFor(game.quality.empty() ? io.quality() : parseQualityPreset(game.quality).value_or(QualityPreset::Auto),
                             stage->renderer->softwareRasteriser());
  };
  RenderSettings settings = renderSettingsFor(wantedQuality());
  bool paused = false, quit = false, panel = false, switch_stage = false, restart = false;
  double accumulator = 0, fps = 0;
  double effects_shown_s = 0;  // The sim time the last frame showed: the effects age by the difference.
  auto last = Clock::now();
  long frames = 0;
  double first_frame_ms = 0, frames_s = 0;
  auto first_frame = Clock::now();
  // (Negative: not yet. Plain doubles: GCC 12 warns of std::optional<double> read uninitialised.)
  double race_over_at_s = -1;  // Wall time (frames_s) the race was Done, for --autopilot.
  double player_flag_s = -1;   // Sim time the player took the flag.
  std::vector<FieldCar> others;
  // play --driver scr: the client's link, and the player's car on the manual box it drives.
  std::optional<ScrRealtimeLink> scr;
  if (game.scr) {
    const int tick_hz = static_cast<int>(std::lround(1.0 / stage->session->tickS()));
    Result<ScrRealtimeLink> link = ScrRealtimeLink::open(*game.scr, stage->session->settings().gearbox.topGear(), tick_hz);
    if (!link) {
      std::cerr << "redline: " << link.error().message() << '\n';
      return kExitBadInput;
    }
    scr.emplace(std::move(link.value()));
    stage->session->useManualGearbox();
    std::cerr << "redline: SCR client: waiting on UDP " << game.scr->address << ':' << game.scr->port << '\n';
  }

  while (!quit) {
    GameCompetition& competition = *stage->competition;
    GameSession& session = *stage->session;
    if (stopSignal() != 0) {
      // kill / Ctrl+C: out of the race as by Quit, but no results screen to wait on.
      if (session.race()) session.retirePlayer();
      std::cerr << "redline: " << stopSignalName(stopSignal()) << ": stopping\n";
      break;
    }
    SDL_Event e;
    while (SDL_PollEvent(&e)) {
      if (io.handleEvent(e) || imgui.handle(e)) continue;
      if (e.type == SDL_QUIT) {
        if (in_menu) {
          quit = true;
          continue;
        }
        if (session.race()) session.retirePlayer();
        quit = competition.requestQuit(session);
      }
      if (e.type != SDL_KEYDOWN || e.key.repeat || in_menu) continue;
      if (e.key.keysym.scancode == SDL_SCANCODE_F1 && !competition.blocking()) help.toggle();
      if (competition.blocking() || competition.handleKey(e.key.keysym.scancode)) continue;
      if (e.key.keysym.scancode == SDL_SCANCODE_TAB) panel = !panel;
    }

    const auto now = Clock::now();
    const double frame_s = std::chrono::duration<double>(now - last).count();
    last = now;
    if (frame_s > 0) fps = fps == 0 ? 1.0 / frame_s : 0.9 * fps + 0.1 / frame_s;
    const MappedInput actions = io.frame(frame_s);  // Keyboard, pads and wheels (settings.toml's bindings).
    if (help.showing() && !competition.blocking() && !in_menu) {
      if (actions.pause) help.close();  // Esc closes the overlay rather than pausing under it.
    } else if (!competition.blocking() && !in_menu) {  // Not while the player types a name.
      if (actions.pause) paused = !paused;
      if (actions.camera) camera = nextCameraMode(camera);
      if (actions.reset_car) session.resetCar();
    }
    // The game stands still while paused, in the menu, while the mouse is over the tuning panel
    // (the player tunes) or while the controls overlay is up. Over the tuning panel only: over the
    // race's results (a window too), the cool-down lap stood still while the pointer rested there,
    // race control never reached Done, and the autopilot's game never quit.
    const bool over_panel = panel && !in_menu && imgui.mouseOverPanel();
    const bool frozen = in_menu || paused || over_panel || competition.blocking() || help.showing();
    if (!frozen) accumulator += std::min(frame_s, kMaxFrameS);
    const RaceControl* race = session.race();
    while (accumulator >= session.tickS()) {
      DriverInput input = io.tickInput();
      // The AI drives under the autopilot, and after the flag (the cool-down lap).
      bool ai_drives = game.autopilot || player_flag_s >= 0;
      if (scr) {
        // Real time: the client's last action; until it identifies, the AI holds its car.
        scr->beforeTick(session.field(), session.playerIndex());
        const std::optional<DriverInput> client = scr->input(session.current());
        ai_drives = ai_drives || !client;
        if (client) input = *client;
        if (scr->takeShutdown()) quit = true;
        if (scr->takeRestart()) restart = true;
      }
      const std::optional<LapRecord> lap = session.tick(ai_drives ? nullptr : &input);
      io.afterTick(session.previous(), session.current(), session.inContact(), session.tickS());
      competition.afterTick(session, lap);
      accumulator -= session.tickS();
      if (race && player_flag_s < 0 &&
          race->standing(static_cast<int>(session.playerIndex())).status != CarRaceStatus::Running) {
        player_flag_s = session.timeS();
      }
    }
    if (race && player_flag_s >= 0 && session.timeS() - player_flag_s >= kResultsAfterFinishS) {
      competition.openRaceResults(session);
    }
    if (race && race->phase() == RacePhase::Done && race_over_at_s < 0) race_over_at_s = frames_s;
    io.output(session.current(), !frozen);  // Force feedback and sound; stopped while frozen.

    if (const QualityPreset q = wantedQuality(); q != settings.quality) {
      RenderSettings next = renderSettingsFor(q);  // The tuning panel's effect switches stay.
      next.shadows = settings.shadows, next.antialias = settings.antialias, next.fog = settings.fog;
      next.mirror = settings.mirror, next.occlusion = settings.occlusion;
      settings = next;
    }
    int width = 0, height = 0;
    window->size(width, height);
    const double alpha = accumulator / session.tickS();
    const VehicleState shown = interpolate(session.previous(), session.current(), alpha);
    fieldCars(session, alpha, others);
    // The time of day: --time-of-day, else the settings' (the menu's change applies at once).
    settings.time_of_day = game.time_of_day.empty() ? io.settings().display.time_of_day
                                                    : parseTimeOfDay(game.time_of_day).value_or(TimeOfDay::Noon);
    // The render scale (render/render_scale.h): --render-scale, else the settings' (the menu's
    // change applies at once), else the preset's (0 in the settings).
    settings.render_scale = chosenRenderScale(game.render_scale, io.settings().display.render_scale, settings.quality);
    const double shown_s = session.timeS() + accumulator;
    stage->renderer->advanceEffects(std::max(0.0, shown_s - effects_shown_s));
    effects_shown_s = shown_s;
    // The gantry's start lights as race control has them (0 off the grid and after lights out).
    stage->renderer->setStartLights(session.race() != nullptr ? session.race()->lightsLit() : 0);
    competition.countFrame(stage->renderer->draw(shown, camera, settings, width, height, competition.ghosts(session), others));
    imgui.beginFrame();
    if (in_menu) {
      switch (menu.draw()) {
        case MainMenuAction::Start: {
          if (split_chosen && menu.setup().mode == GameMode::Race && menu.setup().players > 1) {
            // Split screen has a window loop of its own (split_window.h): the caller runs it.
            *split_chosen = SplitChoice{menu.setup(), menu.track(), menu.car()};
            quit = true;
            break;
          }
          in_menu = false;
          stage->race = menu.setup();
          const bool same = menu.track() == choice.tracks[static_cast<std::size_t>(choice.track)] &&
                            menu.car() == choice.cars[static_cast<std::size_t>(choice.car)];
          if (same) {
            restart = true;
          } else {
            choice.track = static_cast<int>(std::find(choice.tracks.begin(), choice.tracks.end(), menu.track()) - choice.tracks.begin());
            choice.car = static_cast<int>(std::find(choice.cars.begin(), choice.cars.end(), menu.car()) - choice.cars.begin());
            switch_stage = true;
          }
          break;
        }
        case MainMenuAction::WatchReplay:
          if (replay_chosen) *replay_chosen = menu.replay().string();
          quit = true;
          break;
        case MainMenuAction::Settings: io.openSettings(); break;
        case MainMenuAction::Quit: quit = true; break;
        case MainMenuAction::None: break;
      }
      if (io.settingsOpen()) io.drawSettings();
    } else {
      HudData hud = session.hud(fps);
      io.decorateHud(hud);  // The player's units.
      competition.fillHud(session, hud);
      fillRaceHud(session, hud);
      if (session.cars() > 1) {
        hud.minimap = stage->minimap ? &*stage->minimap : nullptr;
        fillMap(session, hud);
      }
      session.setPlayerName(competition.driver());
      if (!paused && !competition.showingResults() && !help.showing()) {  // Not over the menus' windows.
        drawNameTags(session, others,
                     cameraView(camera, shown, stage->tuned, static_cast<float>(width) / static_cast<float>(std::max(height, 1))),
                     width, height);
      } else {
        // The middle of the screen is the menu's: no banners or lights over it.
        clearHudMiddle(hud);
      }
      drawHud(hud);
    }
    if (!in_menu && competition.drawUi(session)) {
      if (game.menu && !game.autopilot) {
        // Results closed: back to the main menu, over a fresh grid.
        in_menu = true;
        menu.reopen();
        restart = true;
      } else {
        quit = true;
      }
    }
    if (!in_menu && !competition.blocking()) help.draw(io.settings().controls.bindings);  // After the name prompt.
    if (panel && !in_menu) {
      const TuningPanelResult tuning = drawTuningPanel(stage->tuned, settings, camera, choice);
      if (tuning.settings_changed) session.applySettings(stage->tuned);  // Reaches the car next tick.
      stage->tuned_before = stage->tuned_before || tuning.settings_changed;
      if (tuning.reset_car) session.resetCar();
      switch_stage = switch_stage || tuning.selection_changed;
    }
    if (paused && !io.settingsOpen()) {
      switch (pauseMenu()) {
        case MenuChoice::Settings: io.openSettings(); break;
        case MenuChoice::Controls: paused = false; help.open(); break;
        case MenuChoice::Resume: paused = false; break;
        case MenuChoice::Restart:
          restart = true;
          paused = false;
          break;
        case MenuChoice::Quit:
          paused = false;
          if (session.race()) session.retirePlayer();  // Out of the race: a DNF unless already in.
          quit = competition.requestQuit(session);
          break;
        case MenuChoice::None: break;
      }
    }
    if (paused) io.drawSettings();
    if (paused) {
      drawPauseBanner(nullptr);
    } else if (over_panel && !competition.blocking() && !help.showing()) {
      drawPauseBanner("while the pointer is over the panel");
    }
    imgui.endFrame();
    SDL_GL_SwapWindow(window->window());
    if (++frames == 1) {
      first_frame_ms = std::chrono::duration<double, std::milli>(Clock::now() - started).count();
      std::cerr << "redline: first frame " << first_frame_ms << " ms after start\n";
      first_frame = Clock::now();
    }
    frames_s = std::chrono::duration<double>(Clock::now() - first_frame).count();  // First frame to this one.
    if (game.max_frames > 0 && frames >= game.max_frames) quit = true;
    // The autopilot's race is over once race control is Done and its results have been up a
    // moment: the game quits by itself.
    if (game.autopilot && race_over_at_s >= 0 && frames_s - race_over_at_s >= kAutopilotResultsS) quit = true;
    if (restart && !quit) {
      // A new session on the grid (of the stage's mode), at the end of the frame: `session`
      // above refers to the old one until here.
      restart = false;
      stage->session = newSession(*stage, competition.driver(), stage->options.seed);
      if (scr) {
        scr->restarted();
        stage->session->useManualGearbox();
      }
      competition.showGhost(stage->race.mode == GameMode::Trial);
      competition.startSession(*stage->session, stage->tuned_before);
      accumulator = 0;
      player_flag_s = -1;
      race_over_at_s = -1;
    }
    if (switch_stage && !quit) {
      // Another track or car: the laps so far are stored as they were driven; the new stage
      // starts on its grid. A selection that will not load keeps this one and says why.
      switch_stage = false;
      CommonOptions next = stage->options;
      next.track = choice.tracks[static_cast<std::size_t>(choice.track)];
      next.car = choice.cars[static_cast<std::size_t>(choice.car)];
      Result<std::unique_ptr<Stage>> other = loadStage(next, competition_options);
      if (other) {
        competition.finish(session);
        const RaceSetup race_setup = stage->race;
        stage = std::move(other.value());
        stage->race = race_setup;
        stage->autopilot = game.autopilot;
        startStage(*stage, io.assistPreset());
        if (scr) {
          scr->restarted();
          stage->session->useManualGearbox();
        }
        accumulator = 0;
        player_flag_s = -1;
        race_over_at_s = -1;
        std::cerr << "redline: now " << stage->selection.track.name << " with " << next.car << '\n';
      } else {
        std::cerr << "redline: " << other.error().message() << '\n';
        choice = choiceFor(stage->options);
      }
    }
    if (io.frameCapHz() > 0) {
      // Sleep out the rest of the frame's share of a second.
      const auto next = now + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / io.frameCapHz()));
      std::this_thread::sleep_until(next);
    }
  }
  io.saveIfChanged();
  const int code = stage->competition->finish(*stage->session);
  std::string scr_json;
  if (scr) {
    scr->shutdown();
    const ScrClientReport& r = scr->report();
    scr_json = ",\"scr\":{\"mode\":\"realtime\",\"port\":" + std::to_string(r.port) +
               ",\"identifications\":" + std::to_string(r.identifications) + ",\"answers\":" + std::to_string(r.answers) +
               ",\"late_steps\":" + std::to_string(scr->lateSteps()) + ",\"faults_total\":" + std::to_string(r.faults.total()) + "}";
  }
  if (options.json) {
    std::cout << "{\"frames\":" << frames << ",\"first_frame_ms\":" << first_frame_ms << ",\"frames_s\":" << frames_s
              << "," << io.jsonFields() << stage->competition->jsonFields(*stage->session)
              << ",\"controls_overlay\":" << (help.showing() ? "true" : "false")
              << ",\"mode\":\"" << gameModeName(stage->race.mode) << "\",\"autopilot\":" << (game.autopilot ? "true" : "false")
              << raceJsonField(*stage->session) << scr_json
              << (stopSignal() != 0 ? std::string(",\"stopped_by\":\"") + stopSignalName(stopSignal()) + "\"" : std::string())
              << "}\n";
  }
  stage->renderer.reset();  // Its GL objects go while the window's context still exists.
  return code;
}

}  // namespace redline
