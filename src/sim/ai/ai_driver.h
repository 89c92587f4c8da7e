#pragma once
// The AI driver: follows the racing line and its speed profile, and gives way to the cars ahead,
// producing the same DriverInput a player does. Each tick, in parts that each do one thing:
//   where am I (line_position.h) → the traffic rules (traffic_rules.h) → where across the road
//   my line goes (line_offset.h: passing, making room, joining the line off the grid) → the
//   wheel (path_steering.h) → the speed to aim for (target_speed.h) → the pedals
//   (pedal_control.h). Its tunables are AiDriverSettings (ai_driver_settings.h).
//
// Traffic, the rules a driver follows (each measured against a pack; docs/design.md):
//  - a car ahead in my lane: keep a time gap behind it;
//  - pass it only if it holds me up (slower than the line's speed where it is), from close
//    behind, on a stretch with no braking zone and no bend ahead, into road no other car holds;
//  - a car beside me: my line comes no nearer to it than a body width and a margin, but it
//    never pushes me off where I am (two cars shoving each other drift into the wall together);
//    beside it, I hold my place across the road;
//  - kept off my line by a car beside me, I yield (drop back and tuck in) unless I am ahead;
//    level, the one farther from the line yields, so that exactly one of two does.

#include <vector>

#include "sim/ai/ai_driver_settings.h"
#include "sim/ai/line_offset.h"
#include "sim/ai/path_steering.h"
#include "sim/ai/racing_line.h"
#include "sim/ai/traffic_rules.h"
#include "sim/driver_input.h"
#include "sim/track/centerline.h"
#include "sim/vehicle/car_settings.h"
#include "sim/vehicle/vehicle_state.h"

namespace redline {

class AiDriver {
 public:
  AiDriver(const Centerline& centerline, const RacingLine& line, const CarSettings& car,
           const AiDriverSettings& settings = {});

  /// `index`: the car's centerline point (from its TrackProgress); `lap_distance_m` likewise.
  DriverInput drive(const VehicleState& state, int index, double lap_distance_m,
                    const std::vector<TrafficCar>& traffic, double dt_s);

  /// The car was put somewhere new (a reset): ease onto the line from there, as off the grid.
  void rejoin() {
    offset_.reset();
    steering_.reset();
    traffic_.reset();
  }

 private:
  const Centerline* centerline_;
  const RacingLine* line_;
  CarSettings car_;
  AiDriverSettings settings_;
  LineOffset offset_;
  TrafficRules traffic_;
  PathSteering steering_;
};

}  // namespace redline
