#pragma once
// Running wide of its line on the outside of a bend, the car's tires are past what they give
// (the front ones, lightened by the throttle's load transfer, push): the AI lifts, as a driver
// does when the road runs out, so that the grip the throttle took goes back to turning the car.

#include "sim/ai/ai_driver_settings.h"
#include "sim/ai/line_position.h"
#include "sim/ai/racing_line.h"
#include "sim/vehicle/vehicle_state.h"

namespace redline {

/// The share of the throttle to take off (0..1) for a car `state` at `at`, whose line followed
/// is `line_now_m` (the racing line and the join) and `shift_m` more, left of the road's centre.
double wideLiftShare(const RacingLine& r, const AiDriverSettings& s, const VehicleState& state, const LinePosition& at,
                     double speed_mps, double line_now_m, double shift_m);

}  // namespace redline
