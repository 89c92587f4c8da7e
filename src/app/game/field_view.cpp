#include "app/game/field_view.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>

#include "app/game/opponents.h"
#include "assets/car_mesh.h"
#include "render/interpolate.h"

namespace redline {

namespace {
constexpr double kTagRangeM = 150;   // Names farther than this would be a few pixels of clutter.
constexpr float kTagAboveRoofM = 0.9f;
}  // namespace

std::array<float, 3> carPaint(const GameSession& session, std::size_t car) {
  // By the first person's car, not the seated one's: a second player's car would otherwise be
  // red in their own view and an opponent's colour in the first player's.
  const std::size_t first = session.seatCar(0);
  if (car == first) return kCarPaint;
  // The others in grid order, the first person's slot skipped.
  const int k = static_cast<int>(car < first ? car : car - 1);
  return opponentPaint(k);
}

std::array<float, 3> ownPaint(const GameSession& session) { return carPaint(session, session.playerIndex()); }

void fieldCars(const GameSession& session, double alpha, std::vector<FieldCar>& out) {
  out.clear();
  for (std::size_t i = 0; i < session.cars(); ++i) {
    if (i == session.playerIndex()) continue;
    out.push_back({interpolate(session.carPrevious(i), session.carCurrent(i), alpha), carPaint(session, i)});
  }
}

void drawNameTags(const GameSession& session, const std::vector<FieldCar>& cars, const CameraView& view,
                  int width_px, int height_px, float x0_px, float y0_px) {
  const Mat4 vp = view.projection * view.view;
  struct Tag {
    float x, y, distance;
    std::size_t car;
  };
  std::vector<Tag> tags;
  std::size_t k = 0;
  for (std::size_t i = 0; i < session.cars(); ++i) {
    if (i == session.playerIndex()) continue;
    const VehicleState& s = cars[k++].state;
    const Vec3f p{static_cast<float>(s.position.x), static_cast<float>(s.position.y),
                  static_cast<float>(s.position.z) + kTagAboveRoofM};
    const Vec3f d = p - view.eye;
    const float distance = std::sqrt(dot(d, d));
    if (distance > kTagRangeM) continue;
    // Clip space: x_c = row 0 · (p, 1), w_c = row 3 · (p, 1); behind the eye where w_c ≤ 0.
    const auto row = [&](int r) { return vp.at(r, 0) * p.x + vp.at(r, 1) * p.y + vp.at(r, 2) * p.z + vp.at(r, 3); };
    const float w = row(3);
    if (w < 0.5f) continue;
    const float nx = row(0) / w, ny = row(1) / w;
    if (std::abs(nx) > 1.1f || std::abs(ny) > 1.1f) continue;
    tags.push_back({x0_px + (nx + 1) * 0.5f * static_cast<float>(width_px),
                    y0_px + (1 - ny) * 0.5f * static_cast<float>(height_px), distance, i});
  }
  // The nearest first; a farther name that would overlap one already placed is left out (a pack
  // far ahead would otherwise be a smear of names).
  std::sort(tags.begin(), tags.end(), [](const Tag& a, const Tag& b) { return a.distance < b.distance; });
  ImDrawList* dl = ImGui::GetForegroundDrawList();
  ImFont* font = ImGui::GetFont();
  std::vector<ImVec4> placed;  // x0, y0, x1, y1.
  for (const Tag& t : tags) {
    const std::string& name = session.carName(t.car);
    // Full size within 30 m, shrinking to 70 % at the range's end; fading out over its last third.
    const float scale = std::clamp(1.25f - 0.55f * t.distance / static_cast<float>(kTagRangeM), 0.7f, 1.1f);
    const float fade = std::clamp(3.0f * (1.0f - t.distance / static_cast<float>(kTagRangeM)), 0.0f, 1.0f);
    const float size = ImGui::GetFontSize() * scale;
    const ImVec2 e = font->CalcTextSizeA(size, 1e9f, 0, name.c_str());
    const ImVec2 at{t.x - e.x / 2, t.y - e.y};
    const ImVec4 box{at.x - 5, at.y - 2, at.x + e.x + 5, at.y + e.y + 3};
    const bool overlaps = std::any_of(placed.begin(), placed.end(), [&](const ImVec4& p) {
      return box.x < p.z && p.x < box.z && box.y < p.w && p.y < box.w;
    });
    if (overlaps) continue;
    placed.push_back(box);
    const std::array<float, 3> c = carPaint(session, t.car);
    const auto byte = [](float v) { return static_cast<int>(std::clamp(v, 0.0f, 1.0f) * 255.0f); };
    const int a = static_cast<int>(fade * 255);
    dl->AddRectFilled({at.x - 5, at.y - 2}, {at.x + e.x + 5, at.y + e.y + 2}, IM_COL32(0, 0, 0, a * 150 / 255), 3);
    dl->AddRectFilled({at.x - 5, at.y + e.y}, {at.x + e.x + 5, at.y + e.y + 3}, IM_COL32(byte(c[0]), byte(c[1]), byte(c[2]), a));
    dl->AddText(font, size, at, IM_COL32(255, 255, 255, a), name.c_str());
  }
}

void fillMap(const GameSession& session, HudData& hud) {
  hud.map_cars.clear();
  for (std::size_t i = 0; i < session.cars(); ++i) {
    const Vec3& p = session.carCurrent(i).position;
    hud.map_cars.push_back({static_cast<float>(p.x), static_cast<float>(p.y), carPaint(session, i), i == session.playerIndex()});
  }
}

}  // namespace redline
