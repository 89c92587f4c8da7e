#pragma once
// The AI's gear, chosen as a racing driver chooses it and asked for through DriverInput's gear
// requests, as a player's paddles do (the field's AI cars run a manual box: race_field.cpp).
//
// The gear with the most force at the wheels at a speed is the lowest that turns the engine
// under its upshift point (car_limits.cpp's gearAt, the one the speed plan drives with). So:
//   up   when the engine passes the upshift point in this gear;
//   down as soon as the gear below would turn the engine under the upshift point less a margin,
//        which, braking for a corner, takes the box down one gear at a time as each lower one
//        becomes usable, so that the car leaves the bend in the gear the plan accelerates in
//        (the shift map held 5th or 6th at closed throttle through the braking and kicked down
//        one gear a shift only once the pedal went down, 4-9 km/h under the plan out of each bend).
// One request, then nothing until the shift is done (the gearbox takes one change at a time).

#include "sim/ai/car_limits.h"
#include "sim/driver_input.h"
#include "sim/vehicle/vehicle_state.h"

namespace redline {

/// `downshift_margin_rpm`: how far under the upshift point the gear below must turn before the
/// AI takes it, so that a downshift is never followed at once by an upshift. No request where
/// `limits` has no gears (the classic model's plan) or the car is in reverse.
GearRequest chooseGear(const CarLimits& limits, const VehicleState& state, double downshift_margin_rpm);

}  // namespace redline
