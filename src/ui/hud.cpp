#include "ui/hud.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "core/units.h"
#include "ui/hud_stuck_hint.h"

namespace redline {

namespace {

constexpr ImU32 kText = IM_COL32(255, 255, 255, 255);
constexpr ImU32 kShade = IM_COL32(0, 0, 0, 150);
constexpr ImU32 kRed = IM_COL32(230, 30, 25, 255);

void formatTime(char* out, std::size_t size, double s) {
  const int minutes = static_cast<int>(s / 60);
  std::snprintf(out, size, "%d:%06.3f", minutes, s - 60.0 * minutes);
}

/// Text with a dark box behind it, scaled by `scale` of the default font size.
void label(ImDrawList* dl, ImVec2 at, const char* text, float scale, ImU32 colour = kText) {
  ImFont* font = ImGui::GetFont();
  const float size = ImGui::GetFontSize() * scale;
  const ImVec2 ext = font->CalcTextSizeA(size, 1e9f, 0, text);
  dl->AddRectFilled({at.x - 4, at.y - 2}, {at.x + ext.x + 4, at.y + ext.y + 2}, kShade, 4);
  dl->AddText(font, size, at, colour, text);
}

}  // namespace

HudSpeed hudSpeed(const HudData& h) {
  if (h.mph) return {units::mpsToMph(h.speed_kmh * units::kKmhToMps), "mph"};
  return {h.speed_kmh, "km/h"};
}

std::string hudDistance(double metres, bool imperial) {
  char buf[48];
  if (imperial) {
    constexpr double kMileM = 1609.344;  // Exact by definition.
    if (std::abs(metres) < kMileM) {
      std::snprintf(buf, sizeof buf, "%.0f ft", metres / units::kFootToM);
    } else {
      std::snprintf(buf, sizeof buf, "%.2f mi", metres / kMileM);
    }
  } else if (std::abs(metres) < 1000) {
    std::snprintf(buf, sizeof buf, "%.0f m", metres);
  } else {
    std::snprintf(buf, sizeof buf, "%.2f km", metres / 1000.0);
  }
  return buf;
}

namespace {

ImU32 sectorColour(SectorMark m) {
  switch (m) {
    case SectorMark::SessionBest: return IM_COL32(170, 60, 230, 255);
    case SectorMark::PersonalBest: return IM_COL32(40, 200, 80, 255);
    case SectorMark::Slower: break;
  }
  return IM_COL32(230, 190, 30, 255);
}

ImU32 rgb(const std::array<float, 3>& c, int alpha = 255) {
  const auto byte = [](float v) { return static_cast<int>(std::clamp(v, 0.0f, 1.0f) * 255.0f + 0.5f); };
  return IM_COL32(byte(c[0]), byte(c[1]), byte(c[2]), alpha);
}

// Five red lights in a dark housing at the top centre; all dark once they are out.
void drawStartLights(ImDrawList* dl, ImVec2 o, ImVec2 screen, const HudRace& r) {
  if (r.lights_lit < 0 && !r.lights_out_flash) return;
  const float radius = std::clamp(screen.y * 0.03f, 12.0f, 30.0f);
  const float gap = radius * 0.6f;
  const float width = 5 * 2 * radius + 6 * gap;
  const ImVec2 at{o.x + (screen.x - width) / 2, o.y + screen.y * 0.12f};
  dl->AddRectFilled(at, {at.x + width, at.y + 2 * radius + 2 * gap}, IM_COL32(15, 15, 18, 230), radius * 0.5f);
  for (int k = 0; k < 5; ++k) {
    const ImVec2 c{at.x + gap + radius + static_cast<float>(k) * (2 * radius + gap), at.y + gap + radius};
    const bool lit = k < r.lights_lit;
    dl->AddCircleFilled(c, radius, lit ? IM_COL32(235, 20, 15, 255) : IM_COL32(55, 20, 20, 255), 32);
    if (lit) dl->AddCircle(c, radius * 1.15f, IM_COL32(255, 80, 60, 120), 32, 3);
  }
  if (r.lights_out_flash) {
    ImFont* font = ImGui::GetFont();
    const float size = ImGui::GetFontSize() * 3.0f;
    const ImVec2 e = font->CalcTextSizeA(size, 1e9f, 0, "GO");
    dl->AddText(font, size, {o.x + (screen.x - e.x) / 2, at.y + 2 * radius + 2 * gap + 8}, IM_COL32(60, 230, 90, 255), "GO");
  }
}

// The road as a strip of quads between its edges, samples first..last (indices wrap), the edges
// pushed `grow_px` further out; written straight into the draw list (two vertices a sample, no
// antialiasing fringe), so the whole lap costs ~500 vertices and a quad that folds on the inside
// of a hairpin smaller than the band draws no stray fringe.
void bandStrip(ImDrawList* dl, ImVec2 corner, const MinimapLayout& m, int first, int last, float grow_px, ImU32 colour) {
  const int n = static_cast<int>(m.centre.size());
  const int count = last - first + 1;
  if (count < 2) return;
  dl->PrimReserve(6 * (count - 1), 2 * count);
  const ImDrawIdx base = static_cast<ImDrawIdx>(dl->_VtxCurrentIdx);
  const ImVec2 uv = ImGui::GetFontTexUvWhitePixel();
  for (int k = first; k <= last; ++k) {
    const auto i = static_cast<std::size_t>(((k % n) + n) % n);
    const float grow = grow_px / std::max(m.half_width_px[i], 0.5f);
    const MapPx& c = m.centre[i];
    const MapPx& l = m.left[i];
    const MapPx& r = m.right[i];
    dl->PrimWriteVtx({corner.x + l[0] + (l[0] - c[0]) * grow, corner.y + l[1] + (l[1] - c[1]) * grow}, uv, colour);
    dl->PrimWriteVtx({corner.x + r[0] + (r[0] - c[0]) * grow, corner.y + r[1] + (r[1] - c[1]) * grow}, uv, colour);
  }
  for (int k = 0; k + 1 < count; ++k) {
    const auto a = static_cast<ImDrawIdx>(base + 2 * k);
    dl->PrimWriteIdx(a), dl->PrimWriteIdx(static_cast<ImDrawIdx>(a + 1)), dl->PrimWriteIdx(static_cast<ImDrawIdx>(a + 3));
    dl->PrimWriteIdx(a), dl->PrimWriteIdx(static_cast<ImDrawIdx>(a + 3)), dl->PrimWriteIdx(static_cast<ImDrawIdx>(a + 2));
  }
}

// The minimap (ui/minimap.h): the road at its width in a square with every car as a dot, the
// player's larger and ringed in white. North (world +y) up. The whole lap's dark edges first,
// then its road, so that where two parts of the lap run side by side they merge into one road;
// then the bridges, edges and road again, over the pass below them; then the start line, a bar
// across the road (a dot there read as a white car); the cars last.
void drawMinimap(ImDrawList* dl, ImVec2 o, ImVec2 screen, const HudData& h) {
  if (h.minimap == nullptr || h.minimap->samples().size() < 2) return;
  const float side = std::clamp(screen.y * 0.28f, 120.0f, 260.0f);
  const ImVec2 corner{o.x + screen.x - side - 14, o.y + 40};
  const MinimapLayout& m = h.minimap->layout(side);
  const float edge = h.minimap->settings().outline_px;
  const int n = static_cast<int>(m.centre.size());
  constexpr ImU32 kEdge = IM_COL32(15, 15, 18, 235);
  constexpr ImU32 kRoad = IM_COL32(205, 205, 210, 240);
  dl->AddRectFilled(corner, {corner.x + side, corner.y + side}, IM_COL32(0, 0, 0, 110), 6);
  bandStrip(dl, corner, m, 0, n, edge, kEdge);  // Sample n is sample 0 again: the lap closed.
  bandStrip(dl, corner, m, 0, n, 0, kRoad);
  for (const MinimapRun& run : m.over) {
    // One sample past each end, so the deck's edges reach across the lower road.
    bandStrip(dl, corner, m, run.first - 1, run.last + 1, edge, kEdge);
    bandStrip(dl, corner, m, run.first - 1, run.last + 1, 0, IM_COL32(235, 235, 240, 255));
  }
  const ImVec2 a{corner.x + m.start_left[0], corner.y + m.start_left[1]};
  const ImVec2 b{corner.x + m.start_right[0], corner.y + m.start_right[1]};
  dl->AddLine(a, b, IM_COL32(0, 0, 0, 255), 6);
  dl->AddLine(a, b, IM_COL32(255, 255, 255, 255), 3);
  const auto toScreen = [&](float x, float y) {
    const MapPx p = m.toMap(x, y);
    return ImVec2{corner.x + p[0], corner.y + p[1]};
  };
  const HudMapCar* player = nullptr;
  for (const HudMapCar& c : h.map_cars) {
    if (c.player) {
      player = &c;
      continue;
    }
    const ImVec2 at = toScreen(c.x_m, c.y_m);
    dl->AddCircleFilled(at, 4.5f, rgb(c.colour), 12);
    dl->AddCircle(at, 4.5f, IM_COL32(0, 0, 0, 200), 12, 1);
  }
  if (player) {  // On top of the others.
    const ImVec2 at = toScreen(player->x_m, player->y_m);
    dl->AddCircleFilled(at, 6.5f, rgb(player->colour), 16);
    dl->AddCircle(at, 7.5f, IM_COL32(255, 255, 255, 255), 16, 2);
  }
}

// A gap as timing screens write it: seconds, no sign (the line says ahead or behind).
std::string gapText(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f s", std::abs(s));
  return buf;
}

}  // namespace

void drawHud(const HudData& h) {
  const ImVec2 screen = ImGui::GetIO().DisplaySize;
  drawHud(h, HudViewport{0, 0, screen.x, screen.y});
}

void drawHud(const HudData& h, const HudViewport& v) {
  ImDrawList* dl = ImGui::GetForegroundDrawList();
  // Every place below is from the viewport's corners: `o` its top left, `screen` its size.
  const ImVec2 o{v.x, v.y};
  const ImVec2 screen{v.w, v.h};
  const float x0 = o.x + 14;
  char buf[96];

  // Top centre: whose view this is (split screen).
  if (!h.driver_name.empty()) {
    const ImVec2 e = ImGui::GetFont()->CalcTextSizeA(ImGui::GetFontSize() * 1.3f, 1e9f, 0, h.driver_name.c_str());
    label(dl, {o.x + (screen.x - e.x) / 2, o.y + 10}, h.driver_name.c_str(), 1.3f);
  }

  // Top left: place in the race, lap, times, distance and place on the lap.
  float y = o.y + 12;
  if (h.race) {
    std::snprintf(buf, sizeof buf, "P%d/%d", h.race->position, h.race->cars);
    label(dl, {x0, y}, buf, 2.4f);
    std::snprintf(buf, sizeof buf, "LAP %d/%d", std::min(h.lap, h.race->laps), h.race->laps);
    label(dl, {o.x + 150, y + 8}, buf, 1.8f);
    y += 46;
    if (h.race->gap_ahead_s) {
      std::snprintf(buf, sizeof buf, "AHEAD   %s  %s", gapText(*h.race->gap_ahead_s).c_str(), h.race->ahead_name.c_str());
      label(dl, {x0, y}, buf, 1.1f);
      y += 20;
    }
    if (h.race->gap_behind_s) {
      std::snprintf(buf, sizeof buf, "BEHIND  %s  %s", gapText(*h.race->gap_behind_s).c_str(), h.race->behind_name.c_str());
      label(dl, {x0, y}, buf, 1.1f);
      y += 20;
    }
    y += 6;
  } else {
    std::snprintf(buf, sizeof buf, "LAP %d", h.lap);
    label(dl, {x0, y}, buf, 1.8f);
    y += 34;
  }
  char t[32];
  // Before lights out the clock stands at zero (the lap is timed from the start signal).
  formatTime(t, sizeof t, std::max(0.0, h.lap_time_s));
  std::snprintf(buf, sizeof buf, "TIME  %s", t);
  label(dl, {x0, y}, buf, 1.3f);
  y += 24;
  if (h.best_lap_s) {
    formatTime(t, sizeof t, *h.best_lap_s);
  } else {
    std::snprintf(t, sizeof t, "--:--.---");
  }
  std::snprintf(buf, sizeof buf, "BEST  %s", t);
  label(dl, {x0, y}, buf, 1.3f);
  y += 24;
  // Green while ahead of the reference lap, red while behind it, white while level to the
  // hundredth shown.
  const auto deltaColour = [](double d) {
    return std::abs(d) < 0.005 ? kText : d < 0 ? IM_COL32(60, 220, 90, 255) : kRed;
  };
  if (h.delta_s) {
    std::snprintf(buf, sizeof buf, "DELTA %+.2f  stored best", *h.delta_s);
    label(dl, {x0, y}, buf, 1.3f, deltaColour(*h.delta_s));
    y += 24;
  }
  if (h.session_delta_s) {
    std::snprintf(buf, sizeof buf, "DELTA %+.2f  session best", *h.session_delta_s);
    label(dl, {x0, y}, buf, 1.3f, deltaColour(*h.session_delta_s));
    y += 24;
  }
  // Sectors: this lap's so far, coloured against the session's bests.
  if (!h.sectors.empty()) {
    float x = x0;
    for (std::size_t k = 0; k < h.sectors.size(); ++k) {
      formatTime(t, sizeof t, h.sectors[k].time_s);
      std::snprintf(buf, sizeof buf, "S%zu %s", k + 1, t);
      const ImVec2 e = ImGui::GetFont()->CalcTextSizeA(ImGui::GetFontSize(), 1e9f, 0, buf);
      dl->AddRectFilled({x - 4, y - 2}, {x + e.x + 4, y + e.y + 2}, sectorColour(h.sectors[k].mark), 4);
      dl->AddText({x, y}, IM_COL32(0, 0, 0, 255), buf);
      x += e.x + 14;
    }
    y += 22;
  }
  // Before the line on a standing start the car is short of it: the place on the lap counts
  // from the line, so it reads 0 % (and how far to the line) rather than 99.8 %.
  const bool before_line = h.lap == 1 && h.lap_length_m > 0 && h.lap_distance_m > 0.5 * h.lap_length_m &&
                           h.distance_m < 0.5 * h.lap_length_m;
  const double along_m = before_line ? 0.0 : h.lap_distance_m;
  const double pct = h.lap_length_m > 0 ? 100.0 * along_m / h.lap_length_m : 0;
  std::snprintf(buf, sizeof buf, "%s / %s  (%.1f %%)", hudDistance(along_m, h.mph).c_str(),
                hudDistance(h.lap_length_m, h.mph).c_str(), pct);
  label(dl, {x0, y}, buf, 1.1f);
  y += 20;
  std::snprintf(buf, sizeof buf, "DIST  %s", hudDistance(h.distance_m, h.mph).c_str());
  label(dl, {x0, y}, buf, 1.1f);
  y += 20;
  if (!h.not_counted.empty()) {
    std::snprintf(buf, sizeof buf, "lap not counted: %s", h.not_counted.c_str());
    label(dl, {x0, y}, buf, 1.1f, IM_COL32(255, 150, 40, 255));
  }

  // Top right: frame rate, the minimap below it.
  std::snprintf(buf, sizeof buf, "%.0f FPS", h.fps);
  label(dl, {o.x + screen.x - 90, o.y + 12}, buf, 1.1f);
  drawMinimap(dl, o, screen, h);

  // Bottom right: the tachometer. A 240° dial from 0 to the limiter + 1000 rpm, needle angle
  // θ = θ0 + (rpm / max)·240°, with the red zone from the redline to the end.
  const float radius = std::clamp(screen.y * 0.13f, 50.0f, 120.0f);
  const ImVec2 c{o.x + screen.x - radius - 24, o.y + screen.y - radius - 24};
  const double max_rpm = std::ceil((h.redline_rpm + 1000) / 1000) * 1000;
  const float start = static_cast<float>(std::numbers::pi * 0.75), sweep = static_cast<float>(std::numbers::pi * 1.5);
  const auto angle = [&](double rpm) { return start + sweep * static_cast<float>(std::clamp(rpm / max_rpm, 0.0, 1.0)); };
  dl->AddCircleFilled(c, radius + 6, kShade, 48);
  dl->PathArcTo(c, radius, start, angle(h.redline_rpm), 40);
  dl->PathStroke(IM_COL32(230, 230, 230, 255), 0, 3);
  dl->PathArcTo(c, radius, angle(h.redline_rpm), start + sweep, 12);
  dl->PathStroke(kRed, 0, 7);
  for (int k = 0; k * 1000 <= max_rpm; ++k) {
    const float a = angle(k * 1000.0);
    const ImVec2 dir{std::cos(a), std::sin(a)};
    dl->AddLine({c.x + dir.x * radius * 0.85f, c.y + dir.y * radius * 0.85f},
                {c.x + dir.x * radius, c.y + dir.y * radius}, kText, 2);
    std::snprintf(buf, sizeof buf, "%d", k);
    dl->AddText({c.x + dir.x * radius * 0.7f - 4, c.y + dir.y * radius * 0.7f - 7}, kText, buf);
  }
  const float a = angle(h.rpm);
  dl->AddLine(c, {c.x + std::cos(a) * radius * 0.95f, c.y + std::sin(a) * radius * 0.95f}, kRed, 3);
  dl->AddCircleFilled(c, 5, kRed);
  const HudSpeed speed = hudSpeed(h);
  std::snprintf(buf, sizeof buf, "%.0f", speed.value);
  ImFont* font = ImGui::GetFont();
  // A dial smaller than a 720-pixel-high view's (split screen's halves and quadrants) gets its
  // figures smaller in step, the unit beside the speed: below it, it ran into "x1000 rpm".
  const float dial = std::clamp(radius / (0.13f * 720.0f), 0.55f, 1.0f);
  const float big = ImGui::GetFontSize() * 2.6f * dial;
  const ImVec2 ext = font->CalcTextSizeA(big, 1e9f, 0, buf);
  dl->AddText(font, big, {c.x - ext.x / 2, c.y + radius * 0.25f}, kText, buf);
  if (dial < 1.0f) {
    const ImVec2 ue = ImGui::CalcTextSize(speed.unit);
    dl->AddText({c.x + ext.x / 2 + 3, c.y + radius * 0.25f + ext.y - ue.y}, kText, speed.unit);
  } else {
    dl->AddText({c.x - 14, c.y + radius * 0.25f + ext.y}, kText, speed.unit);
  }
  if (h.gear < 0) {
    std::snprintf(buf, sizeof buf, "R");
  } else if (h.gear == 0) {
    std::snprintf(buf, sizeof buf, "N");
  } else {
    std::snprintf(buf, sizeof buf, "%d", h.gear);
  }
  // The gear in a box of its own above the centre, the dial's unit in the opening at the bottom:
  // apart, so that a 3 does not read as 3000 rpm.
  const ImVec2 ge = font->CalcTextSizeA(big, 1e9f, 0, buf);
  const ImVec2 gear_at{c.x - ge.x / 2, c.y - radius * 0.62f};
  dl->AddRect({gear_at.x - 6, gear_at.y - 2}, {gear_at.x + ge.x + 6, gear_at.y + ge.y + 2}, IM_COL32(200, 200, 200, 200), 4, 0, 2);
  dl->AddText(font, big, gear_at, h.rpm >= h.redline_rpm ? kRed : kText, buf);
  const ImVec2 ue = ImGui::CalcTextSize("x1000 rpm");
  dl->AddText({c.x - ue.x / 2, c.y + radius * 0.92f - ue.y / 2}, IM_COL32(190, 190, 190, 255), "x1000 rpm");

  // The middle: the start lights, then what the player must know now.
  float mid_y = o.y + screen.y * 0.3f;
  if (h.race) drawStartLights(dl, o, screen, *h.race);
  // In a view under 720 pixels high the banners shrink with it (to half in split screen's).
  const float fit = std::clamp(screen.y / 720.0f, 0.5f, 1.0f);
  const auto banner = [&](const std::string& text, ImU32 fill, float scale) {
    const float size = ImGui::GetFontSize() * scale * fit;
    const ImVec2 e = font->CalcTextSizeA(size, 1e9f, 0, text.c_str());
    const ImVec2 at{o.x + (screen.x - e.x) / 2, mid_y};
    dl->AddRectFilled({at.x - 12, at.y - 6}, {at.x + e.x + 12, at.y + e.y + 6}, fill, 8);
    dl->AddText(font, size, at, kText, text.c_str());
    mid_y += e.y + 20;
  };
  if (!h.not_counted.empty() && h.not_counted_age_s < 3.0) {
    banner("LAP NOT COUNTED: " + h.not_counted, IM_COL32(200, 100, 0, 210), 2.0f);
  }
  if (!h.message.empty()) banner(h.message, IM_COL32(0, 0, 0, 190), 2.0f);
  if (h.race && h.race->blue_flag) banner("BLUE FLAG: a leader is about to lap you", IM_COL32(20, 60, 200, 210), 1.6f);
  if (h.race && h.race->finished) {
    banner("FINISHED  P" + std::to_string(h.race->position), IM_COL32(0, 0, 0, 200), 2.4f);
  } else if (h.race && h.race->chequered) {
    banner("CHEQUERED FLAG: last lap to the line", IM_COL32(0, 0, 0, 200), 1.6f);
  }
  if (h.wrong_way) banner("WRONG WAY", IM_COL32(180, 0, 0, 200), 4.0f);
  drawStuckHint(h, v);
}

void clearHudMiddle(HudData& hud) {
  hud.message.clear();
  hud.not_counted_age_s = 1e9;
  hud.wrong_way = false;
  if (hud.race) {
    hud.race->blue_flag = hud.race->finished = hud.race->chequered = false;
    // The lights' pod too: played under Xvfb, it sat over the controls overlay's title.
    hud.race->lights_lit = -1;
    hud.race->lights_out_flash = false;
  }
}

}  // namespace redline
