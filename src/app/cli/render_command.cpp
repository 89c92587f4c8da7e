#include "app/cli/render_command.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdlib>
#include <ctime>
#include <iostream>
#include <nlohmann/json.hpp>
#include <vector>

#include "app/cli/car_selection.h"
#include "app/game/game_session.h"
#include "app/game/gl_window.h"
#include "app/cli/quality_option.h"
#include "app/cli/render_scale_option.h"
#include "app/cli/time_of_day_option.h"
#include "app/cli/result_json.h"
#include "app/game/screenshot.h"
#include "assets/car_mesh.h"
#include "render/gl/debug_output.h"
#include "render/interpolate.h"
#include "render/quality_preset.h"
#include "render/renderer.h"
#include "ui/hud.h"
#include "ui/imgui_layer.h"

namespace redline {

namespace {

double percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  const auto i = static_cast<std::size_t>(std::clamp(p * static_cast<double>(v.size() - 1) + 0.5, 0.0,
                                                     static_cast<double>(v.size() - 1)));
  return v[i];
}

// Frames are 1/60 s of sim apart, as the game at its default cap.
constexpr double kFrameS = 1.0 / 60.0;

// The GPU timer's frames read since the last call, each once, into the run's samples.
void takeGpuFrames(GpuTimer& timer, std::vector<double>& total_ms, std::array<std::vector<double>, kGpuPasses>& pass_ms) {
  for (const GpuFrameTimes& t : timer.takeCompleted()) {
    total_ms.push_back(t.total_ms);
    for (std::size_t p = 0; p < kGpuPasses; ++p) {
      if (t.pass_ms[p] >= 0) pass_ms[p].push_back(t.pass_ms[p]);
    }
  }
}

// CPU time used so far (ms) by `clock`: CLOCK_PROCESS_CPUTIME_ID, every thread of the process (on a
// software rasteriser its threads too), or CLOCK_THREAD_CPUTIME_ID, this one. A frame's CPU time
// is the work it took wherever it ran; on a loaded machine its wall time also holds the time the
// process waited for a core. Three runs of the low preset at load 15–21 here: 3.4–4.9 fps, and
// 60.6–67.5 ms of CPU a frame (cache and memory shared with the load still move it).
double cpuMs(clockid_t clock) {
  timespec t{};
  clock_gettime(clock, &t);
  return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_nsec) * 1e-6;
}

}  // namespace

int runRenderCommand(const RenderOptions& r, const CommonOptions& options) {
  const auto camera = parseCameraMode(r.camera);
  if (!camera) {
    std::cerr << "redline: key '--camera': expected chase, inside or bumper, got '" << r.camera << "'\n";
    return kExitBadInput;
  }
  const std::optional<QualityPreset> quality = parseQualityOption(r.quality);
  if (!quality) return kExitBadInput;
  const std::optional<TimeOfDay> time_of_day = parseTimeOfDayOption(r.time_of_day);
  if (!time_of_day) return kExitBadInput;
  std::optional<float> render_scale;
  if (!r.render_scale.empty()) {
    render_scale = parseRenderScaleOption(r.render_scale);
    if (!render_scale) return kExitBadInput;
  }
  const Result<SessionSelection> selection = loadSessionSelection(options);
  if (!selection) {
    std::cerr << "redline: " << selection.error().message() << '\n';
    return kExitBadInput;
  }
  const CarSettings& car = selection.value().car;
  const VehicleModel model = selection.value().model;
  const Track& track = selection.value().track;

  std::string why;
  GlWindowSettings ws;
  ws.width = r.width;
  ws.height = r.height;
  ws.hidden = true;
  ws.vsync = false;  // Frame times are the renderer's, not the display's.
  const std::unique_ptr<GlWindow> window = GlWindow::open(ws, why);
  if (!window) {
    std::cerr << "redline: cannot render: " << why << '\n';
    return kExitRuntime;
  }
  int width = r.width, height = r.height;
  window->size(width, height);

  Renderer renderer(track, car, selection.value().body ? &*selection.value().body : nullptr);
  renderer.setMeasuring(true);  // GPU time and GL errors: this command's JSON reports them.
  ImGuiLayer imgui(window->window(), window->context());
  GameSession session(track, car, model, true);
  const Minimap minimap(track.centerline);  // The HUD's, with the one car on it.
  // The car is well under way before the first timed frame (3 s of the AI's lap by default).
  for (double t = 0; t < r.warmup_s; t += session.tickS()) session.tick(nullptr);

  const char* gl_renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));  // For the JSON.
  const QualityPreset resolved = resolveQualityFor(*quality, renderer.softwareRasteriser());
  RenderSettings settings = renderSettingsFor(resolved);
  settings.naive = r.naive;
  settings.time_of_day = *time_of_day;
  settings.shadows = r.shadows;
  settings.antialias = r.antialias;
  settings.mirror = r.mirror;
  settings.occlusion = r.occlusion;
  settings.submit_parts = r.submit_parts;
  settings.sky_clear = !r.smooth_sky;
  settings.cpu_smoothing = !r.shader_smoothing;
  settings.view_distance_m = static_cast<float>(r.view_distance_m);
  settings.view_bearing_deg = static_cast<float>(r.view_bearing_deg);
  if (render_scale) settings.render_scale = *render_scale;
  if (r.upscale_sharpness >= 0) settings.upscale_sharpness = static_cast<float>(r.upscale_sharpness);
  int scene_width = width, scene_height = height;
  bool smoothed_on_cpu = false;
  std::vector<double> frame_ms, cpu_ms, cpu_main_ms;
  std::vector<double> triangles, triangles_shadow, car_triangles_shadow, hidden, draw_calls, gpu_ms;
  std::array<std::vector<double>, kGpuPasses> pass_ms;
  int gl_errors = 0;
  std::vector<std::uint8_t> pixels;
  const double ticks_per_frame = kFrameS / session.tickS();
  double tick_debt = 0;
  for (int f = 0; f < r.frames; ++f) {
    const auto start = std::chrono::steady_clock::now();
    const double cpu_start = cpuMs(CLOCK_PROCESS_CPUTIME_ID), main_start = cpuMs(CLOCK_THREAD_CPUTIME_ID);
    // The fixed tick runs at its own rate; the frame shows the point between the last two ticks
    // that its time falls on.
    tick_debt += ticks_per_frame;
    while (tick_debt >= 1) {
      session.tick(nullptr);
      tick_debt -= 1;
    }
    const VehicleState shown = interpolate(session.previous(), session.current(), tick_debt);
    renderer.advanceEffects(kFrameS);  // The sim time each frame shows past the last.
    const FrameStats stats = renderer.draw(shown, *camera, settings, width, height);
    if (r.hud) {
      imgui.beginFrame();
      const double fps = frame_ms.empty() ? 0.0 : 1000.0 / percentile(frame_ms, 0.5);
      HudData hud = session.hud(fps);
      hud.minimap = &minimap;
      const Vec3& p = session.current().position;
      hud.map_cars.push_back({static_cast<float>(p.x), static_cast<float>(p.y), kCarPaint, true});
      drawHud(hud);
      imgui.endFrame();
    }
    if (f + 1 == r.frames) pixels = readPixels(width, height);
    SDL_GL_SwapWindow(window->window());
    glFinish();  // Count the frame only once the rasteriser has finished it.
    frame_ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    cpu_ms.push_back(cpuMs(CLOCK_PROCESS_CPUTIME_ID) - cpu_start);
    cpu_main_ms.push_back(cpuMs(CLOCK_THREAD_CPUTIME_ID) - main_start);
    triangles.push_back(static_cast<double>(stats.triangles_drawn));
    triangles_shadow.push_back(static_cast<double>(stats.triangles_shadow));
    car_triangles_shadow.push_back(static_cast<double>(stats.car_triangles_shadow));
    hidden.push_back(stats.chunks_hidden);
    draw_calls.push_back(stats.draw_calls);
    gl_errors += stats.gl_errors;
    takeGpuFrames(renderer.gpuTimer(), gpu_ms, pass_ms);
    smoothed_on_cpu = stats.smoothed_on_cpu;
    scene_width = stats.scene_width_px, scene_height = stats.scene_height_px;
  }
  // The frames still in flight, each read once: a run of three frames has three figures.
  renderer.gpuTimer().finish();
  takeGpuFrames(renderer.gpuTimer(), gpu_ms, pass_ms);
  if (!writePng(r.out, width, height, pixels)) {
    std::cerr << "redline: key '--out': cannot write '" << r.out << "'\n";
    return kExitBadInput;
  }
  const double median_ms = percentile(frame_ms, 0.5);
  nlohmann::ordered_json j;
  j["frames"] = r.frames;
  j["width"] = width;
  j["height"] = height;
  j["fps_median"] = 1000.0 / median_ms;
  j["frame_ms_p95"] = percentile(frame_ms, 0.95);
  // The CPU time a frame took, in all the process's threads and in this (the main) one (cpuMs).
  j["cpu_ms_median"] = percentile(cpu_ms, 0.5);
  j["cpu_main_thread_ms_median"] = percentile(cpu_main_ms, 0.5);
  {
    double load[1] = {-1};
    j["load_average_1m"] = getloadavg(load, 1) == 1 ? nlohmann::ordered_json(load[0]) : nlohmann::ordered_json(nullptr);
  }
  j["triangles_drawn_median"] = percentile(triangles, 0.5);
  // The shadow pass's share of triangles_drawn_median, and the cars' part of that.
  j["triangles_shadow_median"] = percentile(triangles_shadow, 0.5);
  j["car_triangles_shadow_median"] = percentile(car_triangles_shadow, 0.5);
  j["triangles_scene"] = renderer.sceneTriangles();
  j["chunks_hidden_median"] = percentile(hidden, 0.5);
  j["gl_renderer"] = gl_renderer != nullptr ? gl_renderer : "";
  j["camera"] = cameraModeName(*camera);
  j["naive"] = r.naive;
  j["smoothing_on_cpu"] = smoothed_on_cpu;
  j["quality"] = qualityPresetName(resolved);
  j["time_of_day"] = timeOfDayName(*time_of_day);
  // The scene's fraction of the window per axis (render/render_scale.h) and the target it drew
  // into, as GL holds it; the HUD is at width×height.
  j["render_scale"] = settings.render_scale;
  j["upscale_sharpness"] = settings.upscale_sharpness;
  j["internal_width"] = scene_width;
  j["internal_height"] = scene_height;
  j["draw_calls_median"] = percentile(draw_calls, 0.5);
  // Timer queries (render/gl/gpu_timer.h): null where the driver has none or none arrived.
  j["gpu_ms_median"] = gpu_ms.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(percentile(gpu_ms, 0.5));
  nlohmann::ordered_json passes = nlohmann::ordered_json::object();
  for (std::size_t p = 0; p < kGpuPasses; ++p) {
    if (!pass_ms[p].empty()) passes[gpuPassName(static_cast<GpuPass>(p))] = percentile(pass_ms[p], 0.5);
  }
  j["gpu_ms_by_pass_median"] = gpu_ms.empty() ? nlohmann::ordered_json(nullptr) : passes;
  // How many frames gave a GPU time, and how many read as impossible (gl/gpu_timer.h) and were left out.
  j["gpu_frames_timed"] = gpu_ms.size();
  j["gpu_frames_rejected"] = renderer.gpuTimer().rejectedFrames();
  // What the effects pass had at the last frame (render/passes/effects_emit.h).
  j["smoke_puffs"] = renderer.effects().smoke().alive();
  j["skid_segments"] = renderer.effects().marks().size();
  j["sparks"] = renderer.effects().sparks().alive();
  // KHR_debug's callback, where installed, sees every error glGetError would report (and the
  // high-severity messages too): counting both would count one error twice.
  j["gl_errors"] = glDebugOutputInstalled() ? glDebugErrors() : gl_errors;
  if (options.json) {
    std::cout << jsonLine(j) << '\n';
  } else {
    std::cout << "rendered " << r.frames << " frames " << width << "x" << height << " on " << j["gl_renderer"].get<std::string>()
              << ": " << j["fps_median"].get<double>() << " fps median, " << j["frame_ms_p95"].get<double>()
              << " ms p95; wrote " << r.out << '\n';
  }
  return kExitOk;
}

}  // namespace redline
