#include "app/game_window.h"

#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <iostream>
#include <memory>
#include <thread>

#include "app/car_selection.h"
#include "app/game_competition.h"
#include "app/game_session.h"
#include "app/gl_window.h"
#include "app/io/game_io.h"
#include "render/interpolate.h"
#include "render/renderer.h"
#include "ui/hud.h"
#include "ui/imgui_layer.h"
#include "ui/tuning_panel.h"

namespace redline {

namespace {

using Clock = std::chrono::steady_clock;
// A stall (a window drag, a breakpoint) runs at most this much sim time at once, so the
// catch-up cannot spiral (docs/DESIGN.md, "The loop").
constexpr double kMaxFrameS = 0.25;

enum class MenuChoice { None, Resume, Restart, Settings, Quit };

MenuChoice pauseMenu() {
  MenuChoice choice = MenuChoice::None;
  const ImVec2 screen = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos({screen.x / 2, screen.y / 2}, ImGuiCond_Always, {0.5f, 0.5f});
  ImGui::Begin("Paused", nullptr, ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoCollapse);
  if (ImGui::Button("Resume (Esc)", {200, 0})) choice = MenuChoice::Resume;
  if (ImGui::Button("Restart", {200, 0})) choice = MenuChoice::Restart;
  if (ImGui::Button("Settings", {200, 0})) choice = MenuChoice::Settings;
  if (ImGui::Button("Quit", {200, 0})) choice = MenuChoice::Quit;
  ImGui::TextUnformatted("C camera, Tab tuning, T telemetry, F11 fullscreen, V vsync");
  ImGui::End();
  return choice;
}

}  // namespace

std::optional<int> runGameWindow(const GameWindowOptions& game, const CommonOptions& options,
                                 std::string& why_no_window) {
  const auto started = Clock::now();
  const Result<SessionSelection> selection = loadSessionSelection(options);
  if (!selection) {
    std::cerr << "redline: " << selection.error().message() << '\n';
    return kExitBadInput;
  }
  const CarSettings& car = selection.value().car;
  const VehicleModel model = selection.value().model;
  const Track& track = selection.value().track;
  GameIo io({game.fullscreen, game.fps_cap, game.fps_cap_given});  // settings.toml, then the devices.
  Result<GameCompetition> opened = GameCompetition::open(game.competition, options, track);
  if (!opened) {
    std::cerr << "redline: " << opened.error().message() << '\n';
    return kExitBadInput;
  }
  GameCompetition& competition = opened.value();
  const GlWindowSettings ws{io.display().width_px, io.display().height_px, false, io.display().fullscreen, io.display().vsync};
  const std::unique_ptr<GlWindow> window = GlWindow::open(ws, why_no_window);
  if (!window) return std::nullopt;
  io.start(*window);

  Renderer renderer(track, car);
  ImGuiLayer imgui(window->window(), window->context());
  auto session = std::make_unique<GameSession>(track, car, model, false);
  competition.startSession(*session, false);
  CameraMode camera = parseCameraMode(game.camera).value_or(CameraMode::Chase);
  RenderSettings settings;
  CarSettings tuned = car;
  bool paused = false, quit = false, panel = false, tuned_before = false;
  double accumulator = 0, fps = 0;
  auto last = Clock::now();
  long frames = 0;
  double first_frame_ms = 0, frames_s = 0;
  auto first_frame = Clock::now();

  while (!quit) {
    SDL_Event e;
    while (SDL_PollEvent(&e)) {
      if (io.handleEvent(e) || imgui.handle(e)) continue;
      if (e.type == SDL_QUIT) quit = competition.requestQuit(*session);
      if (e.type != SDL_KEYDOWN || e.key.repeat) continue;
      if (competition.blocking() || competition.handleKey(e.key.keysym.scancode)) continue;
      if (e.key.keysym.scancode == SDL_SCANCODE_TAB) panel = !panel;
    }

    const auto now = Clock::now();
    const double frame_s = std::chrono::duration<double>(now - last).count();
    last = now;
    if (frame_s > 0) fps = fps == 0 ? 1.0 / frame_s : 0.9 * fps + 0.1 / frame_s;
    const MappedInput actions = io.frame(frame_s);  // Keyboard, pads and wheels (settings.toml's bindings).
    if (!competition.blocking()) {  // Not while the player types a name.
      if (actions.pause) paused = !paused;
      if (actions.camera) camera = nextCameraMode(camera);
      if (actions.reset_car) session->resetCar();
    }
    // The game stands still while paused or while the mouse is over a panel.
    const bool frozen = paused || imgui.mouseOverPanel() || competition.blocking();
    if (!frozen) accumulator += std::min(frame_s, kMaxFrameS);
    while (accumulator >= session->tickS()) {
      const DriverInput input = io.tickInput();
      const std::optional<LapRecord> lap = session->tick(&input);
      io.afterTick(session->previous(), session->current(), session->inContact(), session->tickS());
      competition.afterTick(*session, lap);
      accumulator -= session->tickS();
    }
    io.output(session->current(), !frozen);  // Force feedback and sound; stopped while frozen.

    int width = 0, height = 0;
    window->size(width, height);
    const VehicleState shown = interpolate(session->previous(), session->current(), accumulator / session->tickS());
    competition.countFrame(renderer.draw(shown, camera, settings, width, height, competition.ghosts(*session)));
    imgui.beginFrame();
    HudData hud = session->hud(fps);
    io.decorateHud(hud);  // The player's units.
    competition.fillHud(*session, hud);
    drawHud(hud);
    if (competition.drawUi(*session)) quit = true;
    if (panel) {
      const TuningPanelResult tuning = drawTuningPanel(tuned, settings, camera);
      if (tuning.settings_changed) session->applySettings(tuned);  // Reaches the car next tick.
      tuned_before = tuned_before || tuning.settings_changed;
      if (tuning.reset_car) session->resetCar();
    }
    if (paused && !io.settingsOpen()) {
      switch (pauseMenu()) {
        case MenuChoice::Settings: io.openSettings(); break;
        case MenuChoice::Resume: paused = false; break;
        case MenuChoice::Restart:
          session = std::make_unique<GameSession>(track, tuned, model, false);
          competition.startSession(*session, tuned_before);
          accumulator = 0;
          paused = false;
          break;
        case MenuChoice::Quit: paused = false; quit = competition.requestQuit(*session); break;
        case MenuChoice::None: break;
      }
    }
    if (paused) io.drawSettings();
    imgui.endFrame();
    SDL_GL_SwapWindow(window->window());
    if (++frames == 1) {
      first_frame_ms = std::chrono::duration<double, std::milli>(Clock::now() - started).count();
      std::cerr << "redline: first frame " << first_frame_ms << " ms after start\n";
      first_frame = Clock::now();
    }
    frames_s = std::chrono::duration<double>(Clock::now() - first_frame).count();  // First frame to this one.
    if (game.max_frames > 0 && frames >= game.max_frames) quit = true;
    if (io.frameCapHz() > 0) {
      // Sleep out the rest of the frame's share of a second.
      const auto next = now + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / io.frameCapHz()));
      std::this_thread::sleep_until(next);
    }
  }
  const int code = competition.finish(*session);
  if (options.json) {
    std::cout << "{\"frames\":" << frames << ",\"first_frame_ms\":" << first_frame_ms << ",\"frames_s\":" << frames_s
              << "," << io.jsonFields() << competition.jsonFields(*session) << "}\n";
  }
  return code;
}

}  // namespace redline
