#include "sim/ai/line_position.h"

#include <cmath>

namespace redline {

LinePosition locateOnLine(const Centerline& c, int index, const Vec3& position) {
  LinePosition p;
  p.index = index;
  p.here = static_cast<std::size_t>(c.wrap(index));
  p.lateral_m = c.lateralOffset(index, position);
  p.spacing_m = c.length() / c.size();
  return p;
}

int pointsIn(const LinePosition& at, double distance_m) {
  return static_cast<int>(std::lround(distance_m / at.spacing_m));
}

}  // namespace redline
