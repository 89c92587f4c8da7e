#pragma once
// Everything the AI driver can be tuned by, apart from its state (ai_driver.h). Each field
// carries its unit and why its default is what it is. Difficulty levels (difficulty.h) and the
// classic model (race_field.cpp) start from these defaults and change a few.

namespace redline {

struct AiDriverSettings {
  // --- The plan: the racing line and its speed profile (racing_line.h, speed_profile.h) ---

  /// Share of the tires' grip the speed profile plans with (-), of the grip the sim model's tires
  /// really give the car (car_limits.h: the peak less the load sensitivity's loss). Measured
  /// (redline drive --laps 3, every shipped track): the AI keeps off every wall up to 1.0 of it
  /// (alien); pro leaves 3 %. Before the plan knew the gears, the rotating inertia, the load
  /// sensitivity and braked as it planned, it needed 0.88 of the peak.
  double grip_margin = 0.97;
  /// Racing line's closest approach to a wall, centre of the car (m). The car is 2 m wide: 2.4 m
  /// leaves 1.4 m between its side and the wall. Not yet the bound's half a body width (0.95 m,
  /// `track laptime`): measured on the minimum-curvature line (redline drive --laps 3
  /// --telemetry, the offset_m and line_offset_m columns), the AI's centre is up to 1.6-3.1 m
  /// off its line and came within 1.0 m of the road's edge on Hill Circuit, Brands Hatch and
  /// Zandvoort, its side 5 cm from the wall: the room is the steering's error, and it can come
  /// down only as that does. Derived: the side clears the wall while this ≥ half the body
  /// (0.952 m) + how far outside its line the car runs where the line is at this margin; measured
  /// 1.35-1.51 m on Hill Circuit, Brands Hatch, Zandvoort, aalborg and corkscrew (the least
  /// centre-to-edge distance, laps 2-3, 0.89-1.05 m), so at least 2.30-2.46 m (docs/design.md).
  double edge_margin_m = 2.4;
  /// Whether the AI drives the minimum-curvature line (racing_line.h) or the shortest path (the
  /// old relaxation's). On: measured with scripts/real-circuits (README), 0 wall hits on every
  /// shipped and TUMFTM circuit and 5-9 % faster than the shortest path, once the plan takes the
  /// axle that runs out of grip first (car_limits.h) and the pedals brake through the plan's
  /// braking zone without switching to the throttle (pedal_control.h); before those, 3-11 wall
  /// hits in 3 laps on Hill Circuit, Proving Ground, Figure Eight and Brands Hatch. Not yet
  /// clean in traffic: a 12-car race on Greeble City has 4 wall hits among its last three cars
  /// (0 on the shortest path), and 13 of 21 TORCS tracks are touched (14 on the shortest path).
  /// The race field reads this from its field-wide settings. `track laptime` always uses the
  /// minimum-curvature line: the bound.
  bool minimum_curvature_line = true;

  // --- Steering: a Stanley controller on the line ahead (path_steering.h) ---

  /// Steers for the line this far ahead (s): about the car's yaw response time, so the heading
  /// error it sees is the one the wheel can still change.
  double preview_s = 0.12;
  /// Extra lock per g of cornering (rad/g): the sim car's understeer gradient, the lock it needs
  /// above the kinematic L·κ as the tires take up slip angles; the integral term takes up the
  /// rest.
  double understeer_rad_per_g = 0.018;
  /// k of the Stanley cross-track term atan(k·e / (v + v₀)) (1/s): an error decays as e^(−k·t)
  /// in the kinematic model, so 1.5 takes it back in under a second.
  double cross_track_gain = 1.5;
  /// v₀ of the cross-track term (m/s): keeps it gentle when slow (at rest, k·e/v would be
  /// a full lock for a centimetre's error).
  double cross_track_soft_mps = 5;
  /// k_i, integral action on the cross-track error (rad/(m·s)): takes up what the understeer
  /// feed-forward misses in a long bend; small, so that it cannot wind the car into a weave.
  double integral_gain = 0.003;
  /// Anti-windup bound on ∫e dt (m·s): the integral is at most k_i·this = 0.03 rad of lock.
  double integral_limit_m_s = 10;
  /// k_r, damping on the yaw rate against the line's, v·κ (rad per rad/s): without it the
  /// loop weaves at 250 km/h.
  double yaw_damping_s = 0.08;
  /// Lock allowed beyond what the grip supports at this speed, for corrections (rad); tires with
  /// slip angles need some, the classic model's rigid ones almost none.
  double steer_allowance_rad = 0.03;
  /// The grip that bounds the lock: δ ≤ L·g·this/v² (g). A little above the tires' peak so
  /// that the bound never cuts a lock the line needs, yet a car far off its line turns back
  /// gently instead of spinning.
  double steer_grip_g = 1.1;

  // --- Speed and pedals (target_speed.h, pedal_control.h) ---

  /// Brakes for the profile this far ahead (s): the pedals feed its deceleration forward
  /// (pedal_control.h), so this is only the lead for the load moving forward. Measured: 0.1 s
  /// locked the rear wheels braking into Proving Ground's banking (14 wall touches in 3 laps);
  /// 0.2 s none, and 0.3 s slower on every track.
  double anticipation_s = 0.2;
  /// Off its line (passing, making room) the profile's speed is too much: less this share per
  /// metre of shift (1/m). The path there is tighter than the one the profile planned for.
  double off_line_slowdown_per_m = 0.03;
  /// Throttle at zero speed error (0..1): part throttle, so the speed settles on the target
  /// instead of cycling between full throttle and a lift.
  double cruise_throttle = 0.4;
  /// Throttle added per m/s below the target (1/(m/s)): full throttle 1 m/s below it.
  double throttle_gain_per_mps = 0.6;
  /// Up to this much above the target the AI only lifts (m/s); beyond, it brakes. A band keeps
  /// it from stabbing the brakes for every small overspeed.
  double lift_band_mps = 1.5;
  /// Throttle taken off per m/s above the target, inside the lift band (1/(m/s)).
  double lift_gain_per_mps = 0.25;
  /// Whether the pedals follow the plan (pedal_control.h): braking fed forward from the
  /// profile's deceleration, the throttle held inside the friction circle. Off, the speed error
  /// alone drives them: the classic model's AI, as its soak and hashes were measured with.
  bool feed_forward_pedals = true;
  /// Brake per m/s beyond the lift band (1/(m/s)): full braking 5 m/s over.
  double brake_gain_per_mps = 0.2;

  /// Out of a bend, the car this far wide of its line on the outside starts to lift (m): more
  /// than the steering's ordinary error (a few tenths of a metre)...
  double wide_lift_from_m = 0.4;
  /// ...and is off the throttle this much farther out (m): by 1.2 m wide, short of the 1.4 m
  /// between the car's side and the wall that the default edge margin leaves.
  double wide_lift_span_m = 0.8;
  /// Only in a bend: tighter than this (1/m), a 1 km radius.
  double wide_lift_min_curvature_per_m = 1.0 / 1000;
  /// ...and only cornering at this share of the lateral grip the plan corners with or more (-):
  /// the tires near what they give, where running wide means sliding, not a chosen line.
  double wide_lift_grip_share = 0.85;

  // --- The gearbox (gear_choice.h) ---

  /// Whether the AI picks its own gear through DriverInput's gear requests (the field's sim-model
  /// cars then run a manual box, race_field.cpp). Off, the box's automatic chooses: the classic
  /// model's AI, as its soak and hashes were measured with.
  bool chooses_gear = true;
  /// The gear below is taken once it turns the engine this far under the upshift point (rev/min):
  /// more than the engine gains in the 0.1 s shift (1st on the R8 turns ~380 rpm per m/s, so at
  /// 1 g of acceleration a shift adds ~380 rpm), so that a downshift is never followed by an
  /// upshift before the car has gained speed.
  double downshift_margin_rpm = 500;

  // --- Traffic: following, yielding, passing (traffic_rules.h, ai_driver.h's rules) ---

  /// Another car's width as the AI reckons it for lanes (m): the R8's 1.904 m body, rounded up.
  double car_width_m = 2.0;
  /// Clearance kept to a car alongside (m).
  double side_room_m = 0.8;
  /// Side to side closer than a body width plus this is touching (m).
  double in_line_room_m = 0.3;
  /// Kept off its line by a car alongside, the AI drops back this much below its speed (m/s).
  double yield_mps = 2.0;
  /// Closer than this along the road, two cars are level, and the one farther from the line
  /// yields (m).
  double yield_level_m = 2.5;
  /// Closer than this along the road counts as alongside (m): about a car's length.
  double alongside_m = 5.0;
  /// Cars farther ahead than this are ignored (m): 1 s at 215 km/h.
  double look_for_traffic_m = 60;
  /// Following: nose-to-nose gap kept at rest (m), a car's length and a little...
  double min_gap_m = 7;
  /// ...plus this much time at speed (s).
  double time_gap_s = 0.6;
  /// Closing speed allowed per metre of spare gap (1/s): closes a gap in about 2 s.
  double gap_gain_per_s = 0.5;
  /// Passes only a car this much slower than the line's speed where it is (m/s)...
  double held_up_mps = 1.5;
  /// ...for this long: a car braking for a corner is not holding me up (s)...
  double held_up_for_s = 1.0;
  /// ...and only from within this much of its following gap (m).
  double pass_from_m = 15;
  /// Pulled out this far towards the car's side, a pass is under way (m).
  double pass_under_way_m = 0.5;
  /// A pass needs this long at my speed past the car (s) without...
  double pass_room_s = 4;
  /// ...the line's speed falling below this share of mine (-): no braking zone ahead.
  double pass_no_brake_share = 0.85;
  /// Pulls out to pass only where the line ahead bends less than this (1/m): off its line in a
  /// bend the car is on a tighter path than its speed profile allows.
  double pass_max_curvature_per_m = 1.0 / 100;
  /// How far across from its line the AI pulls out to pass (m): a car's width and a metre.
  double pass_offset_m = 3.2;
  /// Off its line, the car's centre stays this far inside the road's edge (m).
  double pass_edge_room_m = 2.0;
  /// How fast the AI moves across the road to pass (m/s).
  double shift_rate_mps = 2.5;

  // --- Recovery: onto the line off the grid or after a reset (line_offset.h) ---

  /// How fast a car off its line moves onto it (m/s): the classic model's rigid tires would
  /// take a swerve across the road at once straight into the wall.
  double join_rate_mps = 4.0;
};

}  // namespace redline
