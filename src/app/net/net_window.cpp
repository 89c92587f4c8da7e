#include "app/net/net_window.h"

#include <epoxy/gl.h>
#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <memory>
#include <thread>

#include "app/cli/car_selection.h"
#include "app/cli/race_json.h"
#include "app/cli/race_results_text.h"
#include "app/cli/result_json.h"
#include "app/game/gl_window.h"
#include "app/game/main_menu.h"
#include "app/game/opponents.h"
#include "app/game/stop_signal.h"
#include "app/game/window_loop_timing.h"
#include "app/io/game_io.h"
#include "app/net/net_window_thread.h"
#include "assets/car_model.h"
#include "render/renderer.h"
#include "ui/hud.h"
#include "ui/imgui_layer.h"

namespace redline {
namespace {

using Clock = std::chrono::steady_clock;
using net::WindowLink;

// The car's rotation applied to `v` (unit quaternion x, y, z, w).
Vec3 rotate(const std::array<double, 4>& q, const Vec3& v) {
  const double x = q[0], y = q[1], z = q[2], w = q[3];
  // v' = v + 2w (u × v) + 2 u × (u × v), u the vector part.
  const Vec3 t{2 * (y * v.z - z * v.y), 2 * (z * v.x - x * v.z), 2 * (x * v.y - y * v.x)};
  return {v.x + w * t.x + (y * t.z - z * t.y), v.y + w * t.y + (z * t.x - x * t.z), v.z + w * t.z + (x * t.y - y * t.x)};
}
std::array<double, 4> conjugate(const std::array<double, 4>& q) { return {-q[0], -q[1], -q[2], q[3]}; }

// A snapshot has no wheels: another car's are put where ours sit on our car, in its own frame.
void fitWheels(const VehicleState& own, VehicleState& other) {
  const std::array<double, 4> inverse = conjugate(own.orientation);
  for (std::size_t i = 0; i < 4; ++i) {
    const WheelState& w = own.wheels[i];
    const Vec3 d{w.visual_centre.x - own.position.x, w.visual_centre.y - own.position.y, w.visual_centre.z - own.position.z};
    const Vec3 local = rotate(inverse, d);
    const Vec3 world = rotate(other.orientation, local);
    other.wheels[i] = w;
    other.wheels[i].visual_centre = {other.position.x + world.x, other.position.y + world.y, other.position.z + world.z};
    other.wheels[i].steer_rad = 0;
  }
}

// The server's track and car as the menu names them ("Figure Eight", the car file's name), read
// once a Welcome names them: the lobby showed the ids ("figure_eight, car audi_r8").
struct LobbyLabels {
  std::string track_id, car_id, track, car;
  void update(const net::Welcome& w) {
    if (w.track == track_id && w.car == car_id) return;
    track_id = w.track;
    car_id = w.car;
    track = trackMenuLabel(w.track);
    car = carMenuLabel(w.car);
  }
};

void lobbyPanel(const net::NetWindowView& link, const std::string& connect, bool autopilot, bool& want_ready,
                LobbyLabels& labels) {
  const ImVec2 screen = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos({screen.x / 2, screen.y / 2}, ImGuiCond_Always, {0.5f, 0.5f});
  ImGui::SetNextWindowSize({460, 0}, ImGuiCond_Always);
  ImGui::Begin("LAN race", nullptr, ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoMove);
  ImGui::Text("Server %s", connect.c_str());
  if (link.phase == WindowLink::Phase::Connecting) {
    ImGui::TextUnformatted("Connecting...");
  } else if (const auto& w = link.welcome) {
    labels.update(*w);
    ImGui::Text("%s, %d lap%s", labels.track.c_str(), w->laps, w->laps == 1 ? "" : "s");
    ImGui::Text("Car: %s", labels.car.c_str());
    ImGui::Separator();
    if (const auto& lobby = link.lobby) {
      if (ImGui::BeginTable("drivers", 3, ImGuiTableFlags_RowBg)) {
        ImGui::TableSetupColumn("Slot");
        ImGui::TableSetupColumn("Driver");
        ImGui::TableSetupColumn("Ready");
        ImGui::TableHeadersRow();
        for (const net::LobbyEntry& e : lobby->entries) {
          ImGui::TableNextRow();
          ImGui::TableNextColumn();
          ImGui::Text("%d%s", e.slot + 1, e.slot == w->slot ? " (you)" : "");
          ImGui::TableNextColumn();
          ImGui::Text("%s%s", e.name.c_str(), e.bot ? " [bot]" : "");
          ImGui::TableNextColumn();
          ImGui::TextUnformatted(e.ready ? "ready" : "-");
        }
        ImGui::EndTable();
      }
      ImGui::Text("+ %d AI car%s", lobby->opponents, lobby->opponents == 1 ? "" : "s");
      if (lobby->start_in_s != net::Lobby::kNoCountdown) ImGui::Text("Starts in %d s, whoever is ready", lobby->start_in_s);
    }
    ImGui::Separator();
    if (!autopilot && ImGui::Button(want_ready ? "Not ready (Enter)" : "Ready (Enter)", {200, 0})) want_ready = !want_ready;
    ImGui::SameLine();
    ImGui::TextUnformatted(link.ready ? "You are ready" : "Press Enter when you are ready");
  }
  ImGui::TextUnformatted("Esc: leave");
  ImGui::End();
}

void resultsPanel(const RaceClassification& race) {
  const ImVec2 screen = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos({screen.x / 2, screen.y / 2}, ImGuiCond_Always, {0.5f, 0.5f});
  ImGui::Begin("Results (the server's)", nullptr, ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoCollapse);
  if (ImGui::BeginTable("results", 5, ImGuiTableFlags_RowBg)) {
    for (const char* h : {"Pos", "Driver", "Laps", "Time", "Best lap"}) ImGui::TableSetupColumn(h);
    ImGui::TableHeadersRow();
    for (const ClassifiedCar& c : race.cars) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::Text("%d", c.position);
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(c.name.c_str());
      ImGui::TableNextColumn();
      ImGui::Text("%d", c.laps);
      ImGui::TableNextColumn();
      if (c.status == CarRaceStatus::Retired) {
        ImGui::TextUnformatted("DNF");
      } else if (c.time_s) {
        ImGui::Text("%.3f s", *c.time_s);
      }
      ImGui::TableNextColumn();
      if (c.best_lap_s) ImGui::Text("%.3f s", *c.best_lap_s);
    }
    ImGui::EndTable();
  }
  ImGui::TextUnformatted(race.finished ? "Final. Esc: leave" : "Provisional. Esc: leave");
  ImGui::End();
}

void pingPanel(double ping_ms, double error_m) {
  const ImVec2 screen = ImGui::GetIO().DisplaySize;
  ImDrawList* dl = ImGui::GetForegroundDrawList();
  char text[96];
  std::snprintf(text, sizeof text, "Ping %.0f ms   prediction off by %.2f m", ping_ms, error_m);
  const ImVec2 size = ImGui::CalcTextSize(text);
  const ImVec2 at{screen.x - size.x - 16, 40};
  dl->AddRectFilled({at.x - 6, at.y - 3}, {at.x + size.x + 6, at.y + size.y + 3}, IM_COL32(0, 0, 0, 140), 4);
  dl->AddText(at, ping_ms < 100 ? IM_COL32(140, 255, 140, 255) : IM_COL32(255, 200, 90, 255), text);
}

}  // namespace

std::optional<int> runNetWindow(const NetWindowOptions& net, const GameWindowOptions& game, const CommonOptions& options,
                                std::string& why_no_window) {
  Result<WindowLink> connected = WindowLink::connect(net.connect, net.name, game.autopilot);
  if (!connected) {
    std::cerr << "redline: " << connected.error().message() << '\n';
    return kExitBadInput;
  }
  installStopSignals();  // Before GameIo and the window start SDL's subsystems.
  GameIo io({game.fullscreen, game.fps_cap, game.fps_cap_given});
  const GlWindowSettings ws{io.display().width_px, io.display().height_px, false, io.display().fullscreen, io.display().vsync};
  const std::unique_ptr<GlWindow> window = GlWindow::open(ws, why_no_window);
  if (!window) return std::nullopt;
  io.start(*window);
  ImGuiLayer imgui(window->window(), window->context());
  CameraMode camera = parseCameraMode(game.camera).value_or(CameraMode::Chase);

  // From here the link is the network thread's (net_window_thread.h): it services ENet, runs
  // the ticks and the prediction; this loop posts the controls and draws a copy of its view.
  net::NetWindowThread::Options thread_options;
  thread_options.autopilot = game.autopilot;
  net::NetWindowThread link(std::move(connected.value()), thread_options);

  // What the Welcome names, loaded here: the same track and car the server races.
  std::optional<Track> track;
  std::optional<CarSettings> car;
  std::optional<TriangleMesh> body;
  std::unique_ptr<Renderer> renderer;
  std::unique_ptr<Minimap> minimap;
  RenderSettings settings;
  std::vector<FieldCar> others;
  net::NetWindowView view;
  double fps = 0, results_at_s = -1, last_error_m = 0;
  long frames = 0;
  std::uint32_t last_tick_heard = 0;
  bool quit = false, want_ready = false;
  LobbyLabels lobby_labels;
  int exit_code = kExitOk;
  std::string failure;
  auto last = Clock::now();

  while (!quit) {
    if (stopSignal() != 0) {
      // kill / Ctrl+C (stop_signal.h): out of the race as Esc leaves it, the server told.
      std::cerr << "redline: " << stopSignalName(stopSignal()) << ": stopping\n";
      break;
    }
    view = link.view(link.nowS());
    SDL_Event e;
    while (SDL_PollEvent(&e)) {
      if (io.handleEvent(e) || imgui.handle(e)) continue;
      if (e.type == SDL_QUIT) quit = true;
      if (e.type != SDL_KEYDOWN || e.key.repeat) continue;
      if (e.key.keysym.scancode == SDL_SCANCODE_ESCAPE) quit = true;
      // Enter, not a driving key: R is reverse, and a gear asked for in the lobby would be
      // taken at the race's first tick.
      const bool enter = e.key.keysym.scancode == SDL_SCANCODE_RETURN || e.key.keysym.scancode == SDL_SCANCODE_KP_ENTER;
      if (enter && view.phase == WindowLink::Phase::Lobby) want_ready = !want_ready;
    }
    const auto frame_now = Clock::now();
    const double frame_s = std::chrono::duration<double>(frame_now - last).count();
    last = frame_now;
    if (frame_s > 0) fps = fps == 0 ? 1.0 / frame_s : 0.9 * fps + 0.1 / frame_s;
    const MappedInput actions = io.frame(frame_s);
    if (actions.camera) camera = nextCameraMode(camera);

    if (view.phase == WindowLink::Phase::Failed) {
      failure = view.failure;
      exit_code = kExitRuntime;
      break;
    }
    if (view.welcome && !track) {
      CommonOptions o;
      o.car = view.welcome->car;
      Result<CarSettings> c = loadSelectedCar(o);
      Result<Track> t = loadSelectedTrack(view.welcome->track);
      if (!c || !t) {
        failure = "the server's " + std::string(!c ? "car '" + o.car : "track '" + view.welcome->track) +
                  "', which this machine does not have";
        exit_code = kExitRuntime;
        break;
      }
      car = c.value();
      track = std::move(t.value());
      // The thread's own copies: it steps Bullet on them while the renderer reads these.
      link.prepare(*track, *car);
      if (!car->visual.path.empty()) {
        if (Result<TriangleMesh> model = loadCarModel(car->visual)) body = std::move(model.value());
      }
      renderer = std::make_unique<Renderer>(*track, *car, body ? &*body : nullptr);
      settings = renderSettingsFor(resolveQualityFor(
          game.quality.empty() ? io.quality() : parseQualityPreset(game.quality).value_or(QualityPreset::Auto),
          renderer->softwareRasteriser()));
      minimap = std::make_unique<Minimap>(track->centerline);
    }
    const bool started = view.placed && renderer;
    if (!started) link.wantReady(want_ready);
    // The controls for the thread's next ticks. A gear asked for in the lobby is not kept for
    // the race's first tick.
    DriverInput in = io.tickInput();
    if (!started) in.gear = GearRequest::None;
    link.post(in);
    // The car after the thread's latest tick: sound and feedback, the keys' speed-sensitive
    // lock and brake-to-reverse (over the frame's time: their rules are in seconds).
    if (started && view.drawn.tick != last_tick_heard) {
      io.afterTick(view.drawn.previous, view.drawn.state, false, frame_s);
      last_tick_heard = view.drawn.tick;
    }
    const double now = link.nowS();
    if (view.phase == WindowLink::Phase::Results && results_at_s < 0) results_at_s = now;
    if (game.autopilot && results_at_s >= 0 && now - results_at_s > kAutopilotResultsS) quit = true;
    // Sound and feedback; in the lobby none, and no gear request kept for the first tick.
    io.output(started ? view.drawn.state : VehicleState{}, started && view.phase == WindowLink::Phase::Racing);

    int width = 0, height = 0;
    window->size(width, height);
    HudData hud;
    const std::size_t slot = view.start ? static_cast<std::size_t>(view.start->your_slot) : 0;
    if (started) {
      const VehicleState shown = view.drawn.at(view.alpha);
      others.clear();
      for (std::size_t i = 0; i < view.cars.size(); ++i) {
        if (i == slot) continue;
        FieldCar f{view.cars[i], opponentPaint(static_cast<int>(i))};
        fitWheels(shown, f.state);
        others.push_back(f);
      }
      renderer->draw(shown, camera, settings, width, height, {}, others);
      hud.speed_kmh = std::abs(shown.forward_speed_mps) * 3.6;
      hud.rpm = shown.engine_rpm;
      hud.redline_rpm = car->engine.limiter_rpm;
      hud.gear = shown.gear;
      hud.fps = fps;
      hud.lap_length_m = track->centerline.length();
      if (view.latest && slot < view.latest->cars.size()) {
        const net::Snapshot& latest = *view.latest;
        const net::CarSnapshot& mine = latest.cars[slot];
        hud.lap = std::min<int>(mine.laps + 1, view.welcome->laps);
        hud.lap_distance_m = mine.lap_distance_m;
        if (view.lap_started_tick >= 0) hud.lap_time_s = std::max(0.0, view.drawn_tick - view.lap_started_tick) / view.welcome->tick_hz;
        HudRace r;
        r.position = mine.position;
        r.cars = static_cast<int>(latest.cars.size());
        r.laps = view.welcome->laps;
        if (latest.phase == RacePhase::Lights) r.lights_lit = latest.lights_lit;
        r.chequered = latest.phase == RacePhase::Chequered || latest.phase == RacePhase::CoolDown || latest.phase == RacePhase::Done;
        r.finished = mine.status == CarRaceStatus::Finished;
        hud.race = r;
        hud.minimap = minimap.get();
        for (std::size_t i = 0; i < view.cars.size(); ++i) {
          const Vec3& p = i == slot ? shown.position : view.cars[i].position;
          hud.map_cars.push_back({static_cast<float>(p.x), static_cast<float>(p.y),
                                  i == slot ? std::array<float, 3>{0.72f, 0.05f, 0.04f} : opponentPaint(static_cast<int>(i)), i == slot});
        }
      }
      io.decorateHud(hud);
      last_error_m = view.prediction.compared > 0 ? view.prediction.sum_error_m / static_cast<double>(view.prediction.compared) : 0;
    } else {
      glViewport(0, 0, width, height);
      glClearColor(0.08f, 0.09f, 0.11f, 1);
      glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    }
    imgui.beginFrame();
    if (started) {
      if (view.results) clearHudMiddle(hud);
      drawHud(hud);
      pingPanel(view.ping_ms, last_error_m);
    }
    if (!started) lobbyPanel(view, net.connect, game.autopilot, want_ready, lobby_labels);
    if (view.results) resultsPanel(*view.results);
    imgui.endFrame();
    if (!started) link.wantReady(want_ready);  // The button, pressed in this frame's panel.
    SDL_GL_SwapWindow(window->window());
    // The lobby draws almost nothing: without a vsync to wait on, it would spin a core.
    if (!started) SDL_Delay(10);
    if (++frames >= game.max_frames && game.max_frames > 0) quit = true;
    if (game.fps_cap > 0 && !ws.vsync) {
      std::this_thread::sleep_until(frame_now + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / game.fps_cap)));
    }
  }
  link.stop();  // Leaves the server; the thread's last word.
  view = link.view(link.nowS());
  if (!failure.empty()) {
    std::cerr << "redline: --connect " << net.connect << ": " << failure << '\n';
    return exit_code;
  }
  const bool stopped = stopSignal() != 0;
  if (!view.results && !stopped) {
    std::cerr << "redline: --connect " << net.connect << ": left before the results\n";
    return kExitRuntime;
  }
  if (options.json) {
    Json j;
    j["connect"] = net.connect;
    j["name"] = net.name;
    j["grid"] = view.start ? view.start->your_slot : 0;
    j["track"] = track ? track->name : "";
    j["ping_ms"] = view.median_ping_ms;
    j["frames"] = frames;
    if (view.prepared) {
      const net::PredictionStats& s = view.prediction;
      j["prediction"] = {{"ticks", view.drawn.tick},
                         {"compared", s.compared},
                         {"corrections", s.corrections},
                         {"resimulated_ticks", s.resimulated_ticks},
                         {"missed", s.missed},
                         {"mean_error_m", s.compared > 0 ? s.sum_error_m / static_cast<double>(s.compared) : 0.0},
                         {"max_error_m", s.max_error_m}};
    }
    const net::NetThreadStats& t = view.thread;
    j["thread"] = {{"ticks_run", t.ticks_run},     {"ticks_skipped", t.ticks_skipped}, {"input_messages", t.input_messages},
                   {"late_ticks", t.late_ticks},   {"max_late_ms", t.max_late_s * 1000}, {"wakes", t.wakes},
                   {"server_held_ticks", t.server_held_ticks}, {"server_dropped_ticks", t.server_dropped_ticks},
                   {"near_snapshots", t.near_snapshots}, {"near_corrections", t.near_corrections},
                   {"rejoins", t.rejoins}, {"put_back_in_neutral", t.put_back_in_neutral}};
    if (stopped) j["stopped_by"] = stopSignalName(stopSignal());
    if (view.results) j["race"] = raceClassificationJson(*view.results);
    std::cout << jsonLine(j) << '\n';
  } else if (view.results) {
    std::cout << "play --connect " << net.connect << " (car " << (view.start ? view.start->your_slot + 1 : 0) << ", ping "
              << view.median_ping_ms << " ms)\n"
              << raceResultsText(*view.results);
  }
  return kExitOk;
}

}  // namespace redline
