#include "sim/ai/racing_line.h"

#include <algorithm>
#include <cmath>

namespace redline {
namespace {

Vec3 at(const Centerline& line, int i, double offset) {
  const CenterlinePoint& p = line[i];
  return {p.position.x + p.left.x * offset, p.position.y + p.left.y * offset, p.position.z};
}

double limitAt(const Centerline& line, int i, double margin_m) {
  return std::max(0.0, line[i].half_width_m - margin_m);
}

// Points, curvature and steps from the offsets.
void fillGeometry(const Centerline& line, RacingLine& r) {
  const int n = line.size();
  r.points.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) r.points[static_cast<std::size_t>(i)] = at(line, i, r.offset_m[static_cast<std::size_t>(i)]);
  r.curvature.resize(static_cast<std::size_t>(n));
  r.step_m.resize(static_cast<std::size_t>(n));
  // Curvature of the circle through points i−k, i, i+k: κ = 2·sin(turn)/chord, smoothed by k.
  constexpr int k = 3;
  for (int i = 0; i < n; ++i) {
    const Vec3& a = r.points[static_cast<std::size_t>(line.wrap(i - k))];
    const Vec3& p = r.points[static_cast<std::size_t>(i)];
    const Vec3& b = r.points[static_cast<std::size_t>(line.wrap(i + k))];
    const double ux = p.x - a.x, uy = p.y - a.y, vx = b.x - p.x, vy = b.y - p.y;
    const double cross = ux * vy - uy * vx;
    const double denom = std::hypot(ux, uy) * std::hypot(vx, vy) * std::hypot(b.x - a.x, b.y - a.y);
    r.curvature[static_cast<std::size_t>(i)] = denom > 0 ? 2 * cross / denom : 0;
    const Vec3& next = r.points[static_cast<std::size_t>(line.wrap(i + 1))];
    r.step_m[static_cast<std::size_t>(i)] = std::hypot(next.x - p.x, next.y - p.y);
  }
  r.banking_rad.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) r.banking_rad[static_cast<std::size_t>(i)] = line[i].banking_rad;
  r.speed_mps.assign(static_cast<std::size_t>(n), 0.0);
}

// Projected Gauss–Seidel on E over the nodes idx (a closed loop of centerline indices, about
// evenly spaced), offsets alpha per node. E counts only the part of each second difference
// across the line, Σ(mⱼ·Dⱼ)² with mⱼ the line's unit normal at j: that part is κⱼ·h², while the
// part along it only measures uneven spacing (points on a straight line across a bent road are
// unevenly spaced, and penalising that would bend the line). mⱼ is taken from the current line,
// so the problem is linearised about it and re-linearised every step, as Heilmeier et al. iterate
// their QP. αₖ enters Dₖ₋₁, Dₖ, Dₖ₊₁ with coefficients cⱼ = mⱼ·nₖ·(1, −2, 1), so the exact
// minimum along αₖ is αₖ − Σcⱼ(mⱼ·Dⱼ)/Σcⱼ², clamped to the road.
void solveLevel(const Centerline& line, const std::vector<int>& idx, std::vector<double>& alpha,
                double margin_m, int sweeps) {
  const int m = static_cast<int>(idx.size());
  if (m < 5) return;
  auto node = [&](int k) { return static_cast<std::size_t>(((k % m) + m) % m); };
  std::vector<double> limit(static_cast<std::size_t>(m));
  std::vector<Vec3> p(static_cast<std::size_t>(m));
  for (int k = 0; k < m; ++k) {
    limit[static_cast<std::size_t>(k)] = limitAt(line, idx[static_cast<std::size_t>(k)], margin_m);
    p[static_cast<std::size_t>(k)] = at(line, idx[static_cast<std::size_t>(k)], alpha[static_cast<std::size_t>(k)]);
  }
  // The line's unit normal at node j and (m·D) there.
  auto normal = [&](int j, double& nx, double& ny) {
    const Vec3& a = p[node(j - 1)];
    const Vec3& b = p[node(j + 1)];
    const double tx = b.x - a.x, ty = b.y - a.y, len = std::hypot(tx, ty);
    nx = len > 0 ? -ty / len : 0;
    ny = len > 0 ? tx / len : 0;
  };
  auto across = [&](int j, double nx, double ny) {
    const Vec3& a = p[node(j - 1)];
    const Vec3& q = p[node(j)];
    const Vec3& b = p[node(j + 1)];
    return (a.x - 2 * q.x + b.x) * nx + (a.y - 2 * q.y + b.y) * ny;
  };
  for (int s = 0; s < sweeps; ++s) {
    for (int k = 0; k < m; ++k) {
      const CenterlinePoint& c = line[idx[static_cast<std::size_t>(k)]];
      double num = 0, den = 0;
      for (int d = -1; d <= 1; ++d) {
        double nx = 0, ny = 0;
        normal(k + d, nx, ny);
        const double cj = (d == 0 ? -2.0 : 1.0) * (nx * c.left.x + ny * c.left.y);
        num += cj * across(k + d, nx, ny);
        den += cj * cj;
      }
      if (den <= 0) continue;
      const std::size_t kk = static_cast<std::size_t>(k);
      alpha[kk] = std::clamp(alpha[kk] - num / den, -limit[kk], limit[kk]);
      p[kk] = at(line, idx[kk], alpha[kk]);
    }
  }
}

}  // namespace

RacingLine computeRacingLine(const Centerline& line, double margin_m, int sweeps) {
  const int n = line.size();
  RacingLine r;
  r.margin_m = margin_m;
  r.offset_m.assign(static_cast<std::size_t>(n), 0.0);
  // Coarse to fine: at stride s the nodes are about every s-th point (round(k·n/m)), the fine
  // offsets between them linear in arc index, each clamped to its own road.
  for (int stride = 32; stride >= 1; stride /= 2) {
    const int m = std::max(1, n / stride);
    if (m < 8 && stride > 1) continue;
    std::vector<int> idx(static_cast<std::size_t>(m));
    std::vector<double> alpha(static_cast<std::size_t>(m));
    for (int k = 0; k < m; ++k) {
      idx[static_cast<std::size_t>(k)] = static_cast<int>((static_cast<long long>(k) * n) / m);
      alpha[static_cast<std::size_t>(k)] = r.offset_m[static_cast<std::size_t>(idx[static_cast<std::size_t>(k)])];
    }
    solveLevel(line, idx, alpha, margin_m, sweeps);
    for (int k = 0; k < m; ++k) {
      const int i0 = idx[static_cast<std::size_t>(k)];
      const int i1 = k + 1 < m ? idx[static_cast<std::size_t>(k + 1)] : n;
      const double a0 = alpha[static_cast<std::size_t>(k)];
      const double a1 = alpha[static_cast<std::size_t>((k + 1) % m)];
      for (int i = i0; i < i1; ++i) {
        const double t = static_cast<double>(i - i0) / (i1 - i0);
        const double lim = limitAt(line, i, margin_m);
        r.offset_m[static_cast<std::size_t>(i)] = std::clamp(a0 + (a1 - a0) * t, -lim, lim);
      }
    }
  }
  fillGeometry(line, r);
  return r;
}

RacingLine shortestPathLine(const Centerline& line, double margin_m, int iterations) {
  const int n = line.size();
  RacingLine r;
  r.margin_m = margin_m;
  r.offset_m.assign(static_cast<std::size_t>(n), 0.0);
  for (int it = 0; it < iterations; ++it) {
    for (int i = 0; i < n; ++i) {
      const Vec3 a = at(line, i - 1, r.offset_m[static_cast<std::size_t>(line.wrap(i - 1))]);
      const Vec3 b = at(line, i + 1, r.offset_m[static_cast<std::size_t>(line.wrap(i + 1))]);
      const CenterlinePoint& p = line[i];
      const double mid_x = 0.5 * (a.x + b.x) - p.position.x;
      const double mid_y = 0.5 * (a.y + b.y) - p.position.y;
      const double limit = limitAt(line, i, margin_m);
      r.offset_m[static_cast<std::size_t>(i)] =
          std::clamp(mid_x * p.left.x + mid_y * p.left.y, -limit, limit);
    }
  }
  fillGeometry(line, r);
  return r;
}

double curvatureEnergy(const RacingLine& r) {
  const int n = static_cast<int>(r.points.size());
  double e = 0;
  for (int i = 0; i < n; ++i) {
    const Vec3& a = r.points[static_cast<std::size_t>((i + n - 1) % n)];
    const Vec3& p = r.points[static_cast<std::size_t>(i)];
    const Vec3& b = r.points[static_cast<std::size_t>((i + 1) % n)];
    const double tx = b.x - a.x, ty = b.y - a.y, len = std::hypot(tx, ty);
    if (len <= 0) continue;
    const double across = ((a.x - 2 * p.x + b.x) * -ty + (a.y - 2 * p.y + b.y) * tx) / len;
    e += across * across;
  }
  return e;
}

}  // namespace redline
