#pragma once
// Split screen's viewports: 1 player the whole window; 2 one above the other; 3 and 4 in
// quadrants (3 leave the bottom right to the race's standings). Two players share a 16:9
// window top and bottom rather than side by side: each view is then 32:9, as wide as the whole
// window, so the road ahead and the bends to either side stay in the chase camera's frame,
// where two 8:9 views side by side would cut a bend's apex out of the picture at the same
// vertical field of view (render/camera.h keeps the vertical field and widens the horizontal
// with the aspect). SuperTuxKart and most console racers split two players the same way.

#include <vector>

#include "render/render_settings.h"

namespace redline {

/// The viewports of `players` (1..4) in a `width`×`height` window, player 1's first; every
/// pixel in at most one, together covering the window (the fourth quadrant unused with 3).
std::vector<ViewportPx> splitViewports(int players, int width, int height);

/// With 3 players, the quadrant no one drives in (the standings are drawn there); none otherwise.
bool splitSpareQuadrant(int players, int width, int height, ViewportPx& out);

}  // namespace redline
