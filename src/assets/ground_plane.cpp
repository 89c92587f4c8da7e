#include "assets/ground_plane.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include "assets/polygon_triangulation.h"

namespace redline {

namespace {

struct Cell {
  double x0, y0, x1, y1;  ///< (m)

  [[nodiscard]] bool inside(Point2 p) const { return p.x > x0 && p.x < x1 && p.y > y0 && p.y < y1; }
};

// The cell's sides, in the order a walk round it counter-clockwise meets them from (x0, y0).
enum class Side { Bottom, Right, Top, Left };

// A road edge's run through a cell, with the ground on its left: in at one side, out at another.
struct Chain {
  std::vector<Point2> points;
  double in_at = 0;   ///< Where it comes in, as the distance round the cell from (x0, y0) (m).
  double out_at = 0;  ///< Where it goes out.
};

// `v` moved a millimetre off the grid's lines where it lies within a micrometre of one, so that
// every corner of a road edge is plainly inside a cell or outside it.
double offGrid(double v, double cell_m) {
  const double r = v - cell_m * std::round(v / cell_m);
  if (std::fabs(r) >= 1e-6) return v;
  return cell_m * std::round(v / cell_m) + (r < 0 ? -1e-3 : 1e-3);
}

// An edge of the hole: the points `left_m` to the left of the centre, as a closed loop turned so
// that the ground lies on its left (the left edge forward, the right edge backward).
// One edge of the hole, `side` +1 left or -1 right, the left edge in driving order and the right
// reversed (both counter-clockwise round the hole's side of them).
std::vector<Point2> edgeLoop(const Centerline& line, const GroundPlaneSettings& s, double side, double cell_m) {
  std::vector<Point2> loop;
  loop.reserve(static_cast<std::size_t>(line.size()));
  for (int i = 0; i < line.size(); ++i) {
    const CenterlinePoint& p = line[side > 0 ? i : line.size() - 1 - i];
    const double left_m = side * (s.hole_follows_road ? p.half_width_m - s.hole_inset_m : s.hole_half_width_m);
    loop.push_back({offGrid(p.position.x + p.left.x * left_m, cell_m), offGrid(p.position.y + p.left.y * left_m, cell_m)});
  }
  return loop;
}

// Where segment pq meets the line x = `x` or y = `y` of a side. From the segment and the line
// alone, so that the two cells either side of the line put the very same point there; clamped
// along the side, where rounding near a corner could take it a hair past the end.
Point2 onSide(Point2 p, Point2 q, Side side, const Cell& c) {
  if (side == Side::Left || side == Side::Right) {
    const double x = side == Side::Left ? c.x0 : c.x1;
    return {x, std::clamp(p.y + (x - p.x) * (q.y - p.y) / (q.x - p.x), c.y0, c.y1)};
  }
  const double y = side == Side::Bottom ? c.y0 : c.y1;
  return {std::clamp(p.x + (y - p.y) * (q.x - p.x) / (q.y - p.y), c.x0, c.x1), y};
}

// The distance round the cell, counter-clockwise from (x0, y0), of point `p` on `side` (m).
double around(Point2 p, Side side, const Cell& c) {
  const double w = c.x1 - c.x0;
  switch (side) {
    case Side::Bottom: return p.x - c.x0;
    case Side::Right: return w + (p.y - c.y0);
    case Side::Top: return 2 * w + (c.x1 - p.x);
    case Side::Left: return 3 * w + (c.y1 - p.y);
  }
  return 0;
}

// Liang–Barsky: the part of segment pq inside the cell, as parameters along it and the sides it
// comes in and goes out by; nothing when it misses the cell.
struct Clip {
  double t_in = 0, t_out = 1;
  Side in{}, out{};
};

bool clip(Point2 p, Point2 q, const Cell& c, Clip& k) {
  k = Clip{};
  const auto axis = [&](double from, double delta, double low, double high, Side low_side, Side high_side) {
    if (delta == 0) return from > low && from < high;
    double ta = (low - from) / delta, tb = (high - from) / delta;
    Side sa = low_side, sb = high_side;
    if (delta < 0) std::swap(ta, tb), std::swap(sa, sb);
    if (ta > k.t_in) k.t_in = ta, k.in = sa;
    if (tb < k.t_out) k.t_out = tb, k.out = sb;
    return true;
  };
  if (!axis(p.x, q.x - p.x, c.x0, c.x1, Side::Left, Side::Right)) return false;
  if (!axis(p.y, q.y - p.y, c.y0, c.y1, Side::Bottom, Side::Top)) return false;
  return k.t_in < k.t_out;
}

// Which of a loop's edges (edge e runs from point e to point e + 1) may touch each cell of the
// grid: every edge whose bounding box, widened by a cell each way against rounding, overlaps the
// cell. An edge not listed for a cell lies wholly to one side of it, which chainsThrough skips
// anyway, so that walking the listed edges alone gives the very same runs — in time that grows
// with the edges near the cell, not with the whole loop for each of the grid's cells (a track
// 100 km across has 1.5 million of them).
struct EdgeIndex {
  std::vector<std::uint32_t> first;  ///< Per cell (j * nx + i), where its edges start in `edges`.
  std::vector<std::uint32_t> edges;  ///< Edge numbers, ascending within each cell.
};

EdgeIndex indexEdges(const std::vector<Point2>& loop, double x0, double y0, double cell, int nx, int ny) {
  const std::size_t n = loop.size();
  const auto span = [&](double lo, double hi, double origin, int count) {
    const int a = static_cast<int>(std::floor((lo - origin) / cell)) - 1;
    const int b = static_cast<int>(std::floor((hi - origin) / cell)) + 1;
    return std::pair{std::clamp(a, 0, count - 1), std::clamp(b, 0, count - 1)};
  };
  std::vector<std::uint32_t> count(static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny) + 1, 0);
  const auto each = [&](auto&& visit) {
    for (std::size_t e = 0; e < n; ++e) {
      const Point2 p = loop[e], q = loop[(e + 1) % n];
      const auto [i0, i1] = span(std::min(p.x, q.x), std::max(p.x, q.x), x0, nx);
      const auto [j0, j1] = span(std::min(p.y, q.y), std::max(p.y, q.y), y0, ny);
      for (int j = j0; j <= j1; ++j) {
        for (int i = i0; i <= i1; ++i) visit(static_cast<std::size_t>(j) * static_cast<std::size_t>(nx) + static_cast<std::size_t>(i), e);
      }
    }
  };
  each([&](std::size_t c, std::size_t) { ++count[c + 1]; });
  EdgeIndex index;
  for (std::size_t c = 1; c < count.size(); ++c) count[c] += count[c - 1];
  index.first = count;
  index.edges.resize(count.back());
  each([&](std::size_t c, std::size_t e) { index.edges[count[c]++] = static_cast<std::uint32_t>(e); });
  return index;
}

// The runs of `loop` through the cell, appended to `out`; false when the loop lies wholly inside
// it (a track smaller than a cell), which this cut does not handle. `near` lists the edges that
// may touch the cell, ascending (EdgeIndex).
bool chainsThrough(const std::vector<Point2>& loop, const std::uint32_t* near_begin, const std::uint32_t* near_end,
                   const Cell& c, std::vector<Chain>& out) {
  const std::size_t n = loop.size();
  std::size_t start = n;
  for (std::size_t i = 0; i < n && start == n; ++i) {
    if (!c.inside(loop[i])) start = i;
  }
  if (start == n) return false;
  // The listed edges in the order a walk round the loop from `start` meets them.
  const std::uint32_t* from = std::lower_bound(near_begin, near_end, static_cast<std::uint32_t>(start));
  const auto count = static_cast<std::size_t>(near_end - near_begin);
  Chain run;
  for (std::size_t k = 0; k < count; ++k) {
    const std::size_t at = static_cast<std::size_t>(from - near_begin) + k;
    const std::size_t e = near_begin[at < count ? at : at - count];
    const Point2 p = loop[e], q = loop[(e + 1) % n];
    const bool p_in = c.inside(p), q_in = c.inside(q);
    if (p_in && q_in) {
      run.points.push_back(q);
      continue;
    }
    if (!p_in && !q_in &&
        ((p.x <= c.x0 && q.x <= c.x0) || (p.x >= c.x1 && q.x >= c.x1) || (p.y <= c.y0 && q.y <= c.y0) ||
         (p.y >= c.y1 && q.y >= c.y1))) {
      continue;  // Wholly to one side of the cell.
    }
    Clip k_clip;
    if (!clip(p, q, c, k_clip)) continue;
    if (!p_in) {
      run = Chain{};
      const Point2 in = onSide(p, q, k_clip.in, c);
      run.points.push_back(in);
      run.in_at = around(in, k_clip.in, c);
    }
    if (q_in) {
      run.points.push_back(q);
    } else {
      const Point2 leave = onSide(p, q, k_clip.out, c);
      run.points.push_back(leave);
      run.out_at = around(leave, k_clip.out, c);
      out.push_back(std::move(run));
      run = Chain{};
    }
  }
  return true;
}

// Where the closed polygon `loop` crosses the line at height `y`, ascending: a point (x, y) is
// inside it when an odd number of these lie to its right (crossing parity). Computed once for a
// row of cells, each edge's crossing by the one expression, so every cell of the row gets the
// parity a test of the whole loop for that cell would give.
std::vector<double> crossingsAt(const std::vector<Point2>& loop, double y) {
  std::vector<double> xs;
  for (std::size_t i = 0, j = loop.size() - 1; i < loop.size(); j = i++) {
    const Point2 a = loop[i], b = loop[j];
    if ((a.y > y) != (b.y > y)) xs.push_back(a.x + (y - a.y) * (b.x - a.x) / (b.y - a.y));
  }
  std::sort(xs.begin(), xs.end());
  return xs;
}

bool insideRow(const std::vector<double>& crossings, double x) {
  const auto right = crossings.end() - std::upper_bound(crossings.begin(), crossings.end(), x);
  return right % 2 == 1;
}

// The ground's pieces in a cell the road's edges run through: each run of an edge, then round
// the cell counter-clockwise (the ground on the left) to where the next run comes in, until the
// walk is back at its first run. Nothing when the runs do not close up so.
std::vector<std::vector<Point2>> pieces(const std::vector<Chain>& chains, const Cell& c) {
  const double w = c.x1 - c.x0, perimeter = 4 * w;
  const Point2 corners[4] = {{c.x0, c.y0}, {c.x1, c.y0}, {c.x1, c.y1}, {c.x0, c.y1}};
  const auto ahead = [&](double from, double to) {
    const double d = std::fmod(to - from + perimeter, perimeter);
    return d <= 0 ? d + perimeter : d;
  };
  std::vector<std::vector<Point2>> out;
  std::vector<bool> used(chains.size(), false);
  for (std::size_t first = 0; first < chains.size(); ++first) {
    if (used[first]) continue;
    std::vector<Point2> piece;
    std::size_t at = first;
    for (std::size_t steps = 0;; ++steps) {
      if (steps > chains.size()) return {};
      used[at] = true;
      piece.insert(piece.end(), chains[at].points.begin(), chains[at].points.end());
      const double from = chains[at].out_at;
      std::size_t next = chains.size();
      double gap = std::numeric_limits<double>::infinity();
      for (std::size_t d = 0; d < chains.size(); ++d) {
        const double g = ahead(from, chains[d].in_at);
        if (g < gap) gap = g, next = d;
      }
      // The cell's corners passed on the way, in the order met.
      for (int step = 1; step <= 4; ++step) {
        const int k = (static_cast<int>(std::floor(from / w)) + step) % 4;
        if (ahead(from, k * w) < gap) piece.push_back(corners[k]);
      }
      if (next == first) break;
      if (used[next]) return {};
      at = next;
    }
    out.push_back(std::move(piece));
  }
  return out;
}

void addSquare(TriangleMesh& mesh, const Cell& c, double z, VertexColour colour) {
  const auto base = static_cast<std::uint32_t>(mesh.vertices.size());
  for (const Point2 p : {Point2{c.x0, c.y0}, Point2{c.x1, c.y0}, Point2{c.x1, c.y1}, Point2{c.x0, c.y1}}) {
    mesh.vertices.push_back({p.x, p.y, z});
    mesh.colours.push_back(colour);
  }
  mesh.triangles.push_back({base, base + 1, base + 2});
  mesh.triangles.push_back({base, base + 2, base + 3});
}

// The cell's ground less the hole, appended to `mesh`; false, with nothing appended, where it
// cannot be made.
bool addCut(TriangleMesh& mesh, const std::vector<Chain>& chains, const Cell& c, double z, VertexColour colour) {
  std::vector<std::vector<std::array<std::uint32_t, 3>>> triangles;
  const std::vector<std::vector<Point2>> parts = pieces(chains, c);
  if (parts.empty()) return false;
  for (const auto& piece : parts) {
    auto t = triangulatePolygon(piece);
    if (!t) return false;
    triangles.push_back(std::move(*t));
  }
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const auto base = static_cast<std::uint32_t>(mesh.vertices.size());
    for (const Point2& p : parts[i]) {
      mesh.vertices.push_back({p.x, p.y, z});
      mesh.colours.push_back(colour);
    }
    for (const auto& t : triangles[i]) mesh.triangles.push_back({base + t[0], base + t[1], base + t[2]});
  }
  return true;
}

}  // namespace

TriangleMesh groundPlane(const Centerline& line, const GroundPlaneSettings& s, VertexColour colour) {
  TriangleMesh mesh;
  const Extent extent = line.extent();
  const double cell = s.cell_m;
  // On whole multiples of the cell, as the renderer's grid is, so that no square spans two chunks.
  const double x0 = std::floor((extent.low.x - s.margin_m) / cell) * cell;
  const double y0 = std::floor((extent.low.y - s.margin_m) / cell) * cell;
  const int nx = static_cast<int>(std::ceil((extent.high.x + s.margin_m - x0) / cell));
  const int ny = static_cast<int>(std::ceil((extent.high.y + s.margin_m - y0) / cell));
  const bool cut = (s.hole_follows_road || s.hole_half_width_m > 0) && line.size() >= 3;
  const std::vector<Point2> left = cut ? edgeLoop(line, s, 1, cell) : std::vector<Point2>{};
  const std::vector<Point2> right = cut ? edgeLoop(line, s, -1, cell) : std::vector<Point2>{};
  const EdgeIndex left_near = cut ? indexEdges(left, x0, y0, cell, nx, ny) : EdgeIndex{};
  const EdgeIndex right_near = cut ? indexEdges(right, x0, y0, cell, nx, ny) : EdgeIndex{};
  std::vector<Chain> chains;
  for (int j = 0; j < ny; ++j) {
    const double centre_y = 0.5 * ((y0 + j * cell) + (y0 + (j + 1) * cell));
    const std::vector<double> left_crossings = cut ? crossingsAt(left, centre_y) : std::vector<double>{};
    const std::vector<double> right_crossings = cut ? crossingsAt(right, centre_y) : std::vector<double>{};
    for (int i = 0; i < nx; ++i) {
      const Cell c{x0 + i * cell, y0 + j * cell, x0 + (i + 1) * cell, y0 + (j + 1) * cell};
      if (!cut) {
        addSquare(mesh, c, s.z_m, colour);
        continue;
      }
      chains.clear();
      const std::size_t at = static_cast<std::size_t>(j) * static_cast<std::size_t>(nx) + static_cast<std::size_t>(i);
      const std::uint32_t* l = left_near.edges.data();
      const std::uint32_t* r = right_near.edges.data();
      if (!chainsThrough(left, l + left_near.first[at], l + left_near.first[at + 1], c, chains) ||
          !chainsThrough(right, r + right_near.first[at], r + right_near.first[at + 1], c, chains)) {
        addSquare(mesh, c, s.z_m, colour);
        continue;
      }
      if (chains.empty()) {
        // No edge crosses the cell: it is all ground, or all hole (inside one edge's loop and
        // not the other's).
        const double centre_x = 0.5 * (c.x0 + c.x1);
        if (insideRow(left_crossings, centre_x) == insideRow(right_crossings, centre_x)) addSquare(mesh, c, s.z_m, colour);
        continue;
      }
      if (!addCut(mesh, chains, c, s.z_m, colour)) addSquare(mesh, c, s.z_m, colour);
    }
  }
  return mesh;
}

}  // namespace redline
