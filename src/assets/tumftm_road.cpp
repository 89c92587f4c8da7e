#include "assets/tumftm_road.h"

#include <algorithm>
#include <cmath>

#include "assets/crossing_raise.h"
#include "sim/track/spline.h"

namespace redline {
namespace {

// Per segment of the source rows, before the even resampling (enough to follow a 5 m segment's
// curve to millimetres).
constexpr int kSamplesPerRow = 16;

// A file that repeats its first point as its last closes the lap twice: a zero-length segment.
std::vector<TumftmCsvRow> withoutRepeatedStart(std::vector<TumftmCsvRow> rows) {
  if (rows.size() > 2 && std::hypot(rows.back().x_m - rows.front().x_m, rows.back().y_m - rows.front().y_m) < 0.01) {
    rows.pop_back();
  }
  return rows;
}

// One Taubin pass pair on a closed, evenly spaced sequence: v += λ Δv, then v += μ Δv, with
// Δv_i = (v_{i−1} + v_{i+1}) / 2 − v_i.
void taubin(std::vector<double>& v, const TumftmSmoothing& s) {
  const std::size_t n = v.size();
  std::vector<double> next(n);
  for (int pass = 0; pass < s.passes; ++pass) {
    for (const double step : {s.lambda, s.mu}) {
      for (std::size_t i = 0; i < n; ++i) {
        const double laplacian = 0.5 * (v[(i + n - 1) % n] + v[(i + 1) % n]) - v[i];
        next[i] = v[i] + step * laplacian;
      }
      v.swap(next);
    }
  }
}

}  // namespace

void tumftmMiddle(const std::vector<TumftmCsvRow>& rows, std::vector<Vec3>& middle, std::vector<double>& widths_m) {
  const std::size_t n = rows.size();
  middle.clear();
  widths_m.clear();
  for (std::size_t i = 0; i < n; ++i) {
    const TumftmCsvRow& prev = rows[(i + n - 1) % n];
    const TumftmCsvRow& next = rows[(i + 1) % n];
    const TumftmCsvRow& r = rows[i];
    // The left normal from the chord through the neighbours (the tangent's central difference).
    double tx = next.x_m - prev.x_m, ty = next.y_m - prev.y_m;
    const double len = std::hypot(tx, ty);
    tx = len > 0 ? tx / len : 1;
    ty = len > 0 ? ty / len : 0;
    const double shift_m = 0.5 * (r.w_left_m - r.w_right_m);
    middle.push_back({r.x_m - ty * shift_m, r.y_m + tx * shift_m, r.z_m});
    widths_m.push_back(r.w_left_m + r.w_right_m);
  }
}

RoadControls tumftmRoad(const TumftmCsv& csv, const TumftmSmoothing& smoothing) {
  const std::vector<TumftmCsvRow> rows = withoutRepeatedStart(csv.rows);
  std::vector<Vec3> middle;
  std::vector<double> widths;
  tumftmMiddle(rows, middle, widths);
  std::vector<double> banking;
  for (const TumftmCsvRow& r : rows) banking.push_back(r.banking_deg);

  // Evenly spaced along the spline through the middle points, the first at the first row.
  const std::vector<Vec3> dense = sampleClosedSpline(middle, kSamplesPerRow);
  const int count = std::max(static_cast<int>(kMinTumftmRows),
                             static_cast<int>(std::lround(closedLength(dense) / kTumftmSpacingM)));
  RoadControls c;
  c.measured = true;
  c.points = resampleClosed(dense, count);
  c.widths_m = resampleClosedValues(dense, sampleClosedValues(widths, kSamplesPerRow), count);
  if (csv.has_banking) c.banking_deg = resampleClosedValues(dense, sampleClosedValues(banking, kSamplesPerRow), count);

  std::vector<double> x(c.points.size()), y(c.points.size()), z(c.points.size());
  for (std::size_t i = 0; i < c.points.size(); ++i) {
    x[i] = c.points[i].x;
    y[i] = c.points[i].y;
    z[i] = c.points[i].z;
  }
  taubin(x, smoothing);
  taubin(y, smoothing);
  taubin(z, smoothing);
  taubin(c.widths_m, smoothing);
  if (!c.banking_deg.empty()) taubin(c.banking_deg, smoothing);
  for (std::size_t i = 0; i < c.points.size(); ++i) c.points[i] = {x[i], y[i], z[i]};
  // A file without elevations that crosses itself (Suzuka in the database) is a road through
  // itself: its later pass goes over on a bridge (crossing_raise.h). A file with z_m says where
  // the road is; the builder holds that to the bridge's clearance.
  if (!csv.has_z) raiseCrossings(c.points, c.widths_m);
  return c;
}

}  // namespace redline
