#pragma once
// The "Backspace: back on the road" hint (sim/race/stuck_hint.h says when), drawn by drawHud.

#include "ui/hud.h"

namespace redline {

/// Under the middle of `viewport` (the whole window outside split screen).
void drawStuckHint(const HudData& hud, const HudViewport& viewport);

}  // namespace redline
