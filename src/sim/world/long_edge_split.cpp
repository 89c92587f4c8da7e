#include "sim/world/long_edge_split.h"

#include <cstdint>
#include <unordered_map>
#include <queue>
#include <utility>
#include <vector>

namespace redline {
namespace {

// An edge as its two corners' indices, the lower in the high 32 bits: one key for both windings.
using Edge = std::uint64_t;

Edge edgeOf(std::uint32_t a, std::uint32_t b) {
  return a < b ? (std::uint64_t{a} << 32) | b : (std::uint64_t{b} << 32) | a;
}
std::uint32_t lowerOf(Edge e) { return static_cast<std::uint32_t>(e >> 32); }
std::uint32_t upperOf(Edge e) { return static_cast<std::uint32_t>(e & 0xffffffffu); }

double lengthSquared(const Vec3& a, const Vec3& b) {
  const double dx = b.x - a.x, dy = b.y - a.y, dz = b.z - a.z;
  return dx * dx + dy * dy + dz * dz;
}

}  // namespace

TriangleMesh splitLongEdges(const TriangleMesh& mesh, double max_edge_m) {
  TriangleMesh out = mesh;
  const double max2 = max_edge_m * max_edge_m;
  const bool surfaces = !out.surfaces.empty();
  if (surfaces) out.surfaces.resize(out.triangles.size(), Surface::Asphalt);
  const bool colours = out.colours.size() == out.vertices.size() && !out.colours.empty();

  // Every edge and the triangles along it (two on a closed surface, one on its border, more
  // where a mesh is not a surface: all of them are split alike).
  std::unordered_map<Edge, std::vector<std::size_t>> along;
  using Queued = std::pair<double, Edge>;  // Length squared (m²), the edge.
  std::priority_queue<Queued> longest;
  const auto note = [&](std::uint32_t a, std::uint32_t b, std::size_t t) {
    std::vector<std::size_t>& ts = along[edgeOf(a, b)];
    if (ts.empty()) {
      const double l2 = lengthSquared(out.vertices[a], out.vertices[b]);
      if (l2 > max2) longest.push({l2, edgeOf(a, b)});
    }
    ts.push_back(t);
  };
  const auto forget = [&](std::uint32_t a, std::uint32_t b, std::size_t t) {
    std::vector<std::size_t>& ts = along[edgeOf(a, b)];
    for (std::size_t i = 0; i < ts.size(); ++i) {
      if (ts[i] == t) {
        ts.erase(ts.begin() + static_cast<std::ptrdiff_t>(i));
        break;
      }
    }
  };
  for (std::size_t t = 0; t < out.triangles.size(); ++t) {
    const auto& v = out.triangles[t];
    // A triangle that names a corner twice has no area and nothing touches it: left as it is.
    if (v[0] == v[1] || v[1] == v[2] || v[2] == v[0]) continue;
    for (int k = 0; k < 3; ++k) note(v[k], v[(k + 1) % 3], t);
  }

  // Bisecting the longest edge first keeps the triangles' shapes: the new edge from the midpoint
  // to the opposite corner is a median, shorter than the longer of the two sides beside it, so
  // the longest edge left never grows and the loop ends.
  while (!longest.empty()) {
    const Edge e = longest.top().second;
    longest.pop();
    const auto it = along.find(e);
    if (it == along.end() || it->second.empty()) continue;  // Already split.
    const std::vector<std::size_t> triangles = it->second;
    along.erase(it);
    const auto mid = static_cast<std::uint32_t>(out.vertices.size());
    const std::uint32_t ia = lowerOf(e), ib = upperOf(e);
    const Vec3 a = out.vertices[ia], b = out.vertices[ib];
    out.vertices.push_back({0.5 * (a.x + b.x), 0.5 * (a.y + b.y), 0.5 * (a.z + b.z)});
    if (colours) {
      const VertexColour ca = out.colours[ia], cb = out.colours[ib];
      out.colours.push_back({0.5f * (ca[0] + cb[0]), 0.5f * (ca[1] + cb[1]), 0.5f * (ca[2] + cb[2])});
    }
    for (const std::size_t t : triangles) {
      // Rotate the triangle's corners so that the split edge runs from its first to its second
      // corner, in the triangle's own winding: (p, q, o) becomes (p, m, o) and (m, q, o).
      auto v = out.triangles[t];
      while (edgeOf(v[0], v[1]) != e) v = {v[1], v[2], v[0]};
      const std::uint32_t p = v[0], q = v[1], o = v[2];
      const std::size_t t2 = out.triangles.size();
      forget(q, o, t);
      out.triangles[t] = {p, mid, o};
      out.triangles.push_back({mid, q, o});
      if (surfaces) out.surfaces.push_back(out.surfaces[t]);
      note(p, mid, t);
      note(mid, o, t);
      note(mid, q, t2);
      note(q, o, t2);
      note(o, mid, t2);
    }
  }
  return out;
}

}  // namespace redline
