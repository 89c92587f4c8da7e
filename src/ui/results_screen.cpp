#include "ui/results_screen.h"

#include <imgui.h>

#include <cstdio>

namespace redline {

namespace {

std::string timeText(double s) {
  char t[32];
  const int minutes = static_cast<int>(s / 60);
  std::snprintf(t, sizeof t, "%d:%06.3f", minutes, s - 60.0 * minutes);
  return t;
}

void drawRaceTable(const ResultsRace& race) {
  ImGui::TextUnformatted(race.finished ? "Race result" : "Race (not finished)");
  constexpr ImGuiTableFlags kFlags = ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerH | ImGuiTableFlags_SizingFixedFit;
  if (ImGui::BeginTable("classification", 7, kFlags)) {
    for (const char* h : {"Pos", "Driver", "Laps", "Time", "Gap", "Best lap", ""}) ImGui::TableSetupColumn(h);
    ImGui::TableHeadersRow();
    for (const ResultsRaceRow& row : race.rows) {
      ImGui::TableNextRow();
      if (row.player) ImGui::TableSetBgColor(ImGuiTableBgTarget_RowBg0, IM_COL32(120, 30, 30, 160));
      ImGui::TableNextColumn();
      ImGui::Text("%d", row.position);
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(row.name.c_str());
      ImGui::TableNextColumn();
      ImGui::Text("%d", row.laps);
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(row.time_s ? timeText(*row.time_s).c_str() : "-");
      ImGui::TableNextColumn();
      if (row.laps_down > 0) {
        ImGui::Text("+%d lap%s", row.laps_down, row.laps_down > 1 ? "s" : "");
      } else if (row.gap_s && *row.gap_s > 0) {
        ImGui::Text("+%.3f", *row.gap_s);
      } else {
        // Until the race is over the first car is leading it, not its winner.
        ImGui::TextUnformatted(row.position != 1 ? "-" : race.finished ? "winner" : "leader");
      }
      ImGui::TableNextColumn();
      const bool fastest = row.best_lap_s && race.fastest_lap_s && *row.best_lap_s == *race.fastest_lap_s;
      if (fastest) ImGui::PushStyleColor(ImGuiCol_Text, IM_COL32(200, 120, 255, 255));
      ImGui::TextUnformatted(row.best_lap_s ? timeText(*row.best_lap_s).c_str() : "-");
      if (fastest) ImGui::PopStyleColor();
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(row.status.c_str());
    }
    ImGui::EndTable();
  }
  if (race.fastest_lap_s) {
    ImGui::Text("Fastest lap: %s  %s", race.fastest_name.c_str(), timeText(*race.fastest_lap_s).c_str());
  }
  ImGui::Separator();
  ImGui::TextUnformatted("Your laps");
}

}  // namespace

ResultsAction drawResultsScreen(const ResultsData& r, bool can_save_replay) {
  const ImVec2 screen = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos({screen.x / 2, screen.y / 2}, ImGuiCond_Always, {0.5f, 0.5f});
  ImGui::Begin("Results", nullptr, ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoCollapse);
  ImGui::Text("%s  on  %s", r.driver.c_str(), r.track.c_str());
  ImGui::Separator();
  if (r.race) drawRaceTable(*r.race);
  if (r.laps.empty()) ImGui::TextUnformatted("No lap completed this session.");
  for (const SessionLap& l : r.laps) {
    std::string line = "Lap " + std::to_string(l.lap.lap) + "  " + timeText(l.lap.time_s) + "   sectors";
    for (double s : l.lap.sector_times_s) line += "  " + timeText(s);
    if (r.best_lap_s && l.lap.time_s == *r.best_lap_s) line += "   best";
    if (!l.stored) {
      line += l.note.empty() ? "   (not stored)" : "   (not stored: " + l.note + ")";
    } else if (!l.note.empty()) {
      line += "   (" + l.note + ")";
    }
    ImGui::TextUnformatted(line.c_str());
  }
  if (r.best_lap_s) ImGui::Text("Best lap  %s", timeText(*r.best_lap_s).c_str());
  if (r.rank) {
    ImGui::Text("Leaderboard: P%d of %d", *r.rank, r.board_drivers);
  } else {
    ImGui::Text("Leaderboard: not on it yet (%d drivers)", r.board_drivers);
  }
  ImGui::Separator();
  ImGui::TextUnformatted("Top laps on this track");
  for (const LeaderboardEntry& e : r.top) {
    ImGui::Text("%3d  %-24s %s  %s%s", e.rank, e.lap.driver.c_str(), timeText(e.lap.lap_s).c_str(),
                e.lap.car.c_str(), e.lap.modified ? "  (modified)" : "");
  }
  if (r.top.empty()) ImGui::TextUnformatted("  no laps yet");
  for (const std::string& n : r.notes) ImGui::TextWrapped("%s", n.c_str());
  ResultsAction action = ResultsAction::None;
  if (can_save_replay && ImGui::Button("Save replay", {200, 0})) action = ResultsAction::SaveReplay;
  if (can_save_replay) ImGui::SameLine();
  if (ImGui::Button("Close (Enter)", {200, 0}) || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Enter), false) ||
      ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape), false)) {
    action = ResultsAction::Close;
  }
  ImGui::End();
  return action;
}

}  // namespace redline
