#include "assets/car_body_mesh.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <unordered_map>
#include <utility>

namespace redline {

namespace {

using Colour = VertexColour;

/// What a quad of the body is: its colour, its lamp, and whether it is glass.
enum class Part : std::uint8_t { Paint, Under, Sill, Grille, Chrome, Blade, Trim, Head, Tail, Reverse, Glass, Count };

struct PartLook {
  Colour colour;
  CarLamp lamp;
};

constexpr std::array<PartLook, static_cast<std::size_t>(Part::Count)> kLook{{
    {kCarPaint, CarLamp::None},
    {{0.035f, 0.035f, 0.04f}, CarLamp::None},  // Under: the floor, the wheel wells, the diffuser.
    {{0.09f, 0.09f, 0.10f}, CarLamp::None},    // Sill: the lower edge's black trim.
    {{0.03f, 0.03f, 0.035f}, CarLamp::None},   // Grille: the singleframe's and the intakes' mesh.
    {{0.70f, 0.71f, 0.73f}, CarLamp::None},    // Chrome: the singleframe's surround.
    {{0.60f, 0.61f, 0.64f}, CarLamp::None},    // Blade: the silver side blade behind the door.
    {{0.05f, 0.05f, 0.055f}, CarLamp::None},   // Trim: the window frames.
    {{0.92f, 0.93f, 0.95f}, CarLamp::Head},    // Headlight: its clear cover over the LED strip.
    {{0.42f, 0.01f, 0.02f}, CarLamp::Tail},    // Tail light: a deeper red than the paint, lit.
    {{0.55f, 0.55f, 0.57f}, CarLamp::Reverse}, // Reverse light, in the tail light's inboard end.
    {{0.10f, 0.14f, 0.18f}, CarLamp::None},    // Glass (its own mesh, blended).
}};

/// A smooth profile through knots (t ascending): monotone cubic Hermite (Fritsch and Carlson
/// 1980), so that it never overshoots between knots (a bump where the R8 has none).
class Profile {
 public:
  Profile(std::vector<std::array<double, 2>> knots) : k_(std::move(knots)) {
    const std::size_t n = k_.size();
    std::vector<double> d(n - 1);
    for (std::size_t i = 0; i + 1 < n; ++i) d[i] = (k_[i + 1][1] - k_[i][1]) / (k_[i + 1][0] - k_[i][0]);
    m_.assign(n, 0.0);
    m_[0] = d[0];
    m_[n - 1] = d[n - 2];
    for (std::size_t i = 1; i + 1 < n; ++i) m_[i] = d[i - 1] * d[i] <= 0 ? 0.0 : 0.5 * (d[i - 1] + d[i]);
    for (std::size_t i = 0; i + 1 < n; ++i) {
      if (d[i] == 0) {
        m_[i] = m_[i + 1] = 0;
        continue;
      }
      // Tangents limited to 3× the secant keep the segment monotone.
      const double a = m_[i] / d[i], b = m_[i + 1] / d[i];
      const double s = a * a + b * b;
      if (s > 9) {
        const double tau = 3 / std::sqrt(s);
        m_[i] = tau * a * d[i];
        m_[i + 1] = tau * b * d[i];
      }
    }
  }
  [[nodiscard]] double operator()(double t) const {
    if (t <= k_.front()[0]) return k_.front()[1];
    if (t >= k_.back()[0]) return k_.back()[1];
    std::size_t i = 1;
    while (t > k_[i][0]) ++i;
    const double h = k_[i][0] - k_[i - 1][0], s = (t - k_[i - 1][0]) / h;
    const double s2 = s * s, s3 = s2 * s;
    return (2 * s3 - 3 * s2 + 1) * k_[i - 1][1] + (s3 - 2 * s2 + s) * h * m_[i - 1] + (-2 * s3 + 3 * s2) * k_[i][1] +
           (s3 - s2) * h * m_[i];
  }

 private:
  std::vector<std::array<double, 2>> k_;
  std::vector<double> m_;
};

/// Uniform Catmull-Rom between p1 and p2 at s in 0..1.
std::array<double, 2> catmullRom(const std::array<double, 2>& p0, const std::array<double, 2>& p1,
                                 const std::array<double, 2>& p2, const std::array<double, 2>& p3, double s) {
  std::array<double, 2> r{};
  for (std::size_t k = 0; k < 2; ++k) {
    r[k] = 0.5 * (2 * p1[k] + (-p0[k] + p2[k]) * s + (2 * p0[k] - 5 * p1[k] + 4 * p2[k] - p3[k]) * s * s +
                  (-p0[k] + 3 * p1[k] - 3 * p2[k] + p3[k]) * s * s * s);
  }
  return r;
}

/// Sample counts of one level: stations along the car; round the right half of the section: the
/// floor, the wheel well's inner wall, the four spans of the side (sill, hips, shoulder, belt),
/// the cap (greenhouse or hood) to the centre line.
struct Density {
  int stations, floor, wall;
  std::array<int, 4> side;
  int cap, ellipsoid;
  int ends;  ///< Of the stations, those rounding off each end (evenly in the shrink, below).
};
constexpr std::array<Density, kCarLevels> kDensity{{
    {140, 10, 2, {6, 6, 6, 4}, 20, 16, 14},
    {70, 5, 1, {3, 3, 3, 2}, 10, 8, 7},
    {36, 3, 1, {2, 2, 2, 1}, 5, 6, 4},
}};

/// Where a ring point lies on its section, for choosing its quad's part.
enum class Span : std::uint8_t { Floor, Wall, Side, Cap };

struct GridPoint {
  Vec3 p;         ///< Where it is drawn (m, car frame).
  double x_frac;  ///< |x| ÷ the section's half width before the ends are rounded.
  double z_up;    ///< Height above the ground (m).
  double phi;     ///< Along the cap, 0 at the belt to 1 at the centre line; −1 off the cap.
  double rise;    ///< How far a wheel arch lifts the section's floor (m).
  double k;       ///< How far the section is shrunk towards its middle at the ends: 1 none.
  double theta;   ///< Its angle round the section's middle from the side (+90° the top) (rad).
  Span span;
};

/// Adds closed meshes to a level, one vertex per (key, part) so a part's quads share theirs.
class Emitter {
 public:
  explicit Emitter(CarBodyLevel& out) : out_(out) {}
  std::uint32_t vertex(std::size_t key, Part part, const Vec3& p) {
    auto& slot = index_[{key, part}];
    if (slot != 0) return slot - 1;
    TriangleMesh& m = part == Part::Glass ? out_.glass : out_.body;
    const auto i = static_cast<std::uint32_t>(m.vertices.size());
    m.vertices.push_back(p);
    m.colours.push_back(kLook[static_cast<std::size_t>(part)].colour);
    if (part != Part::Glass) out_.lamps.push_back(kLook[static_cast<std::size_t>(part)].lamp);
    slot = i + 1;
    return i;
  }
  void triangle(Part part, std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    (part == Part::Glass ? out_.glass : out_.body).triangles.push_back({a, b, c});
  }
  /// A new key space (each closed piece its own).
  std::size_t fresh(std::size_t count) {
    const std::size_t base = next_;
    next_ += count;
    return base;
  }

 private:
  struct KeyHash {
    std::size_t operator()(const std::pair<std::size_t, Part>& k) const {
      return k.first * 16 + static_cast<std::size_t>(k.second);
    }
  };
  CarBodyLevel& out_;
  std::unordered_map<std::pair<std::size_t, Part>, std::uint32_t, KeyHash> index_;
  std::size_t next_ = 0;
};

/// A closed ellipsoid about `c` with semi-axes `r` (m), latitude rings along y: `n` rings, 2n
/// points round each.
void ellipsoid(Emitter& e, const Vec3& c, const Vec3& r, int n, Part part) {
  const int around = 2 * n;
  const std::size_t base = e.fresh(static_cast<std::size_t>((n + 1) * around));
  const auto at = [&](int i, int j) {
    const double th = std::numbers::pi * i / n, ph = 2 * std::numbers::pi * j / around;
    const Vec3 p{c.x + r.x * std::sin(th) * std::cos(ph), c.y + r.y * std::cos(th), c.z + r.z * std::sin(th) * std::sin(ph)};
    // The poles are one vertex each.
    const std::size_t key = i == 0 ? base : i == n ? base + 1 : base + static_cast<std::size_t>(i * around + j);
    return e.vertex(key, part, p);
  };
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < around; ++j) {
      const int k = (j + 1) % around;
      const std::uint32_t a = at(i, j), b = at(i + 1, j), cc = at(i + 1, k), d = at(i, k);
      // From +y (θ = 0) towards −y, φ round from +x to +z: (d − a) × (b − a) points out.
      if (i > 0) e.triangle(part, a, d, b);
      if (i + 1 < n) e.triangle(part, d, cc, b);
    }
  }
}

/// A closed tube along y from y0 to y1 (y1 < y0: it points back), radius r round (x, z), its
/// back end dark (the pipe's bore).
void tailpipe(Emitter& e, double x, double y0, double y1, double z, double r, int seg) {
  const std::size_t base = e.fresh(static_cast<std::size_t>(2 * seg + 2));
  const auto ring = [&](int end, int j, Part part) {
    const double a = 2 * std::numbers::pi * j / seg;
    return e.vertex(base + static_cast<std::size_t>(end * seg + j), part,
                    {x + r * std::cos(a), end == 0 ? y0 : y1, z + r * std::sin(a)});
  };
  const std::uint32_t front = e.vertex(base + 2 * static_cast<std::size_t>(seg), Part::Chrome, {x, y0, z});
  const std::uint32_t back = e.vertex(base + 2 * static_cast<std::size_t>(seg) + 1, Part::Under, {x, y1, z});
  for (int j = 0; j < seg; ++j) {
    const int k = (j + 1) % seg;
    // Round (x, z) from +x to +z is a turn about −y: the side's outward normal is (b − a) × (d − a).
    const std::uint32_t a = ring(0, j, Part::Chrome), b = ring(1, j, Part::Chrome), c = ring(1, k, Part::Chrome),
                        d = ring(0, k, Part::Chrome);
    e.triangle(Part::Chrome, a, c, b);
    e.triangle(Part::Chrome, a, d, c);
    e.triangle(Part::Chrome, front, ring(0, k, Part::Chrome), ring(0, j, Part::Chrome));
    e.triangle(Part::Under, back, ring(1, j, Part::Under), ring(1, k, Part::Under));
  }
}

}  // namespace

CarBodyLevel buildCarBody(const CarSettings& car, int level) {
  const Density& dn = kDensity[static_cast<std::size_t>(std::clamp(level, 0, kCarLevels - 1))];
  const ChassisSettings& c = car.chassis;
  const double ground = -c.cg_height_m;
  const double front_axle = c.cgToFrontAxleM();
  const double rear_axle = -c.cgToRearAxleM();
  // The R8's overhangs split what the wheelbase leaves of the length: about 56 % in front.
  const double overhang = std::max(0.4, c.body_length_m - c.wheelbase_m);
  const double nose = front_axle + 0.56 * overhang;
  const double length = c.body_length_m;
  const double half_w = 0.5 * c.body_width_m;
  // Heights were read off the R8 (1.252 m high, floor 0.12 m up); another car scales them.
  const double sh = c.body_height_m / 1.252;
  const double floor_k = c.ground_clearance_m / 0.12;

  // Profiles against t, 0 at the nose to 1 at the tail. zs: the shoulder (the side's top: the
  // fenders, the belt line, the haunches); zr: the top on the centre line (hood, windscreen, roof,
  // engine cover, deck); zb: the floor (the splitter and the diffuser rise at the ends); w: the
  // half width as a share of the body's; g: how far the greenhouse is set in from the shoulder.
  const Profile zs({{0.0, 0.54}, {0.03, 0.61}, {0.10, 0.69}, {0.20, 0.79}, {0.25, 0.81}, {0.30, 0.86}, {0.36, 0.93},
                    {0.50, 0.95}, {0.62, 0.965}, {0.75, 0.995}, {0.85, 1.0}, {0.95, 0.985}, {1.0, 0.93}});
  const Profile zr({{0.0, 0.56}, {0.03, 0.62}, {0.10, 0.68}, {0.20, 0.76}, {0.25, 0.79}, {0.293, 0.90}, {0.39, 1.09},
                    {0.485, 1.24}, {0.54, 1.252}, {0.62, 1.23}, {0.72, 1.15}, {0.82, 1.07}, {0.90, 1.025},
                    {0.96, 1.015}, {1.0, 0.97}});
  const Profile zb({{0.0, 0.20}, {0.05, 0.15}, {0.12, 0.125}, {0.2, 0.12}, {0.90, 0.12}, {0.93, 0.16}, {0.97, 0.26},
                    {1.0, 0.32}});
  const Profile wp({{0.0, 0.84}, {0.04, 0.93}, {0.12, 0.975}, {0.22, 1.0}, {0.33, 0.985}, {0.47, 0.965},
                    {0.62, 0.985}, {0.78, 1.0}, {0.90, 0.995}, {0.97, 0.96}, {1.0, 0.92}});
  const Profile gp({{0.0, 0.0}, {0.27, 0.0}, {0.305, 1.0}, {0.66, 1.0}, {0.75, 0.9}, {0.88, 0.65}, {0.96, 0.3},
                    {1.0, 0.2}});

  // Wheel arches: 10 % larger than the tire round its centre, open below it.
  const auto arch_top = [&](double y) {
    double top = 0;
    for (const auto& [axle, wheel] : {std::pair{front_axle, &car.front_wheel}, std::pair{rear_axle, &car.rear_wheel}}) {
      const double r = wheel->rolling_radius_m / 0.98, ra = 1.10 * r, dy = y - axle;
      if (std::abs(dy) < ra) top = std::max(top, r + std::sqrt(ra * ra - dy * dy));
    }
    return top;  // Above the ground (m); 0 away from the wheels.
  };

  const int half = dn.floor + dn.wall + dn.side[0] + dn.side[1] + dn.side[2] + dn.side[3] + dn.cap;
  const int around = 2 * half;
  const int n = dn.stations;
  std::vector<GridPoint> grid(static_cast<std::size_t>((n + 1) * around));
  std::vector<double> ts(static_cast<std::size_t>(n + 1)), ks(static_cast<std::size_t>(n + 1), 1.0);
  // Nose and tail rounded off over their last few centimetres: the section shrinks towards its
  // middle by k = k0 + (1 − k0)·(1 − u^p)^(1/p), u from 0 where the rounding starts to 1 at the
  // end (a superellipse in the side and plan views). Those stations are spaced evenly in k, so
  // that the end faces have even rings; the rest are closer together near the ends, where the
  // fenders and the haunches curve most: t = s − a·sin(2πs)/(2π), dt/ds = 1 − a·cos(2πs).
  const double te_nose = 0.06, te_tail = 0.04, k0 = 0.08, pk = 2.5;
  const int mid = n - 2 * dn.ends;
  for (int i = 0; i <= n; ++i) {
    double t = 0, k = 1;
    if (i < dn.ends || i > n - dn.ends) {
      const int m = i < dn.ends ? i : n - i;  // 0 at the tip.
      const double f = static_cast<double>(m) / dn.ends;
      k = k0 + (1 - k0) * f;
      const double u = std::pow(1 - std::pow(f, pk), 1 / pk);
      t = i < dn.ends ? te_nose * (1 - u) : 1 - te_tail * (1 - u);
    } else {
      const double s = static_cast<double>(i - dn.ends) / mid;
      t = te_nose + (1 - te_nose - te_tail) * (s - 0.5 * std::sin(2 * std::numbers::pi * s) / (2 * std::numbers::pi));
    }
    ts[static_cast<std::size_t>(i)] = t;
    ks[static_cast<std::size_t>(i)] = k;
    const double y = nose - t * length;
    const double w = half_w * wp(t);
    const double floor = floor_k * zb(t);
    const double rise = std::max(0.0, arch_top(y) - floor);
    const double lifted = floor + rise;
    const double shoulder = std::max(sh * zs(t), lifted + 0.06);
    const double top = sh * zr(t);
    const double g = gp(t);
    // The right half of the section, (x, height above the ground).
    using P = std::array<double, 2>;
    const P p0{0, floor}, p1{0.64 * w, floor}, p1b{0.66 * w, lifted + 0.02};
    const double span = shoulder - (lifted + 0.02);
    const P p2{0.96 * w, lifted + 0.02 + 0.22 * span}, p3{w, lifted + 0.02 + 0.55 * span},
        p4{0.975 * w, lifted + 0.02 + 0.85 * span}, p5{w * (0.93 - 0.15 * g), shoulder};
    const std::array<P, 7> side{P{2 * p1b[0] - p2[0], 2 * p1b[1] - p2[1]}, p1b, p2, p3, p4, p5,
                                P{2 * p5[0] - p4[0], 2 * p5[1] - p4[1]}};
    // The cap: a superellipse from the belt (p5) to the centre line, squarer over the cabin
    // (steep side glass under a flat roof) than over the hood.
    const double expo = 2.0 + 1.0 * g;
    // Nose and tail rounded off over their last few centimetres: the section shrinks towards its
    // middle as a superellipse of exponent 2.5 in the side and plan views.
    const double zc = 0.5 * (floor + std::max(top, shoulder));

    std::vector<GridPoint> right;
    right.reserve(static_cast<std::size_t>(half + 1));
    const auto put = [&](const P& q, Span sp, double phi) {
      right.push_back({Vec3{q[0], y, q[1]}, q[0] / w, q[1], phi, rise, k, std::atan2(q[1] - zc, q[0]), sp});
    };
    for (int f = 0; f < dn.floor; ++f) {
      const double a = static_cast<double>(f) / dn.floor;
      put({p0[0] + a * (p1[0] - p0[0]), floor}, Span::Floor, -1);
    }
    for (int f = 0; f < dn.wall; ++f) {
      const double a = static_cast<double>(f) / dn.wall;
      put({p1[0] + a * (p1b[0] - p1[0]), p1[1] + a * (p1b[1] - p1[1])}, Span::Wall, -1);
    }
    for (std::size_t sp = 0; sp < 4; ++sp) {
      for (int f = 0; f < dn.side[sp]; ++f) {
        put(catmullRom(side[sp], side[sp + 1], side[sp + 2], side[sp + 3], static_cast<double>(f) / dn.side[sp]),
            Span::Side, -1);
      }
    }
    for (int f = 0; f <= dn.cap; ++f) {
      const double phi = static_cast<double>(f) / dn.cap;
      const double a = 0.5 * std::numbers::pi * phi;
      const double cx = std::pow(std::cos(a), 2 / expo), sz = std::pow(std::sin(a), 2 / expo);
      put({p5[0] * cx, shoulder + (top - shoulder) * sz}, Span::Cap, phi);
    }
    // The whole ring: up the right side from the floor's middle, over the top, down the left.
    for (int j = 0; j < around; ++j) {
      GridPoint gpnt = right[static_cast<std::size_t>(j <= half ? j : around - j)];
      if (j > half) gpnt.p.x = -gpnt.p.x;
      gpnt.p = {gpnt.p.x * k, y, ground + zc + (gpnt.p.z - zc) * k};
      // The parts are laid out on the rounded surface (the lamps and grilles on the nose's and
      // tail's faces, not squeezed into their middles).
      gpnt.x_frac *= k;
      gpnt.z_up = gpnt.p.z - ground;
      grid[static_cast<std::size_t>(i * around + j)] = gpnt;
    }
  }

  // Which part a quad is, from its corners' mean place on the section (before rounding).
  const auto part_of = [&](double t, const GridPoint& a, const GridPoint& b, const GridPoint& cc, const GridPoint& d) {
    const double xf = 0.25 * (a.x_frac + b.x_frac + cc.x_frac + d.x_frac);
    const double z = 0.25 * (a.z_up + b.z_up + cc.z_up + d.z_up) / sh;  // On the R8's scale.
    const double rise = std::max({a.rise, b.rise, cc.rise, d.rise});
    const bool cap = a.span == Span::Cap && b.span == Span::Cap && cc.span == Span::Cap && d.span == Span::Cap;
    const double phi = cap ? 0.25 * (a.phi + b.phi + cc.phi + d.phi) : -1;
    const Span sp = std::max({a.span, b.span, cc.span, d.span});
    if (sp == Span::Floor || sp == Span::Wall) return Part::Under;
    if (sp == Span::Side && rise > 0.05 && z < (rise + floor_k * 0.12) / sh + 0.06) return Part::Under;
    // The end faces are laid out round their middles (in the rings the rounding makes): the
    // lamps a band round the upper corners, the grilles the middle.
    const double k = std::min({a.k, b.k, cc.k, d.k});
    const double th = 0.25 * (a.theta + b.theta + cc.theta + d.theta) * 180 / std::numbers::pi;
    if (t < 0.5) {
      if (k < 1 && k >= 0.72 && th > 10 && th < 40) return Part::Head;
      if (k == 1 && t < 0.10 && th > 18 && th < 34 && xf > 0.5) return Part::Head;  // Over the fenders.
      if (k < 0.50) return Part::Grille;  // The singleframe.
      if (k < 0.56) return Part::Chrome;  // Its surround.
      if (k < 0.9 && th < -25) return Part::Grille;  // The intakes below the lamps.
    } else {
      if (k >= 0.56 && k < 0.86 && th > 4 && th < 50) return th > 44 ? Part::Reverse : Part::Tail;
      if (k < 0.46 && th > -20) return Part::Grille;  // The rear grille.
      if (k < 0.9 && th <= -20) return Part::Under;   // The diffuser.
    }
    if (t > 0.93 && z < 0.40) return Part::Under;  // The diffuser.
    if (sp == Span::Side && z < 0.19) return Part::Sill;
    if (sp == Span::Side && xf > 0.9) {
      if (t > 0.575 && t < 0.625 && z > 0.18 && z < 0.78) return Part::Blade;
      if (t > 0.625 && t < 0.68 && z > 0.38 && z < 0.72) return Part::Grille;  // The intake behind it.
    }
    if (cap && t > 0.30 && t < 0.605) {
      if (phi < 0.03) return Part::Paint;                      // The belt.
      if (phi < 0.40) return t > 0.33 ? Part::Glass : Part::Trim;  // Side windows; the A-pillar's foot.
      if (phi < 0.46) return Part::Trim;                       // The windows' top frame, the A-pillars.
      if (t < 0.478) return Part::Glass;                       // The windscreen.
      return Part::Paint;                                      // The roof.
    }
    if (cap && t > 0.66 && t < 0.86 && phi > 0.55) return Part::Glass;  // Over the engine.
    return Part::Paint;
  };

  CarBodyLevel out;
  Emitter e(out);
  const std::size_t base = e.fresh(grid.size() + 2);
  const auto vert = [&](int i, int j, Part part) {
    const std::size_t at = static_cast<std::size_t>(i * around + (j % around));
    return e.vertex(base + at, part, grid[at].p);
  };
  for (int i = 0; i < n; ++i) {
    const double t = 0.5 * (ts[static_cast<std::size_t>(i)] + ts[static_cast<std::size_t>(i + 1)]);
    for (int j = 0; j < around; ++j) {
      const auto g = [&](int ii, int jj) { return grid[static_cast<std::size_t>(ii * around + (jj % around))]; };
      const Part part = part_of(t, g(i, j), g(i + 1, j), g(i + 1, j + 1), g(i, j + 1));
      // i runs nose to tail (−y), j up the right side (+z there): (d − a) × (b − a) points out.
      const std::uint32_t a = vert(i, j, part), b = vert(i + 1, j, part), cc = vert(i + 1, j + 1, part),
                          d = vert(i, j + 1, part);
      e.triangle(part, a, d, cc);
      e.triangle(part, a, cc, b);
    }
  }
  // The end caps: fans from each end ring's middle.
  for (const int i : {0, n}) {
    Vec3 centre{};
    for (int j = 0; j < around; ++j) {
      const Vec3& p = grid[static_cast<std::size_t>(i * around + j)].p;
      centre = {centre.x + p.x / around, centre.y + p.y / around, centre.z + p.z / around};
    }
    const double t = i == 0 ? 0.0 : 1.0;
    for (int j = 0; j < around; ++j) {
      const auto& a = grid[static_cast<std::size_t>(i * around + j)];
      const auto& b = grid[static_cast<std::size_t>(i * around + (j + 1) % around)];
      const Part part = part_of(t, a, b, b, a);
      const std::uint32_t m = e.vertex(base + grid.size() + (i == 0 ? 0 : 1), part, centre);
      // The ring runs counter-clockwise in (x, z), a turn about −y: the tail's fan faces −y.
      if (i == 0) {
        e.triangle(part, m, vert(i, j + 1, part), vert(i, j, part));
      } else {
        e.triangle(part, m, vert(i, j, part), vert(i, j + 1, part));
      }
    }
  }

  // The mirrors on their stalks at the A-pillars' feet, and the tailpipes, two each side low in
  // the rear's grille.
  for (const double side : {1.0, -1.0}) {
    const double t = 0.335, y = nose - t * length;
    const double w = half_w * wp(t), z = ground + sh * 0.97;
    // The heads reach the width with mirrors where the car file gives it (the spec's), else 6 cm
    // past the body.
    const double tip = car.spec.width_m > c.body_width_m ? 0.5 * car.spec.width_m : w + 0.06;
    ellipsoid(e, {side * (tip - 0.075), y, z}, {0.075, 0.06, 0.05}, dn.ellipsoid, Part::Paint);
    ellipsoid(e, {side * (tip - 0.16), y + 0.01, z - 0.03}, {0.07, 0.03, 0.018}, dn.ellipsoid / 2 + 2, Part::Trim);
    const double tail = nose - length;
    for (const double dx : {0.0, 0.09}) {
      tailpipe(e, side * (0.58 * half_w + dx), tail + 0.12, tail - 0.03, ground + sh * 0.36, 0.04,
               2 * dn.ellipsoid);
    }
  }
  return out;
}

}  // namespace redline
