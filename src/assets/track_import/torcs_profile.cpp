#include "assets/track_import/torcs_profile.h"

#include <algorithm>
#include <cmath>

namespace redline {
namespace {

double stepped(const TorcsEdgeProfile& edge, int steps, double u) {
  const double x = std::clamp(u, 0.0, 1.0) * steps;
  const int k = std::min(static_cast<int>(x), steps - 1);
  const double a = edge.at(static_cast<double>(k) / steps);
  const double b = edge.at(static_cast<double>(k + 1) / steps);
  return a + (b - a) * (x - k);
}

double valueOr(const std::optional<TorcsNumber>& n, double fallback) { return n ? n->si : fallback; }

}  // namespace

double TorcsEdgeProfile::at(double t) const {
  const double t2 = t * t;
  const double t3 = t2 * t;
  const double h1 = 3 * t2 - 2 * t3;  // Weight of the end height.
  const double h0 = 1 - h1;
  const double h2 = t3 - 2 * t2 + t;  // Weight of the start slope.
  const double h3 = t3 - t2;          // Weight of the end slope.
  return h0 * z0_m + h1 * z1_m + h2 * t0_m + h3 * t1_m;
}

double TorcsSegmentProfile::leftAt(double u) const { return stepped(left, steps, u); }
double TorcsSegmentProfile::rightAt(double u) const { return stepped(right, steps, u); }

double torcsNominalLength(const TorcsSegmentXml& s) {
  if (s.type == TorcsSegmentType::Straight) return s.lg_m->si;
  const double r0 = s.radius_m->si;
  const double r1 = valueOr(s.end_radius_m, r0);
  return (r0 + r1) / 2.0 * s.arc_rad->si;
}

std::vector<TorcsSegmentProfile> resolveTorcsProfiles(const TorcsTrackXml& track) {
  std::vector<TorcsSegmentProfile> out;
  out.reserve(track.segments.size());
  // What the road so far leaves to the next segment (TORCS's zel, zer, etgtl, etgtr, grade).
  double end_left = 0, end_right = 0, slope_left = 0, slope_right = 0;
  std::optional<double> grade;
  for (const TorcsSegmentXml& s : track.segments) {
    TorcsSegmentProfile p;
    p.width_m = valueOr(s.width_m, track.width_m);
    p.nominal_length_m = torcsNominalLength(s);
    const double w = p.width_m;
    const double length = p.nominal_length_m;

    double zsl = valueOr(s.z_start_left_m, end_left);
    double zsr = valueOr(s.z_start_right_m, end_right);
    double zel = valueOr(s.z_end_left_m, end_left);
    double zer = valueOr(s.z_end_right_m, end_right);
    if (s.grade) grade = s.grade->si;
    double zs = 0;
    if (s.z_start_m) {
      zs = zsl = zsr = s.z_start_m->si;
    } else {
      zs = (zsl + zsr) / 2;
    }
    double ze = 0;
    if (s.z_end_m) {
      ze = zel = zer = s.z_end_m->si;
    } else if (grade) {
      ze = zs + length * *grade;
    } else {
      ze = (zel + zer) / 2;
    }
    const double bank_start = valueOr(s.banking_start_rad, std::atan2(zsl - zsr, w));
    const double bank_end = valueOr(s.banking_end_rad, std::atan2(zel - zer, w));
    zsl = zs + std::tan(bank_start) * w / 2;
    zsr = zs - std::tan(bank_start) * w / 2;
    zel = ze + std::tan(bank_end) * w / 2;
    zer = ze - std::tan(bank_end) * w / 2;

    double stl = slope_left, str = slope_right;  // Start slopes: the previous end slopes.
    if (s.profile_linear.value_or(false)) {
      p.steps = 1;
      stl = slope_left = (zel - zsl) / length;
      str = slope_right = (zer - zsr) / length;
    } else {
      p.steps = static_cast<int>(valueOr(s.profile_steps, 1));
      if (p.steps == 1) {
        const double step_m = valueOr(s.profile_steps_length_m, track.profile_steps_length_m);
        p.steps = step_m > 0 ? static_cast<int>(length / step_m) + 1 : 1;
      }
      stl = valueOr(s.tangent_start_left, stl);
      slope_left = valueOr(s.tangent_end_left, slope_left);
      str = valueOr(s.tangent_start_right, str);
      slope_right = valueOr(s.tangent_end_right, slope_right);
      if (s.tangent_start) stl = str = s.tangent_start->si;
      if (s.tangent_end) slope_left = slope_right = s.tangent_end->si;
    }
    p.left = {zsl, zel, stl * length, slope_left * length};
    p.right = {zsr, zer, str * length, slope_right * length};
    end_left = zel;
    end_right = zer;
    out.push_back(p);
  }
  return out;
}

}  // namespace redline
