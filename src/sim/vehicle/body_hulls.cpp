#include "sim/vehicle/body_hulls.h"

#include <algorithm>

namespace redline {
namespace {

// A car's side is not a vertical wall: seen from the front, the body is widest at its shoulder
// (the R8's door and side blade, a little above the wheel centres), the sill tucks in below it and
// the door leans in (tumblehome) up to the window line. That is what meets a wall: with vertical
// sides a flat wall touches the side's bottom or top edge, whichever a fraction of a degree of
// roll brings nearer, and the impulse (over 20 kN·s at 245 km/h) acts 0.2 m below or 0.5 m above
// the centre of mass, rolling the car; on the shoulder it acts near the centre of mass.
// Estimates read off the R8's front and rear views (as the outline is): the shoulder 55 % of the
// way from the floor to the belt line, the sill 4 cm in, the belt line 6 cm in.
constexpr double kShoulderFraction = 0.55;
constexpr double kSillTuckM = 0.04;
constexpr double kBeltTumblehomeM = 0.06;

}  // namespace

double noseAheadOfCgM(const ChassisSettings& c) { return c.cgToFrontAxleM() + c.outline.front_axle_from_nose_m; }

BodyHulls bodyHulls(const ChassisSettings& c, double com_height_m, double margin_m) {
  BodyHulls h;
  const BodyOutline& o = c.outline;
  const double nose_y = noseAheadOfCgM(c);
  // The floor of the collision body stays above the car's real floor: full bump travel with the
  // nose pitched under braking and the body rolled in a corner brings the floor's corners within
  // a few centimetres of the road, and a corner touching a triangle mesh at speed gets a launching
  // impulse. A scraping splitter is not what this body is for; walls and other cars are.
  const double floor_m = c.ground_clearance_m + kFloorMarginM;
  // A section's corners, inset by the margin; `y_inset` moves the section inwards along the car
  // (at the nose and the tail, where the section is an end face of the body).
  const auto section = [&](double from_nose, double y_inset, double bottom, double top, double bottom_hw,
                           double top_hw, std::vector<Vec3>& out) {
    const double y = nose_y - from_nose + y_inset;
    const double zb = bottom + margin_m - com_height_m;
    const double zt = std::max(top - margin_m, bottom + 2 * margin_m) - com_height_m;
    const double xb = std::max(bottom_hw - margin_m, 0.5 * margin_m);
    const double xt = std::max(top_hw - margin_m, 0.5 * margin_m);
    out.push_back({-xb, y, zb});
    out.push_back({xb, y, zb});
    out.push_back({-xt, y, zt});
    out.push_back({xt, y, zt});
  };
  const auto inset = [&](std::size_t i, std::size_t n) {
    return i == 0 ? -margin_m : (i + 1 == n ? margin_m : 0.0);
  };
  for (std::size_t i = 1; i < o.body.size(); ++i) {
    std::vector<Vec3> piece;
    for (std::size_t k : {i - 1, i}) {
      const BodyStation& s = o.body[k];
      // Two trapezoids meeting at the shoulder: the sill below it, the tumblehome above. Their
      // corners go into one hull, so the shoulder is the piece's widest line.
      const double bottom = std::max(s.bottom_m, floor_m);
      const double shoulder = bottom + kShoulderFraction * (s.top_m - bottom);
      const double tuck = std::min(kSillTuckM, 0.25 * s.half_width_m);
      const double home = std::min(kBeltTumblehomeM, 0.25 * s.half_width_m);
      section(s.from_nose_m, inset(k, o.body.size()), bottom, shoulder, s.half_width_m - tuck, s.half_width_m,
              piece);
      section(s.from_nose_m, inset(k, o.body.size()), shoulder, s.top_m, s.half_width_m, s.half_width_m - home,
              piece);
    }
    h.pieces.push_back(std::move(piece));
  }
  h.lower_pieces = h.pieces.size();
  for (std::size_t i = 1; i < o.cabin.size(); ++i) {
    std::vector<Vec3> piece;
    for (std::size_t k : {i - 1, i}) {
      const CabinStation& s = o.cabin[k];
      // Its base a few centimetres down inside the lower body, so that no groove opens between
      // the two at the belt line once Bullet's margin rounds both edges.
      const double base = o.topAt(s.from_nose_m) - 0.05;
      section(s.from_nose_m, inset(k, o.cabin.size()), base, s.roof_m, s.base_half_width_m, s.roof_half_width_m,
              piece);
    }
    h.pieces.push_back(std::move(piece));
  }
  return h;
}

}  // namespace redline
