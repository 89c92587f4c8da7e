#include "sim/vehicle/body_outline.h"

#include <algorithm>

namespace redline {

BodyOutline BodyOutline::scaledTo(double from_length_m, double from_width_m, double from_height_m,
                                  double length_m, double width_m, double height_m) const {
  const double sl = length_m / from_length_m, sw = width_m / from_width_m, sh = height_m / from_height_m;
  BodyOutline o = *this;
  o.front_axle_from_nose_m *= sl;
  for (BodyStation& s : o.body) {
    s.from_nose_m *= sl;
    s.bottom_m *= sh;
    s.top_m *= sh;
    s.half_width_m *= sw;
  }
  for (CabinStation& s : o.cabin) {
    s.from_nose_m *= sl;
    s.roof_m *= sh;
    s.base_half_width_m *= sw;
    s.roof_half_width_m *= sw;
  }
  return o;
}

double BodyOutline::topAt(double from_nose_m) const {
  if (body.empty()) return 0;
  if (from_nose_m <= body.front().from_nose_m) return body.front().top_m;
  for (std::size_t i = 1; i < body.size(); ++i) {
    const BodyStation &a = body[i - 1], &b = body[i];
    if (from_nose_m <= b.from_nose_m) {
      const double span = b.from_nose_m - a.from_nose_m;
      const double f = span > 0 ? (from_nose_m - a.from_nose_m) / span : 1.0;
      return a.top_m + f * (b.top_m - a.top_m);
    }
  }
  return body.back().top_m;
}

}  // namespace redline
