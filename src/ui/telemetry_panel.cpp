#include "ui/telemetry_panel.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace redline {

namespace {

constexpr std::size_t kPoints = 240;  // Plot points across the lap.
constexpr ImU32 kNow = IM_COL32(255, 255, 255, 255);
constexpr ImU32 kBest = IM_COL32(255, 150, 40, 255);

void rangeOf(const std::vector<float>& v, float& lo, float& hi) {
  for (float x : v) {
    if (std::isnan(x)) continue;
    lo = std::min(lo, x);
    hi = std::max(hi, x);
  }
}

/// One series as polylines over its runs of numbers; a NaN (no sample there) breaks the line.
void series(ImDrawList* dl, const std::vector<float>& v, ImVec2 at, ImVec2 size, float lo, float hi, ImU32 colour) {
  std::vector<ImVec2> run;
  auto flush = [&] {
    if (run.size() >= 2) dl->AddPolyline(run.data(), static_cast<int>(run.size()), colour, 0, 1.5f);
    run.clear();
  };
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (std::isnan(v[i])) {
      flush();
      continue;
    }
    const float fx = v.size() > 1 ? static_cast<float>(i) / static_cast<float>(v.size() - 1) : 0;
    const float fy = (v[i] - lo) / (hi - lo);
    run.push_back({at.x + fx * size.x, at.y + (1 - fy) * size.y});
  }
  flush();
}

}  // namespace

void drawTelemetryPanel(const LapTrace& current, const LapTrace* best, double lap_length_m) {
  // Left, under the HUD's lap times: the tachometer has the bottom right.
  ImGui::SetNextWindowPos({8, 172}, ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize({420, 0}, ImGuiCond_FirstUseEver);
  // No inputs: the game stands still while the mouse is over a panel, and this one is only read.
  ImGui::Begin("Telemetry (T)", nullptr, ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoInputs);
  // The axis covers the lap, and farther where a lap ran farther (a standing start's lap 1).
  double length = lap_length_m;
  if (best != nullptr && !best->samples.empty()) length = std::max(length, best->samples.back().distance_m);
  if (!current.samples.empty()) length = std::max(length, current.samples.back().distance_m);
  ImGui::Text("distance 0 .. %.0f m; this lap white, best lap orange%s", length,
              best == nullptr ? " (none yet)" : "");
  const float width = ImGui::GetContentRegionAvail().x;
  ImDrawList* dl = ImGui::GetWindowDrawList();
  for (TraceChannel channel : kTraceChannels) {
    const std::vector<float> now = current.resampled(channel, length, kPoints);
    const std::vector<float> then = best != nullptr ? best->resampled(channel, length, kPoints) : std::vector<float>{};
    float lo = 0, hi = 0;
    rangeOf(now, lo, hi);
    rangeOf(then, lo, hi);
    if (hi - lo < 1e-3f) hi = lo + 1;
    ImGui::Text("%s  (%.2f .. %.2f)", channelName(channel), lo, hi);
    const ImVec2 at = ImGui::GetCursorScreenPos();
    const ImVec2 size{width, 30};
    dl->AddRectFilled(at, {at.x + size.x, at.y + size.y}, IM_COL32(20, 20, 24, 200));
    series(dl, then, at, size, lo, hi, kBest);
    series(dl, now, at, size, lo, hi, kNow);
    ImGui::Dummy(size);
  }
  ImGui::End();
}

}  // namespace redline
