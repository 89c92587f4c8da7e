#pragma once
// The AI driver: follows the racing line and its speed profile, and gives way to the cars ahead,
// producing the same DriverInput a player does.
//
// Steering is a Stanley controller with curvature feed-forward, on the line a short preview ahead:
//   δ = L·κ + K_us·v²·κ/g  +  ψ_e  +  atan(k·e / (v + v₀))  +  k_r·(r_line − r)  +  k_i·∫e dt
// — the kinematic angle for the line's curvature, the understeer the car needs on top of it at
// speed, the heading error, the cross-track error, damping on the yaw rate against the line's
// (r_line = v·κ; without it the loop weaves at 250 km/h), and a little integral action that takes
// up whatever understeer K_us does not.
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

#include "sim/ai/racing_line.h"
#include "sim/driver_input.h"
#include "sim/track/centerline.h"
#include "sim/vehicle/car_settings.h"
#include "sim/vehicle/vehicle_state.h"

namespace redline {

struct AiSettings {
  double grip_margin = 0.88;     ///< Share of the tires' grip the speed profile plans with (-).
  double edge_margin_m = 2.4;    ///< Racing line's closest approach to a wall, centre of car (m).
  double preview_s = 0.12;       ///< Steers for the line this far ahead (s).
  double understeer_rad_per_g = 0.018;  ///< Extra lock per g of cornering (rad/g).
  double cross_track_gain = 1.5; ///< k (1/s).
  double integral_gain = 0.003;  ///< k_i (rad/(m·s)).
  double yaw_damping_s = 0.08;   ///< k_r (rad per rad/s).
  double anticipation_s = 0.3;   ///< Brakes for the speed this far ahead (s).
  /// Lock allowed beyond what the grip supports at this speed, for corrections (rad); tires with
  /// slip angles need some, the classic model's rigid ones almost none.
  double steer_allowance_rad = 0.03;
  /// Pulls out to pass only where the line ahead bends less than this (1/m): off its line in a
  /// bend the car is on a tighter path than its speed profile allows.
  double pass_max_curvature_per_m = 1.0 / 100;
  double shift_rate_mps = 2.5;   ///< How fast the AI moves across the road to pass (m/s).
  double steer_grip_g = 1.1;     ///< The grip that bounds the lock: δ ≤ L·g·this/v² (g).
};

/// Another car as the AI sees it.
struct TrafficCar {
  double lap_distance_m = 0;
  double lateral_m = 0;   ///< Left of the centre (m).
  double speed_mps = 0;
};

class AiDriver {
 public:
  AiDriver(const Centerline& centerline, const RacingLine& line, const CarSettings& car,
           const AiSettings& settings = {});

  /// `index`: the car's centerline point (from its TrackProgress); `lap_distance_m` likewise.
  DriverInput drive(const VehicleState& state, int index, double lap_distance_m,
                    const std::vector<TrafficCar>& traffic, double dt_s);

  /// The car was put somewhere new (a reset): ease onto the line from there, as off the grid.
  void rejoin() {
    joined_ = false;
    integral_ = 0;
    shift_m_ = 0;
    held_up_s_ = 0;
  }

 private:
  const Centerline* centerline_;
  const RacingLine* line_;
  CarSettings car_;
  AiSettings settings_;
  double shift_m_ = 0;     // Sideways from the racing line, to pass or make room (m).
  double held_up_s_ = 0;   // How long a car ahead has held me up (s).
  double integral_ = 0;    // ∫ cross-track error (m·s).
  double join_m_ = 0;      // Sideways from the line at the start, easing to zero (m).
  bool joined_ = false;    // Whether the first call has set join_m_ to where the car starts.
};

}  // namespace redline
