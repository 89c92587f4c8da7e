#include "app/game/replay_window.h"

#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <iostream>
#include <memory>
#include <optional>
#include <thread>

#include "app/game/field_view.h"
#include "app/game/gl_window.h"
#include "app/game/race_view.h"
#include "app/game/render_scale_choice.h"
#include "app/game/replay_viewer.h"
#include "app/game/window_loop_timing.h"
#include "assets/car_model.h"
#include "render/interpolate.h"
#include "render/renderer.h"
#include "ui/hud.h"
#include "ui/imgui_layer.h"

namespace redline {

namespace {

using Clock = std::chrono::steady_clock;
constexpr double kSeekStepS = 5.0;   // Left and right arrows.

/// The viewer's panel; returns a time to seek to when the slider moved.
std::optional<double> replayPanel(ReplayViewer& viewer, CameraMode& camera) {
  std::optional<double> seek;
  const ImVec2 screen = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos({screen.x / 2, screen.y - 12}, ImGuiCond_Always, {0.5f, 1.0f});
  ImGui::Begin("Replay", nullptr, ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoCollapse);
  auto t = static_cast<float>(viewer.timeS());
  ImGui::SetNextItemWidth(420);
  if (ImGui::SliderFloat("##time", &t, 0.0f, static_cast<float>(viewer.durationS()), "%.2f s")) seek = t;
  ImGui::SameLine();
  ImGui::Text("/ %.2f s", viewer.durationS());
  if (ImGui::Button(viewer.paused() ? "Play (Space)" : "Pause (Space)", {130, 0})) viewer.setPaused(!viewer.paused());
  for (const double s : {0.25, 0.5, 1.0, 2.0, 4.0}) {
    ImGui::SameLine();
    char label[16];
    std::snprintf(label, sizeof label, "%gx", s);
    if (ImGui::RadioButton(label, viewer.speed() == s)) viewer.setSpeed(s);
  }
  ImGui::SameLine();
  if (ImGui::Button(cameraModeName(camera))) camera = nextCameraMode(camera);
  ImGui::TextUnformatted("Left/Right 5 s, Home start, -/+ speed, C camera, Esc quit");
  ImGui::End();
  return seek;
}

}  // namespace

std::optional<int> runReplayWindow(const std::string& path, const GameWindowOptions& game,
                                   const CommonOptions& options, std::string& why_no_window) {
  const Result<ReplayScene> scene = loadReplayScene(path);
  if (!scene) {
    std::cerr << "redline: " << scene.error().message() << '\n';
    return kExitBadInput;
  }
  if (const std::optional<Error> e = ReplayViewer::unviewable(scene.value().replay, path)) {
    std::cerr << "redline: " << e->message() << '\n';
    return kExitBadInput;
  }
  GlWindowSettings ws;
  ws.fullscreen = game.fullscreen;
  ws.vsync = game.fps_cap == 60;
  const std::unique_ptr<GlWindow> window = GlWindow::open(ws, why_no_window);
  if (!window) return std::nullopt;

  // The recorded car's body made in another tool, where it still reads; else the lofted one.
  std::optional<TriangleMesh> body;
  if (!scene.value().car.visual.path.empty()) {
    if (Result<TriangleMesh> model = loadCarModel(scene.value().car.visual)) body = std::move(model.value());
  }
  Renderer renderer(scene.value().track, scene.value().car, body ? &*body : nullptr);
  ImGuiLayer imgui(window->window(), window->context());
  ReplayViewer viewer(scene.value());
  CameraMode camera = parseCameraMode(game.camera).value_or(CameraMode::Chase);
  // The game's quality preset (--quality; else auto, by the rasteriser: render/quality_preset.h).
  RenderSettings settings = renderSettingsFor(
      resolveQualityFor(parseQualityPreset(game.quality).value_or(QualityPreset::Auto), renderer.softwareRasteriser()));
  settings.time_of_day = parseTimeOfDay(game.time_of_day).value_or(TimeOfDay::Noon);  // --time-of-day.
  settings.render_scale = chosenRenderScale(game.render_scale, 0, settings.quality);  // --render-scale.
  const Minimap minimap(scene.value().track.centerline);
  std::vector<FieldCar> others;
  bool quit = false;
  double fps = 0;
  long frames = 0;
  auto last = Clock::now();
  double effects_shown_s = 0;  // The replay time the last frame showed: the effects age by the difference.
  while (!quit) {
    SDL_Event e;
    while (SDL_PollEvent(&e)) {
      if (imgui.handle(e)) continue;
      if (e.type == SDL_QUIT) quit = true;
      if (e.type != SDL_KEYDOWN) continue;
      switch (e.key.keysym.scancode) {
        case SDL_SCANCODE_ESCAPE: case SDL_SCANCODE_Q: quit = true; break;
        case SDL_SCANCODE_SPACE: if (!e.key.repeat) viewer.setPaused(!viewer.paused()); break;
        case SDL_SCANCODE_LEFT: viewer.seekS(viewer.timeS() - kSeekStepS); break;
        case SDL_SCANCODE_RIGHT: viewer.seekS(viewer.timeS() + kSeekStepS); break;
        case SDL_SCANCODE_HOME: viewer.seekS(0); break;
        case SDL_SCANCODE_MINUS: case SDL_SCANCODE_KP_MINUS: viewer.setSpeed(viewer.speed() / 2); break;
        case SDL_SCANCODE_EQUALS: case SDL_SCANCODE_KP_PLUS: viewer.setSpeed(viewer.speed() * 2); break;
        case SDL_SCANCODE_C: if (!e.key.repeat) camera = nextCameraMode(camera); break;
        case SDL_SCANCODE_F11: window->toggleFullscreen(); break;
        default: break;
      }
    }
    const auto now = Clock::now();
    const double frame_s = std::chrono::duration<double>(now - last).count();
    last = now;
    if (frame_s > 0) fps = fps == 0 ? 1.0 / frame_s : 0.9 * fps + 0.1 / frame_s;
    viewer.advance(std::min(frame_s, kMaxFrameS));

    int width = 0, height = 0;
    window->size(width, height);
    const GameSession& s = viewer.session();
    // Every car of the field, the recorded player's followed, as the game window draws a race.
    const VehicleState shown = interpolate(s.previous(), s.current(), viewer.alpha());
    fieldCars(s, viewer.alpha(), others);
    renderer.advanceEffects(std::max(0.0, viewer.timeS() - effects_shown_s));  // 0 paused or seeking back.
    effects_shown_s = viewer.timeS();
    renderer.setStartLights(s.race() != nullptr ? s.race()->lightsLit() : 0);  // As the game drew them.
    renderer.draw(shown, camera, settings, width, height, {}, others);
    imgui.beginFrame();
    HudData hud = s.hud(fps);
    fillRaceHud(s, hud);
    if (s.cars() > 1) {
      hud.minimap = &minimap;
      fillMap(s, hud);
      drawNameTags(s, others,
                   cameraView(camera, shown, scene.value().car, static_cast<float>(width) / static_cast<float>(std::max(height, 1))),
                   width, height);
    }
    drawHud(hud);
    if (const std::optional<double> t = replayPanel(viewer, camera)) viewer.seekS(*t);
    imgui.endFrame();
    SDL_GL_SwapWindow(window->window());
    if (++frames >= game.max_frames && game.max_frames > 0) quit = true;
    if (game.fps_cap > 0 && !ws.vsync) {
      std::this_thread::sleep_until(now + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / game.fps_cap)));
    }
  }
  if (options.json) {
    std::cout << "{\"frames\":" << frames << ",\"replay_time_s\":" << viewer.timeS()
              << ",\"replay_duration_s\":" << viewer.durationS() << "}\n";
  }
  return kExitOk;
}

}  // namespace redline
