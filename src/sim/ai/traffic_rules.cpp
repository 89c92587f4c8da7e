#include "sim/ai/traffic_rules.h"

#include <algorithm>
#include <cmath>

namespace redline {

TrafficPlan TrafficRules::plan(const Centerline& c, const RacingLine& r, const AiDriverSettings& s,
                               double body_width_m, const TrafficSituation& me,
                               const std::vector<TrafficCar>& traffic, double dt_s) {
  const int index = me.at.index;
  const double spacing = me.at.spacing_m;
  const double speed = me.speed_mps;
  const double my_lateral = me.at.lateral_m;
  const double line_now = me.line_now_m;
  const double half = c[index].half_width_m - s.pass_edge_room_m;
  // Closer than this across, two cars are in one lane (m). (The edges of a lane below subtract
  // the two one after the other, as the golden hashes pin the arithmetic.)
  const double lane = s.car_width_m + s.side_room_m;
  // The line I follow may go as near the walls as the racing line does, or a pass may.
  const double road = c[index].half_width_m - std::min(s.pass_edge_room_m, r.margin_m);
  TrafficPlan plan;
  plan.lo_m = -road;
  plan.hi_m = road;
  double& lo = plan.lo_m;
  double& hi = plan.hi_m;
  double wanted_shift = 0;
  bool beside = false;       // Whether a car is alongside.
  bool held_up_now = false;  // Whether a car ahead holds me up this tick.
  // Distance along the road from me to `t`, the short way round (m; negative: behind).
  auto gapTo = [&](const TrafficCar& t) {
    double gap = t.lap_distance_m - me.lap_distance_m;
    if (gap < -c.length() / 2) gap += c.length();
    if (gap > c.length() / 2) gap -= c.length();
    return gap;
  };
  // Whether a car other than `skip` holds the road at `lateral`, beside me or a little ahead.
  auto taken = [&](double lateral, const TrafficCar& skip) {
    for (const TrafficCar& o : traffic) {
      if (&o == &skip) continue;
      const double gap = gapTo(o);
      if (gap > -2 * s.alongside_m && gap < s.look_for_traffic_m && std::fabs(o.lateral_m - lateral) < lane) {
        return true;
      }
    }
    return false;
  };
  for (const TrafficCar& t : traffic) {
    const double gap = gapTo(t);
    const double across = t.lateral_m - my_lateral;  // Positive: it is to my left.
    if (std::fabs(gap) < s.alongside_m) {
      if (std::fabs(across) >= body_width_m) {
        // Beside me: my line may come no nearer to it than a body width and the side room, but
        // that never pushes me away from where I am (two cars pushing each other off wander
        // across the road together, into the wall) unless it is nearly touching.
        beside = true;
        const double touch = body_width_m + s.in_line_room_m;
        if (across > 0) {
          hi = std::min(hi, std::min(std::max(t.lateral_m - s.car_width_m - s.side_room_m, my_lateral), t.lateral_m - touch));
        } else {
          lo = std::max(lo, std::max(std::min(t.lateral_m + s.car_width_m + s.side_room_m, my_lateral), t.lateral_m + touch));
        }
        // Kept off my line by it, and not ahead of it: drop back and tuck in behind, as a driver
        // yields into a corner they cannot take side by side.
        const bool kept_off = across > 0 ? line_now > t.lateral_m - s.car_width_m - s.side_room_m
                                         : line_now < t.lateral_m + s.car_width_m + s.side_room_m;
        // Level with it, the one of the two farther from the line yields (on a tie, the one on
        // the right), so that two cars never both wait for the other.
        const bool level = std::fabs(gap) < s.yield_level_m;
        const double mine = std::fabs(my_lateral - line_now), its = std::fabs(t.lateral_m - line_now);
        // Yielding is dropping back to a little under its speed. To a car slower than that drop
        // (stopped: a player waiting on the grid, a car stuck beside the line) it would mean
        // standing behind it for as long as it stands, until race control retired me: such a
        // car is driven past instead, the bounds above keeping the side room.
        const bool moving = t.speed_mps > s.yield_mps;
        const bool yield = kept_off && moving && (level ? (mine > its || (mine == its && across > 0)) : gap > 0);
        if (yield) plan.speed_cap_mps = std::min(plan.speed_cap_mps, t.speed_mps - s.yield_mps);
        continue;
      }
      if (gap <= 0) continue;  // Nose to tail, behind me: its job to keep off.
    }
    // Ahead in my lane: follow it. Ahead in my line's lane, once I have pulled out to pass it:
    // keep passing (dropping the pass as soon as it is out of my lane would weave).
    const bool in_my_lane = std::fabs(across) <= lane;
    const bool in_lines_lane = std::fabs(t.lateral_m - (my_lateral - me.shift_m)) <= lane;
    if (gap < 0 || gap > s.look_for_traffic_m || !(in_my_lane || in_lines_lane)) continue;
    const double wanted_gap = s.min_gap_m + s.time_gap_s * speed;
    if (in_my_lane) {
      plan.speed_cap_mps = std::min(plan.speed_cap_mps, t.speed_mps + s.gap_gain_per_s * (gap - wanted_gap));
    }
    const double pass = t.lateral_m > 0 ? std::max(-half - t.lateral_m, -s.pass_offset_m)
                                        : std::min(half - t.lateral_m, s.pass_offset_m);
    // Pull out only into road no other car holds; otherwise follow. (Off a grid of two columns,
    // each car behind would otherwise pull out into the other column.)
    // And only past a car that holds me up, slower than the line's speed where it is: behind
    // a car as fast as mine, pulling out gains nothing and puts two cars side by side.
    const double line_there = r.speed_mps[static_cast<std::size_t>(c.wrap(index + static_cast<int>(gap / spacing)))];
    // Nor into a braking zone or a bend: off its line in a corner the car is on a tighter path
    // than the profile's speed allows, and runs wide. (Looked at only when the rest would pass:
    // the scan of the next 4 s of line is most of the AI's time, and nearly always unneeded.)
    auto clearRoad = [&] {
      double slowest_ahead = 1e9, tightest_ahead = 0;
      for (int i = 0, n = static_cast<int>((gap + s.pass_room_s * speed) / spacing); i <= n; ++i) {
        const std::size_t j = static_cast<std::size_t>(c.wrap(index + i));
        slowest_ahead = std::min(slowest_ahead, r.speed_mps[j]);
        tightest_ahead = std::max(tightest_ahead, std::fabs(r.curvature[j]));
      }
      return slowest_ahead > s.pass_no_brake_share * speed && tightest_ahead < s.pass_max_curvature_per_m;
    };
    const bool held_up = t.speed_mps < line_there - s.held_up_mps && gap < wanted_gap + s.pass_from_m;
    // A pass under way (pulled out towards its side) goes on into the braking zone rather than
    // swerve back onto the line there; the bounds and the yield rule see it through.
    const bool under_way = pass * me.shift_m > 0 && std::fabs(me.shift_m) > s.pass_under_way_m;
    held_up_now = held_up_now || held_up;
    if (held_up && (under_way || (held_up_s_ >= s.held_up_for_s && clearRoad())) &&
        !taken(my_lateral + pass, t)) {
      wanted_shift += pass;
    }
  }
  held_up_s_ = held_up_now ? held_up_s_ + dt_s : 0;
  // Beside a car, hold my place across the road (the bounds above keep me off it) rather than
  // drift back onto the line under it.
  if (beside && wanted_shift == 0) wanted_shift = me.shift_m;
  plan.wanted_shift_m = std::clamp(wanted_shift, -s.pass_offset_m, s.pass_offset_m);
  return plan;
}

}  // namespace redline
