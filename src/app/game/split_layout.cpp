#include "app/game/split_layout.h"

#include <algorithm>

namespace redline {

std::vector<ViewportPx> splitViewports(int players, int width, int height) {
  const int n = std::clamp(players, 1, 4);
  if (n == 1) return {{0, 0, width, height}};
  // Odd sizes: the top row and the left column take the smaller half, so the halves tile.
  const int top_h = height / 2, bottom_h = height - top_h;
  if (n == 2) return {{0, 0, width, top_h}, {0, top_h, width, bottom_h}};
  const int left_w = width / 2, right_w = width - left_w;
  std::vector<ViewportPx> out = {{0, 0, left_w, top_h}, {left_w, 0, right_w, top_h}, {0, top_h, left_w, bottom_h}};
  if (n == 4) out.push_back({left_w, top_h, right_w, bottom_h});
  return out;
}

bool splitSpareQuadrant(int players, int width, int height, ViewportPx& out) {
  if (std::clamp(players, 1, 4) != 3) return false;
  out = {width / 2, height / 2, width - width / 2, height - height / 2};
  return true;
}

}  // namespace redline
