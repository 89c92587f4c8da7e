#include "app/game/split_window.h"

#include <imgui.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <memory>
#include <sstream>
#include <thread>

#include "app/cli/car_selection.h"
#include "app/game/field_view.h"
#include "app/game/game_competition.h"
#include "app/game/game_session.h"
#include "app/game/gl_window.h"
#include "app/game/opponents.h"
#include "app/game/process_clock.h"
#include "app/game/race_view.h"
#include "app/game/render_scale_choice.h"
#include "app/game/split_layout.h"
#include "app/game/stop_signal.h"
#include "app/game/window_loop_timing.h"
#include "app/io/game_io.h"
#include "input/sdl/sdl_controllers.h"
#include "input/sdl/sdl_joysticks.h"
#include "input/split_controls.h"
#include "render/interpolate.h"
#include "render/renderer.h"
#include "render/time_of_day.h"
#include "ui/hud.h"
#include "ui/imgui_layer.h"
#include "ui/menu_button.h"
#include "ui/pause_banner.h"

namespace redline {

namespace {

using Clock = std::chrono::steady_clock;
// Cars in a field at most (RaceField's, the LAN race's): the players and the AI together.
constexpr int kMaxCars = kMaxOpponents + 1;

enum class PauseChoice { None, Resume, Quit };

PauseChoice pauseMenu() {
  PauseChoice choice = PauseChoice::None;
  const ImVec2 screen = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos({screen.x / 2, screen.y / 2}, ImGuiCond_Always, {0.5f, 0.5f});
  ImGui::Begin("Paused", nullptr, ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoCollapse);
  if (ImGui::IsWindowAppearing()) {
    ImGui::SetWindowFocus();
    ImGui::SetKeyboardFocusHere();
  }
  if (menuButton("Resume (Esc)", {200, 0})) choice = PauseChoice::Resume;
  if (menuButton("Quit (results)", {200, 0})) choice = PauseChoice::Quit;
  ImGui::End();
  return choice;
}

// The race's standings in the quadrant no one drives in (3 players): everyone's place, the
// people at the wheel in white, the AI in grey.
void drawStandings(const GameSession& session, const ViewportPx& v) {
  const RaceControl* rc = session.race();
  if (rc == nullptr) return;
  ImDrawList* dl = ImGui::GetForegroundDrawList();
  const auto x = static_cast<float>(v.x), y = static_cast<float>(v.y);
  dl->AddRectFilled({x, y}, {x + static_cast<float>(v.w), y + static_cast<float>(v.h)}, IM_COL32(12, 14, 18, 255));
  float line = y + 16;
  dl->AddText({x + 20, line}, IM_COL32(255, 255, 255, 255), "STANDINGS");
  line += 24;
  const std::vector<int>& order = rc->order();
  for (std::size_t p = 0; p < order.size() && line < y + static_cast<float>(v.h) - 20; ++p) {
    const auto car = static_cast<std::size_t>(order[p]);
    bool person = false;
    for (std::size_t k = 0; k < session.seats(); ++k) person = person || session.seatCar(k) == car;
    char buf[96];
    std::snprintf(buf, sizeof buf, "P%zu  %s", p + 1, session.carName(car).c_str());
    dl->AddText({x + 20, line}, person ? IM_COL32(255, 255, 255, 255) : IM_COL32(160, 160, 165, 255), buf);
    line += 18;
  }
}

// Player k has something to drive with: a keyboard half (players 1 and 2) or their own device.
bool hasControls(int k, const RawInputs& raw) { return k < 2 || static_cast<std::size_t>(k) < raw.devices.size(); }

}  // namespace

std::vector<std::string> splitPlayerNames(int players, const std::string& first, const std::string& given,
                                          const std::string& settings_name) {
  std::vector<std::string> listed;
  std::stringstream in(given);
  for (std::string item; std::getline(in, item, ',');) listed.push_back(item);
  std::vector<std::string> out;
  for (int k = 0; k < players; ++k) {
    const auto i = static_cast<std::size_t>(k);
    if (i < listed.size() && !listed[i].empty()) {
      out.push_back(listed[i]);
    } else if (k == 0 && !first.empty()) {
      out.push_back(first);
    } else if (k == 0 && !settings_name.empty()) {
      out.push_back(settings_name);
    } else {
      out.push_back("Player " + std::to_string(k + 1));
    }
  }
  return out;
}

std::optional<int> runSplitWindow(const GameWindowOptions& game, const CommonOptions& options,
                                  const std::vector<std::string>& names, std::string& why_no_window) {
  const auto started = processStart();
  const int players = std::clamp(static_cast<int>(names.size()), 1, kMaxSplitPlayers);
  Result<SessionSelection> loaded = loadSessionSelection(options);
  if (!loaded) {
    std::cerr << "redline: " << loaded.error().message() << '\n';
    return kExitBadInput;
  }
  SessionSelection selection = std::move(loaded.value());
  // One competition per player: each one's laps go into the records under their own name. Only
  // player 1's --name is remembered as the machine's driver, and only player 1's --record and
  // --server apply (the replay holds every car anyway).
  std::vector<GameCompetition> competitions;
  for (int k = 0; k < players; ++k) {
    CompetitionOptions c = game.competition;
    c.name = names[static_cast<std::size_t>(k)];
    c.ask_name = false;
    c.remember_name = k == 0 && !game.competition.name.empty() && c.name == game.competition.name;
    if (k > 0) c.record.clear(), c.server.clear();
    Result<GameCompetition> opened = GameCompetition::open(c, options, selection.track);
    if (!opened) {
      std::cerr << "redline: " << opened.error().message() << '\n';
      return kExitBadInput;
    }
    competitions.push_back(std::move(opened.value()));
    competitions.back().showGhost(false);
  }

  installStopSignals();  // Before GameIo and the window start SDL's subsystems.
  GameIo io({game.fullscreen, game.fps_cap, game.fps_cap_given});
  const GlWindowSettings ws{io.display().width_px, io.display().height_px, false, io.display().fullscreen, io.display().vsync};
  const std::unique_ptr<GlWindow> window = GlWindow::open(ws, why_no_window);
  if (!window) return std::nullopt;
  io.start(*window);
  // Every device once, handed out by SplitControls (keyboard halves, then one device each).
  SdlControllers pads;
  SdlJoysticks sticks;
  std::vector<std::vector<ControlBindings>> halves = {io.settings().split.player1, io.settings().split.player2};
  SplitControls controls(players, io.settings().controls, halves);
  ImGuiLayer imgui(window->window(), window->context());
  ImGui::GetIO().ConfigFlags |= ImGuiConfigFlags_NavEnableKeyboard | ImGuiConfigFlags_NavEnableGamepad;

  applyAssistPreset(io.assistPreset(), selection.car.sim.assists);
  selection.car.gearbox.shift_map = true;  // As the one-player game: the players' automatics.
  auto renderer = std::make_unique<Renderer>(selection.track, selection.car, selection.body ? &*selection.body : nullptr);
  const QualityPreset quality =
      resolveQualityFor(game.quality.empty() ? io.quality() : parseQualityPreset(game.quality).value_or(QualityPreset::Auto),
                        renderer->softwareRasteriser());
  RenderSettings settings = renderSettingsFor(quality);
  settings.render_scale = chosenRenderScale(game.render_scale, io.settings().display.render_scale, quality);
  // The time of day as the one-player game's: --time-of-day, else the settings'.
  settings.time_of_day = game.time_of_day.empty() ? io.settings().display.time_of_day
                                                  : parseTimeOfDay(game.time_of_day).value_or(TimeOfDay::Noon);
  const Minimap minimap(selection.track.centerline);

  // The field: the players' cars side by side at the back of the grid, the AI ahead of them.
  SessionField field;
  field.player_is_person = !game.autopilot;
  field.opponents = std::clamp(game.race.opponents, 0, kMaxCars - players);
  field.ai = opponentAis(game.race.difficulty, field.opponents);
  field.difficulty = game.race.difficulty;
  field.names = opponentNames(field.opponents);
  field.more_players.assign(names.begin() + 1, names.begin() + players);
  RaceControlSettings rules;
  rules.laps = game.race.laps;
  rules.seed = options.seed;
  rules.cooldown_s = kCoolDownS;
  field.race = rules;
  GameSession session(selection.track, selection.car, selection.model, field, names[0]);
  for (int k = 0; k < players; ++k) {
    session.seat(static_cast<std::size_t>(k));
    competitions[static_cast<std::size_t>(k)].startSession(session, false);
  }
  session.seat(0);

  std::vector<CameraMode> cameras(static_cast<std::size_t>(players), parseCameraMode(game.camera).value_or(CameraMode::Chase));
  std::vector<double> flag_s(static_cast<std::size_t>(players), -1.0);  // Sim time each took the flag.
  std::vector<DriverInput> inputs(static_cast<std::size_t>(players));
  std::vector<const DriverInput*> given(static_cast<std::size_t>(players), nullptr);
  std::vector<FieldCar> others;
  RawInputs raw;
  std::vector<ViewportPx> ports;  // This frame's, player 1's first.
  bool paused = false, quit = false;
  double effects_shown_s = 0;  // The sim time the last frame showed: the effects age by the difference.
  double accumulator = 0, fps = 0, first_frame_ms = 0, frames_s = 0, race_over_at_s = -1;
  long frames = 0;
  auto last = Clock::now();
  auto first_frame = Clock::now();
  std::cerr << "redline: split screen, " << players << " players:";
  for (int k = 0; k < players; ++k) std::cerr << (k ? ", " : " ") << names[static_cast<std::size_t>(k)];
  std::cerr << '\n';

  while (!quit) {
    GameCompetition& first = competitions.front();
    if (stopSignal() != 0) {
      // kill / Ctrl+C (stop_signal.h): every player out of the race as by Quit, no results to wait on.
      for (std::size_t k = 0; k < session.seats(); ++k) {
        session.seat(k);
        session.retirePlayer();
      }
      session.seat(0);
      std::cerr << "redline: " << stopSignalName(stopSignal()) << ": stopping\n";
      break;
    }
    bool escape = false;
    SDL_Event e;
    while (SDL_PollEvent(&e)) {
      pads.handleEvent(e);
      sticks.handleEvent(e);
      if (io.handleEvent(e) || imgui.handle(e)) continue;
      if (e.type == SDL_QUIT) {
        for (std::size_t k = 0; k < session.seats(); ++k) {
          session.seat(k);
          session.retirePlayer();
        }
        session.seat(0);
        quit = first.requestQuit(session);
      }
      if (e.type == SDL_KEYDOWN && !e.key.repeat && e.key.keysym.scancode == SDL_SCANCODE_ESCAPE) escape = true;
    }
    const auto now = Clock::now();
    const double frame_s = std::chrono::duration<double>(now - last).count();
    last = now;
    if (frame_s > 0) fps = fps == 0 ? 1.0 / frame_s : 0.9 * fps + 0.1 / frame_s;
    raw = {};
    SdlControllers::readKeyboard(raw);
    pads.read(raw);
    sticks.read(raw);
    controls.update(raw, frame_s);
    const bool results = first.showingResults();
    bool pause_pressed = escape;
    for (int k = 0; k < players; ++k) pause_pressed = pause_pressed || controls.mapped(k).pause;
    if (!results && pause_pressed) paused = !paused;
    if (!paused && !results) {
      for (int k = 0; k < players; ++k) {
        const MappedInput& m = controls.mapped(k);
        if (m.camera) cameras[static_cast<std::size_t>(k)] = nextCameraMode(cameras[static_cast<std::size_t>(k)]);
        if (m.reset_car && !game.autopilot) {
          session.seat(static_cast<std::size_t>(k));
          session.resetCar();
        }
      }
    }
    const bool frozen = paused || first.blocking();
    if (!frozen) accumulator += std::min(frame_s, kMaxFrameS);
    const RaceControl* race = session.race();
    while (accumulator >= session.tickS()) {
      for (int k = 0; k < players; ++k) {
        const auto i = static_cast<std::size_t>(k);
        inputs[i] = controls.tickInput(k);
        // The AI drives under the autopilot, after a player's flag (the cool-down lap), and for
        // a player with no keyboard half whose pad is not connected yet.
        given[i] = game.autopilot || flag_s[i] >= 0 || !hasControls(k, raw) ? nullptr : &inputs[i];
      }
      session.tick(std::span<const DriverInput* const>(given));
      for (int k = 0; k < players; ++k) {
        const auto i = static_cast<std::size_t>(k);
        const VehicleState& car = session.carCurrent(session.seatCar(i));
        controls.observeCar(k, car.gear, car.forward_speed_mps, session.tickS());
        session.seat(i);
        competitions[i].afterTick(session, session.lapsThisTick()[session.seatCar(i)]);
        if (race && flag_s[i] < 0 && race->standing(static_cast<int>(session.seatCar(i))).status != CarRaceStatus::Running) {
          flag_s[i] = session.timeS();
        }
      }
      session.seat(0);
      accumulator -= session.tickS();
    }
    const bool all_in = std::all_of(flag_s.begin(), flag_s.end(), [](double s) { return s >= 0; });
    const double last_in_s = *std::max_element(flag_s.begin(), flag_s.end());
    if (race && ((all_in && session.timeS() - last_in_s >= kResultsAfterFinishS) || race->phase() == RacePhase::Done)) {
      first.openRaceResults(session);
    }
    if (race && race->phase() == RacePhase::Done && race_over_at_s < 0) race_over_at_s = frames_s;
    io.output(session.current(), false);  // No sound or forces: there is no one car to give them to.

    int width = 0, height = 0;
    window->size(width, height);
    ports = splitViewports(players, width, height);
    const double alpha = accumulator / session.tickS();
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, width, height);
    glClearColor(0.05f, 0.05f, 0.06f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    std::vector<VehicleState> shown(static_cast<std::size_t>(players));
    const double shown_s = session.timeS() + accumulator;
    for (int k = 0; k < players; ++k) {
      const auto i = static_cast<std::size_t>(k);
      session.seat(i);
      shown[i] = interpolate(session.previous(), session.current(), alpha);
      fieldCars(session, alpha, others);
      RenderSettings mine = settings;
      mine.viewport = ports[i];
      // The effects (one state for the whole field) age and emit once a frame, in the first view;
      // the other views draw them as they are (a step of 0 does nothing).
      renderer->advanceEffects(k == 0 ? std::max(0.0, shown_s - effects_shown_s) : 0.0);
      renderer->setCarPaint(ownPaint(session));  // Each entrant's colour in every view (field_view.h).
      renderer->draw(shown[i], cameras[i], mine, width, height, {}, others);
    }
    effects_shown_s = shown_s;
    imgui.beginFrame();
    ImDrawList* fg = ImGui::GetForegroundDrawList();
    for (int k = 0; k < players; ++k) {
      const auto i = static_cast<std::size_t>(k);
      const ViewportPx& v = ports[i];
      session.seat(i);
      HudData hud = session.hud(fps);
      io.decorateHud(hud);
      competitions[i].fillHud(session, hud);
      fillRaceHud(session, hud);
      hud.minimap = &minimap;
      fillMap(session, hud);
      hud.driver_name = names[i];

      const ImVec2 lo{static_cast<float>(v.x), static_cast<float>(v.y)};
      const ImVec2 hi{lo.x + static_cast<float>(v.w), lo.y + static_cast<float>(v.h)};
      fg->PushClipRect(lo, hi, false);
      if (!paused && !first.showingResults()) {
        fieldCars(session, alpha, others);
        const float aspect = static_cast<float>(v.w) / static_cast<float>(std::max(v.h, 1));
        drawNameTags(session, others, cameraView(cameras[i], shown[i], session.settings(), aspect), v.w, v.h, lo.x, lo.y);
      } else {
        clearHudMiddle(hud);
      }
      drawHud(hud, HudViewport{lo.x, lo.y, hi.x - lo.x, hi.y - lo.y});
      if (!game.autopilot && !hasControls(k, raw)) {
        // At the bottom of the view, clear of the HUD's columns.
        const std::string text = "AI driving: connect a pad for " + names[i];
        const ImVec2 ext = ImGui::CalcTextSize(text.c_str());
        const ImVec2 at{lo.x + (hi.x - lo.x - ext.x) / 2, hi.y - ext.y - 14};
        fg->AddRectFilled({at.x - 8, at.y - 4}, {at.x + ext.x + 8, at.y + ext.y + 4}, IM_COL32(0, 0, 0, 170), 4);
        fg->AddText(at, IM_COL32(255, 210, 80, 255), text.c_str());
      }
      fg->PopClipRect();
    }
    session.seat(0);
    ViewportPx spare;
    if (splitSpareQuadrant(players, width, height, spare)) drawStandings(session, spare);
    // A dark line between the views.
    for (const ViewportPx& v : ports) {
      fg->AddRect({static_cast<float>(v.x), static_cast<float>(v.y)},
                  {static_cast<float>(v.x + v.w), static_cast<float>(v.y + v.h)}, IM_COL32(0, 0, 0, 255), 0, 0, 3);
    }
    if (first.drawUi(session)) quit = true;  // The results closed.
    if (paused) {
      switch (pauseMenu()) {
        case PauseChoice::Resume: paused = false; break;
        case PauseChoice::Quit:
          paused = false;
          for (std::size_t k = 0; k < session.seats(); ++k) {
            session.seat(k);
            session.retirePlayer();  // A DNF unless already in.
          }
          session.seat(0);
          quit = first.requestQuit(session);
          break;
        case PauseChoice::None: break;
      }
      drawPauseBanner(nullptr);
    }
    imgui.endFrame();
    SDL_GL_SwapWindow(window->window());
    if (++frames == 1) {
      first_frame_ms = std::chrono::duration<double, std::milli>(Clock::now() - started).count();
      std::cerr << "redline: first frame " << first_frame_ms << " ms after start\n";
      first_frame = Clock::now();
    }
    frames_s = std::chrono::duration<double>(Clock::now() - first_frame).count();
    if (game.max_frames > 0 && frames >= game.max_frames) quit = true;
    if (game.autopilot && race_over_at_s >= 0 && frames_s - race_over_at_s >= kAutopilotResultsS) quit = true;
    if (io.frameCapHz() > 0) {
      const auto next = now + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / io.frameCapHz()));
      std::this_thread::sleep_until(next);
    }
  }
  session.seat(0);
  int code = kExitOk;
  for (std::size_t k = 0; k < competitions.size(); ++k) {
    session.seat(k);
    code = std::max(code, competitions[k].finish(session));
  }
  session.seat(0);
  if (options.json) {
    // Each player's place in the race, beside the one-player keys (those of player 1).
    nlohmann::json list = nlohmann::json::array();
    const RaceControl* rc = session.race();
    const std::optional<RaceClassification> c = rc ? std::optional<RaceClassification>(rc->classification()) : std::nullopt;
    for (std::size_t k = 0; k < session.seats(); ++k) {
      session.seat(k);
      const std::size_t car = session.seatCar(k);
      nlohmann::json p = {{"name", names[k]}, {"car", car}, {"laps_completed", session.progress().lapsCompleted()}};
      // The laps stored under this player's name: GameCompetition's own count (its "laps_stored").
      const std::string fields = competitions[k].jsonFields(session);
      const nlohmann::json own = nlohmann::json::parse("{" + fields.substr(1) + "}", nullptr, false);
      if (!own.is_discarded()) p["laps_stored"] = own.value("laps_stored", 0);
      if (k < ports.size()) p["viewport_px"] = {ports[k].x, ports[k].y, ports[k].w, ports[k].h};
      if (rc) {
        const CarStanding& s = rc->standing(static_cast<int>(car));
        p["position"] = s.position;
        p["status"] = carRaceStatusName(s.status);
        bool classified = false;
        for (const ClassifiedCar& cc : c->cars) classified = classified || (cc.car == static_cast<int>(car) && cc.classified);
        p["classified"] = classified;
      }
      list.push_back(p);
    }
    session.seat(0);
    std::cout << "{\"frames\":" << frames << ",\"first_frame_ms\":" << first_frame_ms << ",\"frames_s\":" << frames_s << ","
              << io.jsonFields() << competitions.front().jsonFields(session) << ",\"mode\":\"race\",\"autopilot\":"
              << (game.autopilot ? "true" : "false") << raceJsonField(session) << ",\"split_players\":" << players
              << ",\"players\":" << list.dump() << "}\n";
  }
  renderer.reset();
  return code;
}

}  // namespace redline
