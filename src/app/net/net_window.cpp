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
#include "app/game/opponents.h"
#include "app/game/window_loop_timing.h"
#include "app/io/game_io.h"
#include "app/net/message_codec.h"
#include "app/net/own_car_prediction.h"
#include "app/net/race_car.h"
#include "app/net/remote_cars.h"
#include "app/net/window_link.h"
#include "assets/car_model.h"
#include "render/renderer.h"
#include "sim/ai/ai_driver.h"
#include "sim/ai/car_limits.h"
#include "sim/ai/difficulty.h"
#include "sim/ai/racing_line.h"
#include "sim/ai/speed_profile.h"
#include "sim/track/track_progress.h"
#include "ui/hud.h"
#include "ui/imgui_layer.h"

namespace redline {
namespace {

using Clock = std::chrono::steady_clock;
using net::WindowLink;
constexpr double kPingEveryS = 0.5;
// Other cars are drawn this far behind the newest snapshot: two of the server's intervals
// (8 ticks at 240 Hz each), so one lost snapshot still leaves one either side (s).
constexpr double kInterpolationDelayS = 2.0 * 8 / 240;
// A stall (a dragged window) catches up at most this much at once (s): the server's own rule
// (race_server.cpp) is 0.25 s, past which it too starts again from now.
constexpr double kMaxCatchUpS = 0.25;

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

// The autopilot: the field's AI (race_field.cpp) for the sim model, driving the predicted car.
struct Autopilot {
  AiDriverSettings ai = aiSettingsFor(Difficulty::Pro);
  RacingLine line;
  std::unique_ptr<AiDriver> driver;
  std::unique_ptr<TrackProgress> progress;
  std::vector<TrafficCar> traffic;
};

void lobbyPanel(const WindowLink& link, const std::string& connect, bool autopilot, bool& want_ready) {
  const ImVec2 screen = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos({screen.x / 2, screen.y / 2}, ImGuiCond_Always, {0.5f, 0.5f});
  ImGui::SetNextWindowSize({460, 0}, ImGuiCond_Always);
  ImGui::Begin("LAN race", nullptr, ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoMove);
  ImGui::Text("Server %s", connect.c_str());
  if (link.phase() == WindowLink::Phase::Connecting) {
    ImGui::TextUnformatted("Connecting...");
  } else if (const auto& w = link.welcome()) {
    ImGui::Text("%s, %d lap%s, car %s", w->track.c_str(), w->laps, w->laps == 1 ? "" : "s", w->car.c_str());
    ImGui::Separator();
    if (const auto& lobby = link.lobby()) {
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
    if (!autopilot && ImGui::Button(link.ready() ? "Not ready (Enter)" : "Ready (Enter)", {200, 0})) want_ready = !link.ready();
    ImGui::SameLine();
    ImGui::TextUnformatted(link.ready() ? "You are ready" : "Press Enter when you are ready");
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
  WindowLink link = std::move(connected.value());
  GameIo io({game.fullscreen, game.fps_cap, game.fps_cap_given});
  const GlWindowSettings ws{io.display().width_px, io.display().height_px, false, io.display().fullscreen, io.display().vsync};
  const std::unique_ptr<GlWindow> window = GlWindow::open(ws, why_no_window);
  if (!window) return std::nullopt;
  io.start(*window);
  ImGuiLayer imgui(window->window(), window->context());
  CameraMode camera = parseCameraMode(game.camera).value_or(CameraMode::Chase);

  const Clock::time_point t0 = Clock::now();
  auto nowS = [t0] { return std::chrono::duration<double>(Clock::now() - t0).count(); };
  // What the Welcome names, loaded here: the same track and car the server races.
  std::optional<Track> track;
  std::optional<CarSettings> car;
  std::optional<TriangleMesh> body;
  std::unique_ptr<Renderer> renderer;
  std::unique_ptr<Minimap> minimap;
  RenderSettings settings;
  std::unique_ptr<net::OwnCarPrediction> own;
  std::unique_ptr<net::RemoteCars> remote;
  std::unique_ptr<Autopilot> pilot;
  std::optional<net::Snapshot> latest;
  std::vector<FieldCar> others;
  std::uint32_t tick = 0;
  double lap_started_tick = -1;  // Server tick the lap began (-1 before lights out, -2 after the flag).
  std::uint16_t laps_seen = 0;
  double next_ping_s = 0, fps = 0, results_at_s = -1, last_error_m = 0;
  long frames = 0;
  bool quit = false, said_ready = false, placed = false;
  int exit_code = kExitOk;
  std::string failure;
  auto last = Clock::now();

  while (!quit) {
    bool want_ready = link.ready();
    SDL_Event e;
    while (SDL_PollEvent(&e)) {
      if (io.handleEvent(e) || imgui.handle(e)) continue;
      if (e.type == SDL_QUIT) quit = true;
      if (e.type != SDL_KEYDOWN || e.key.repeat) continue;
      if (e.key.keysym.scancode == SDL_SCANCODE_ESCAPE) quit = true;
      // Enter, not a driving key: R is reverse, and a gear asked for in the lobby would be
      // taken at the race's first tick.
      const bool enter = e.key.keysym.scancode == SDL_SCANCODE_RETURN || e.key.keysym.scancode == SDL_SCANCODE_KP_ENTER;
      if (enter && link.phase() == WindowLink::Phase::Lobby) want_ready = !link.ready();
    }
    const auto frame_now = Clock::now();
    const double frame_s = std::chrono::duration<double>(frame_now - last).count();
    last = frame_now;
    if (frame_s > 0) fps = fps == 0 ? 1.0 / frame_s : 0.9 * fps + 0.1 / frame_s;
    const MappedInput actions = io.frame(frame_s);
    if (actions.camera) camera = nextCameraMode(camera);

    double now = nowS();
    link.pump(now);
    if (link.phase() == WindowLink::Phase::Failed) {
      failure = link.failure();
      exit_code = kExitRuntime;
      break;
    }
    if (link.welcome() && !track) {
      CommonOptions o;
      o.car = link.welcome()->car;
      Result<CarSettings> c = loadSelectedCar(o);
      Result<Track> t = loadSelectedTrack(link.welcome()->track);
      if (!c || !t) {
        failure = "the server's " + std::string(!c ? "car '" + o.car : "track '" + link.welcome()->track) +
                  "', which this machine does not have";
        exit_code = kExitRuntime;
        break;
      }
      car = c.value();
      track = std::move(t.value());
      if (!car->visual.path.empty()) {
        if (Result<TriangleMesh> model = loadCarModel(car->visual)) body = std::move(model.value());
      }
      renderer = std::make_unique<Renderer>(*track, *car, body ? &*body : nullptr);
      settings = renderSettingsFor(resolveQualityFor(
          game.quality.empty() ? io.quality() : parseQualityPreset(game.quality).value_or(QualityPreset::Auto),
          renderer->softwareRasteriser()));
      minimap = std::make_unique<Minimap>(track->centerline);
    }
    // The predicted car and the autopilot's line made in the lobby, before saying ready (the
    // line's relaxation takes seconds): at the start the car only moves to its grid slot.
    if (track && !own) {
      const AiDriverSettings ai = aiSettingsFor(Difficulty::Pro);
      own = std::make_unique<net::OwnCarPrediction>(*track, net::raceCarFor(*car, !game.autopilot, ai),
                                                    track->gridPose(link.welcome()->slot), link.welcome()->tick_hz);
      remote = std::make_unique<net::RemoteCars>(1.0 / link.welcome()->tick_hz, kInterpolationDelayS);
      if (game.autopilot) {
        pilot = std::make_unique<Autopilot>();
        const Centerline& c = track->centerline;
        pilot->line = pilot->ai.minimum_curvature_line ? computeRacingLine(c, pilot->ai.edge_margin_m)
                                                       : shortestPathLine(c, pilot->ai.edge_margin_m);
        fillSpeedProfile(pilot->line, carLimits(*car, VehicleModel::Sim, pilot->ai.grip_margin));
        pilot->driver = std::make_unique<AiDriver>(c, pilot->line, *car, pilot->ai);
      }
    }
    if (link.start() && !placed && own) {
      // The grid's slot, the lobby's order: another where a client before us left the lobby.
      if (link.start()->your_slot != link.welcome()->slot) own->placeAt(track->gridPose(link.start()->your_slot));
      placed = true;
    }
    if (link.phase() == WindowLink::Phase::Lobby && own) {
      if (game.autopilot && !said_ready) want_ready = true;
      if (want_ready != link.ready() || (want_ready && !said_ready)) {
        link.setReady(want_ready);
        said_ready = said_ready || want_ready;
      }
    }
    const auto slot = link.start() ? static_cast<std::size_t>(link.start()->your_slot) : 0;
    const bool started = placed;
    if (started) {
      for (auto& [snap, at] : link.takeSnapshots()) {
        remote->add(snap, at);
        if (snap.input_ack > 0 && slot < snap.cars.size()) own->reconcile(snap.input_ack, snap.cars[slot]);
        // The lap clock: from lights out, then from each crossing the snapshots show (in the
        // server's ticks, which a snapshot carries).
        if (slot < snap.cars.size()) {
          const bool racing_now = snap.phase != RacePhase::Grid && snap.phase != RacePhase::Lights;
          if (racing_now && lap_started_tick < 0) lap_started_tick = snap.tick;
          if (snap.cars[slot].laps != laps_seen) {
            laps_seen = snap.cars[slot].laps;
            if (snap.cars[slot].status == CarRaceStatus::Running) lap_started_tick = snap.tick;
          }
          if (snap.cars[slot].status != CarRaceStatus::Running) lap_started_tick = -2;  // Flag taken: the clock stops.
        }
        latest = snap;
        if (pilot && pilot->progress) {
          pilot->traffic.clear();
          for (std::size_t j = 0; j < snap.cars.size(); ++j) {
            if (j == slot) continue;
            const net::CarSnapshot& c = snap.cars[j];
            const Vec3 p{c.x_m, c.y_m, c.z_m};
            pilot->traffic.push_back({c.lap_distance_m, track->centerline.lateralOffset(track->centerline.nearest(p), p),
                                      c.forward_speed_mps});
          }
        }
      }
      // Our ticks at the sim's rate from the start's arrival, as the headless client keeps them.
      const double dt = 1.0 / link.welcome()->tick_hz;
      const double due_ticks = (now - link.startedAtS()) / dt;
      if (due_ticks - tick > kMaxCatchUpS / dt) tick = static_cast<std::uint32_t>(due_ticks - kMaxCatchUpS / dt);
      const bool racing = link.phase() == WindowLink::Phase::Racing;
      while (racing && static_cast<double>(tick + 1) <= due_ticks) {
        ++tick;
        DriverInput in = io.tickInput();
        const bool on_grid = !latest || latest->phase == RacePhase::Grid || latest->phase == RacePhase::Lights;
        if (pilot) {
          in = RaceControl::holdOnGrid();
          if (!on_grid) {
            const VehicleState& s = own->state();
            if (!pilot->progress) pilot->progress = std::make_unique<TrackProgress>(track->centerline, ProgressSettings{}, s.position, 0.0);
            pilot->progress->update(s.position, s.velocity, static_cast<double>(tick) * dt, dt);
            in = pilot->driver->drive(s, pilot->progress->index(), pilot->progress->lapDistanceM(), pilot->traffic, dt);
          }
        }
        in = net::asSent(in);  // Predicted from what the server will decode, to its rounding.
        link.sendInput(tick, in);
        own->step(tick, in);
        io.afterTick(own->previous(), own->state(), false, dt);
      }
      if (now >= next_ping_s) {
        link.ping(now);
        next_ping_s = now + kPingEveryS;
      }
      link.pump(now);  // Flushes what this frame sent.
    }
    if (link.phase() == WindowLink::Phase::Results && results_at_s < 0) results_at_s = now;
    if (game.autopilot && results_at_s >= 0 && now - results_at_s > kAutopilotResultsS) quit = true;
    // Sound and feedback; in the lobby none, and no gear request kept for the first tick.
    io.output(started ? own->state() : VehicleState{}, started && link.phase() == WindowLink::Phase::Racing);

    int width = 0, height = 0;
    window->size(width, height);
    HudData hud;
    if (renderer && started) {
      const double dt = 1.0 / link.welcome()->tick_hz;
      const double alpha = std::clamp((now - link.startedAtS()) / dt - static_cast<double>(tick), 0.0, 1.0);
      const VehicleState shown = own->drawn(alpha);
      others.clear();
      const std::vector<VehicleState> cars = remote->at(now);
      for (std::size_t i = 0; i < cars.size(); ++i) {
        if (i == slot) continue;
        FieldCar f{cars[i], opponentPaint(static_cast<int>(i))};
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
      if (latest && slot < latest->cars.size()) {
        const net::CarSnapshot& mine = latest->cars[slot];
        hud.lap = std::min<int>(mine.laps + 1, link.welcome()->laps);
        hud.lap_distance_m = mine.lap_distance_m;
        if (lap_started_tick >= 0) hud.lap_time_s = std::max(0.0, remote->drawnTick(now) - lap_started_tick) / link.welcome()->tick_hz;
        HudRace r;
        r.position = mine.position;
        r.cars = static_cast<int>(latest->cars.size());
        r.laps = link.welcome()->laps;
        if (latest->phase == RacePhase::Lights) r.lights_lit = latest->lights_lit;
        r.chequered = latest->phase == RacePhase::Chequered || latest->phase == RacePhase::CoolDown || latest->phase == RacePhase::Done;
        r.finished = mine.status == CarRaceStatus::Finished;
        hud.race = r;
        hud.minimap = minimap.get();
        for (std::size_t i = 0; i < cars.size(); ++i) {
          const Vec3& p = i == slot ? shown.position : cars[i].position;
          hud.map_cars.push_back({static_cast<float>(p.x), static_cast<float>(p.y),
                                  i == slot ? std::array<float, 3>{0.72f, 0.05f, 0.04f} : opponentPaint(static_cast<int>(i)), i == slot});
        }
      }
      io.decorateHud(hud);
      last_error_m = own->stats().compared > 0 ? own->stats().sum_error_m / static_cast<double>(own->stats().compared) : 0;
    } else {
      glViewport(0, 0, width, height);
      glClearColor(0.08f, 0.09f, 0.11f, 1);
      glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    }
    imgui.beginFrame();
    if (renderer && started) {
      if (link.results()) clearHudMiddle(hud);
      drawHud(hud);
      pingPanel(link.pingMs(), last_error_m);
    }
    if (!started) lobbyPanel(link, net.connect, game.autopilot, want_ready);
    if (const auto& r = link.results()) resultsPanel(*r);
    imgui.endFrame();
    if (!started && own && want_ready != link.ready() && link.phase() == WindowLink::Phase::Lobby) link.setReady(want_ready);
    SDL_GL_SwapWindow(window->window());
    // The lobby draws almost nothing: without a vsync to wait on, it would spin a core.
    if (!started) SDL_Delay(10);
    if (++frames >= game.max_frames && game.max_frames > 0) quit = true;
    if (game.fps_cap > 0 && !ws.vsync) {
      std::this_thread::sleep_until(frame_now + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / game.fps_cap)));
    }
  }
  link.leave();
  if (!failure.empty()) {
    std::cerr << "redline: --connect " << net.connect << ": " << failure << '\n';
    return exit_code;
  }
  if (!link.results()) {
    std::cerr << "redline: --connect " << net.connect << ": left before the results\n";
    return kExitRuntime;
  }
  const RaceClassification& race = *link.results();
  if (options.json) {
    Json j;
    j["connect"] = net.connect;
    j["name"] = net.name;
    j["grid"] = link.start() ? link.start()->your_slot : 0;
    j["track"] = track ? track->name : "";
    j["ping_ms"] = link.medianPingMs();
    j["frames"] = frames;
    if (own) {
      const net::PredictionStats& s = own->stats();
      j["prediction"] = {{"ticks", own->tick()},
                         {"compared", s.compared},
                         {"corrections", s.corrections},
                         {"resimulated_ticks", s.resimulated_ticks},
                         {"missed", s.missed},
                         {"mean_error_m", s.compared > 0 ? s.sum_error_m / static_cast<double>(s.compared) : 0.0},
                         {"max_error_m", s.max_error_m}};
    }
    j["race"] = raceClassificationJson(race);
    std::cout << jsonLine(j) << '\n';
  } else {
    std::cout << "play --connect " << net.connect << " (car " << (link.start() ? link.start()->your_slot + 1 : 0) << ", ping "
              << link.medianPingMs() << " ms)\n"
              << raceResultsText(race);
  }
  return kExitOk;
}

}  // namespace redline
