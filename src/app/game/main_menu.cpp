#include "app/game/main_menu.h"

#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <system_error>

#include "app/cli/car_selection.h"
#include "app/game/opponents.h"
#include "ui/menu_button.h"
#include "assets/records/lap_store.h"
#include "assets/records/replay_file.h"
#include "assets/track_spec.h"

namespace redline {

namespace {
constexpr float kButtonW = 260;
// Every row of both columns is this tall (px), the buttons and the options alike. Dear ImGui
// 1.86 moves a pad's or the arrows' "down" to the nearest item below, and counts an item in the
// other column as barely further away sideways than one straight below: with the options' rows
// 19 px and the buttons' 38, an option starting level with a button's lower edge came before the
// next button (a third down from Race went right, not to Replays). Rows of one height line up,
// so "down" stays in its column and "right" crosses.
constexpr float kRowH = 38;

constexpr int kMaxLaps = 50;
}  // namespace

std::vector<std::filesystem::path> savedReplays() {
  std::vector<std::filesystem::path> out;
  const std::filesystem::path records = defaultRecordsPath();
  if (records.empty()) return out;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(records.parent_path() / "replays", ec)) {
    if (entry.is_regular_file(ec) && entry.path().extension() == ".rlr") out.push_back(entry.path());
  }
  // Named session-<UTC time>.rlr: by name, newest first.
  std::sort(out.begin(), out.end(), std::greater<>());
  return out;
}

namespace {
/// m:ss.s (or m:ss.ss), as a lap clock reads.
std::string clockText(double s, int decimals) {
  const int minutes = static_cast<int>(s / 60);
  char text[32];
  std::snprintf(text, sizeof text, "%d:%0*.*f", minutes, decimals + 3, decimals, s - 60.0 * minutes);
  return text;
}
}  // namespace

namespace {
/// The `name` of the spec a track id (or path) selects; empty where it cannot be read or names none.
std::string trackSpecName(const std::string& track_id) {
  const Result<TrackSpec> spec = loadTrackSpec(selectedTrackPath(track_id));
  return spec ? spec.value().name : std::string();
}
}  // namespace

std::string replaySummary(const Replay& replay) {
  // The track by its spec's name; a spec given by a path that no longer opens by its file's
  // name, and the default track (a session started with no --track records none) by its own.
  std::string text = trackSpecName(replay.track);
  if (text.empty()) text = selectedTrackPath(replay.track).stem().string();
  const auto player = static_cast<std::size_t>(std::max(0, replay.player));
  if (player < replay.names.size() && !replay.names[player].empty()) text += " - " + replay.names[player];
  if (replay.race_control) {
    text += " - race, " + std::to_string(replay.cars) + " cars, " + std::to_string(replay.laps) + (replay.laps == 1 ? " lap" : " laps");
  } else {
    text += replay.cars == 1 ? std::string(" - alone") : " - " + std::to_string(replay.cars) + " cars";
  }
  text += " - " + clockText(static_cast<double>(replay.ticks()) / std::max(1, replay.tick_hz), 1);
  if (player < replay.lap_times_s.size() && !replay.lap_times_s[player].empty()) {
    const std::vector<double>& laps = replay.lap_times_s[player];
    text += ", best " + clockText(*std::min_element(laps.begin(), laps.end()), 2);
  }
  if (replay.ending == ReplayEnding::Stopped) text += ", stopped";
  return text;
}

std::string replayDateLabel(const std::filesystem::path& file) {
  int year = 0, month = 0, day = 0, hour = 0, minute = 0, second = 0;
  char z = 0;
  const std::string name = file.stem().string();
  if (std::sscanf(name.c_str(), "session-%4d-%2d-%2dT%2d-%2d-%2d%c", &year, &month, &day, &hour, &minute, &second, &z) != 7 ||
      z != 'Z' || month < 1 || month > 12 || day < 1 || day > 31 || hour > 23 || minute > 59) {
    return {};
  }
  static constexpr const char* kMonths[] = {"Jan", "Feb", "Mar", "Apr", "May", "Jun",
                                            "Jul", "Aug", "Sep", "Oct", "Nov", "Dec"};
  char text[48];
  std::snprintf(text, sizeof text, "%d %s %d %02d:%02d UTC", day, kMonths[month - 1], year, hour, minute);
  return text;
}

std::string trackMenuLabel(const std::string& track_id) {
  const std::string name = trackSpecName(track_id);
  return name.empty() ? track_id : name;
}

std::string carMenuLabel(const std::string& car_id) {
  CommonOptions options;
  options.car = car_id;
  const Result<CarSettings> car = loadSelectedCar(options);
  return car && !car.value().spec.name.empty() ? car.value().spec.name : car_id;
}

MainMenu::MainMenu(std::vector<std::string> tracks, std::vector<std::string> cars, int track, int car, RaceSetup setup)
    : tracks_(std::move(tracks)), cars_(std::move(cars)), track_(track), car_(car), setup_(setup) {
  for (const std::string& id : tracks_) track_labels_.push_back(trackMenuLabel(id));
  for (const std::string& id : cars_) car_labels_.push_back(carMenuLabel(id));
}

MainMenuAction MainMenu::draw() {
  if (replays_open_) return drawReplays();
  const ImVec2 screen = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos({screen.x / 2, screen.y / 2}, ImGuiCond_Always, {0.5f, 0.5f});
  ImGui::SetNextWindowBgAlpha(0.85f);
  if (focus_) ImGui::SetNextWindowFocus();
  ImGui::Begin("REDLINE", nullptr,
               ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoMove |
                   ImGuiWindowFlags_NoSavedSettings);
  MainMenuAction action = MainMenuAction::None;
  ImGui::BeginGroup();
  const auto start = [&](const char* label, GameMode mode) {
    if (menuButton(label, {kButtonW, kRowH})) {
      setup_.mode = mode;
      action = MainMenuAction::Start;
    }
  };
  if (focus_) ImGui::SetKeyboardFocusHere();
  start("Race", GameMode::Race);
  start("Time trial (against the ghost)", GameMode::Trial);
  start("Practice", GameMode::Practice);
  if (menuButton("Replays", {kButtonW, kRowH})) {
    replay_files_ = savedReplays();
    replay_labels_.clear();
    for (const std::filesystem::path& p : replay_files_) {
      const Result<Replay> read = readReplayFile(p);
      // What a player reads first: the track, who drove, what and when; the file's name only
      // where the date cannot be read from it.
      const std::string date = replayDateLabel(p);
      replay_labels_.push_back((read ? replaySummary(read.value()) : "(unreadable: " + read.error().key + ")") + " - " +
                               (date.empty() ? p.filename().string() : date));
    }
    replays_open_ = true;
    focus_ = true;
  }
  if (menuButton("Settings", {kButtonW, kRowH})) action = MainMenuAction::Settings;
  if (menuButton("Quit", {kButtonW, kRowH})) action = MainMenuAction::Quit;
  ImGui::EndGroup();
  ImGui::SameLine(0, 24);
  ImGui::BeginGroup();
  ImGui::PushItemWidth(300);  // px: the car's whole name ("Audi R8 4.2 FSI quattro (2008)").
  ImGui::PushStyleVar(ImGuiStyleVar_FramePadding,
                      {ImGui::GetStyle().FramePadding.x, 0.5f * (kRowH - ImGui::GetFontSize())});
  const auto combo = [](const char* label, int& index, const std::vector<std::string>& names) {
    if (ImGui::BeginCombo(label, names[static_cast<std::size_t>(index)].c_str())) {
      for (std::size_t i = 0; i < names.size(); ++i) {
        if (ImGui::Selectable(names[i].c_str(), static_cast<int>(i) == index)) index = static_cast<int>(i);
      }
      ImGui::EndCombo();
    }
  };
  combo("Track", track_, track_labels_);
  combo("Car", car_, car_labels_);
  ImGui::SliderInt("Laps", &setup_.laps, 1, kMaxLaps);
  ImGui::SliderInt("Opponents", &setup_.opponents, 0, kMaxOpponents);
  // More than one: a split-screen race (keyboard halves, then a pad each; README, "Split screen").
  ImGui::SliderInt("Players", &setup_.players, 1, 4);
  // 0 reads "last"; a slot past the field is last too (GameSession::slotOf).
  setup_.grid_slot = std::clamp(setup_.grid_slot, 0, setup_.opponents + 1);
  ImGui::SliderInt("Grid slot", &setup_.grid_slot, 0, setup_.opponents + 1, setup_.grid_slot == 0 ? "last" : "%d");
  int level = static_cast<int>(setup_.difficulty);
  const char* levels[] = {"Novice", "Amateur", "Pro", "Alien"};
  if (ImGui::Combo("Difficulty", &level, levels, 4)) setup_.difficulty = static_cast<Difficulty>(level);
  ImGui::PopStyleVar();
  ImGui::PopItemWidth();
  ImGui::Spacing();
  ImGui::TextDisabled("Arrows / d-pad to move, Enter / A to pick");
  ImGui::EndGroup();
  ImGui::End();
  focus_ = false;
  return action;
}

MainMenuAction MainMenu::drawReplays() {
  const ImVec2 screen = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos({screen.x / 2, screen.y / 2}, ImGuiCond_Always, {0.5f, 0.5f});
  if (focus_) ImGui::SetNextWindowFocus();
  ImGui::Begin("Replays", nullptr, ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings);
  MainMenuAction action = MainMenuAction::None;
  if (focus_) ImGui::SetKeyboardFocusHere();
  if (menuButton("Back", {kButtonW, 0}) || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape), false)) {
    replays_open_ = false;
    focus_ = true;
  }
  if (replay_files_.empty()) ImGui::TextUnformatted("No saved replays yet (the results screen's \"Save replay\").");
  for (std::size_t i = 0; i < replay_files_.size(); ++i) {
    const std::filesystem::path& p = replay_files_[i];
    if (ImGui::Selectable(i < replay_labels_.size() ? replay_labels_[i].c_str() : p.filename().string().c_str())) {
      replay_ = p;
      action = MainMenuAction::WatchReplay;
    }
  }
  ImGui::End();
  if (action == MainMenuAction::None && replays_open_) focus_ = false;
  return action;
}

}  // namespace redline
