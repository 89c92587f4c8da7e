#pragma once
// Where on the screen the frame can hold anything but sky, by columns: the smoothing pass runs
// only below each column band's skyline, and the sky above is written by a clear. On llvmpipe
// the smoothing pass is a third of the frame and at the default view about a third of its
// pixels are open sky, where it can only copy the clear colour.
//
// Conservative: every box added (a drawn chunk's part, the car) raises the bands its screen
// rectangle spans to its top, two pixels more for the smoothing's neighbour taps; a box reaching
// behind the eye counts by its part in front of the near plane.

#include <vector>

#include "render/frustum.h"
#include "render/mat4.h"

namespace redline {

class Skyline {
 public:
  explicit Skyline(int bands = 16);

  /// Starts a frame of `width`×`height` pixels: every band empty (all sky).
  void begin(const Mat4& view_projection, int width, int height);
  void addBox(const Aabb& box);
  /// A rectangle of pixels [x0, x1) × [y0, y1), y up from the bottom.
  void addRect(int x0, int y0, int x1, int y1);

  [[nodiscard]] int bands() const { return static_cast<int>(top_.size()); }
  /// Pixel rows [0, top) of band `b` may hold geometry; above is sky.
  [[nodiscard]] int top(int band) const { return top_[static_cast<std::size_t>(band)]; }
  /// Columns [x0, x1) of band `b`.
  [[nodiscard]] int bandX0(int band) const { return band * width_ / bands(); }
  [[nodiscard]] int bandX1(int band) const { return (band + 1) * width_ / bands(); }

 private:
  Mat4 view_projection_;
  int width_ = 0, height_ = 0;
  std::vector<int> top_;
};

}  // namespace redline
