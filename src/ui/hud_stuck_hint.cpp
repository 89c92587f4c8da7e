#include "ui/hud_stuck_hint.h"

#include <imgui.h>

namespace redline {

void drawStuckHint(const HudData& h, const HudViewport& v) {
  if (!h.stuck_hint) return;
  ImDrawList* dl = ImGui::GetForegroundDrawList();
  ImFont* font = ImGui::GetFont();
  const char* text = "Backspace: back on the road";
  const float size = ImGui::GetFontSize() * 2.0f;
  const ImVec2 e = font->CalcTextSizeA(size, 1e9f, 0, text);
  // Under the middle of the screen, clear of the WRONG WAY banner above it.
  const ImVec2 at{v.x + (v.w - e.x) / 2, v.y + v.h * 0.45f};
  dl->AddRectFilled({at.x - 12, at.y - 6}, {at.x + e.x + 12, at.y + e.y + 6}, IM_COL32(0, 0, 0, 170), 8);
  dl->AddText(font, size, at, IM_COL32(255, 255, 255, 255), text);
}

}  // namespace redline
