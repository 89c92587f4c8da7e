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

std::string replaySummary(const Replay& replay) {
  // By its spec's file name: a spec given by its path, a shipped one by its name, and the
  // default track (a session started with no --track records none) by the default's.
  std::string text = selectedTrackPath(replay.track).stem().string() + ": ";
  if (replay.race_control) {
    text += "race, " + std::to_string(replay.cars) + " cars, " + std::to_string(replay.laps) + (replay.laps == 1 ? " lap" : " laps");
  } else {
    text += replay.cars == 1 ? std::string("alone") : std::to_string(replay.cars) + " cars";
  }
  char time[32];
  std::snprintf(time, sizeof time, ", %.1f s", static_cast<double>(replay.ticks()) / std::max(1, replay.tick_hz));
  text += time;
  if (replay.ending == ReplayEnding::Stopped) text += ", stopped";
  return text;
}

std::string trackMenuLabel(const std::string& track_id) {
  const Result<TrackSpec> spec = loadTrackSpec(selectedTrackPath(track_id));
  return spec && !spec.value().name.empty() ? spec.value().name : track_id;
}

MainMenu::MainMenu(std::vector<std::string> tracks, std::vector<std::string> cars, int track, int car, RaceSetup setup)
    : tracks_(std::move(tracks)), cars_(std::move(cars)), track_(track), car_(car), setup_(setup) {
  for (const std::string& id : tracks_) track_labels_.push_back(trackMenuLabel(id));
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
    if (menuButton(label, {kButtonW, 38})) {
      setup_.mode = mode;
      action = MainMenuAction::Start;
    }
  };
  if (focus_) ImGui::SetKeyboardFocusHere();
  start("Race", GameMode::Race);
  start("Time trial (against the ghost)", GameMode::Trial);
  start("Practice", GameMode::Practice);
  if (menuButton("Replays", {kButtonW, 38})) {
    replay_files_ = savedReplays();
    replay_labels_.clear();
    for (const std::filesystem::path& p : replay_files_) {
      const Result<Replay> read = readReplayFile(p);
      replay_labels_.push_back(p.filename().string() + "  " +
                               (read ? replaySummary(read.value()) : "(unreadable: " + read.error().key + ")"));
    }
    replays_open_ = true;
    focus_ = true;
  }
  if (menuButton("Settings", {kButtonW, 38})) action = MainMenuAction::Settings;
  if (menuButton("Quit", {kButtonW, 38})) action = MainMenuAction::Quit;
  ImGui::EndGroup();
  ImGui::SameLine(0, 24);
  ImGui::BeginGroup();
  ImGui::PushItemWidth(240);
  const auto combo = [](const char* label, int& index, const std::vector<std::string>& names) {
    if (ImGui::BeginCombo(label, names[static_cast<std::size_t>(index)].c_str())) {
      for (std::size_t i = 0; i < names.size(); ++i) {
        if (ImGui::Selectable(names[i].c_str(), static_cast<int>(i) == index)) index = static_cast<int>(i);
      }
      ImGui::EndCombo();
    }
  };
  combo("Track", track_, track_labels_);
  combo("Car", car_, cars_);
  ImGui::Separator();
  ImGui::TextUnformatted("Race");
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
