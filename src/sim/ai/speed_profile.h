#pragma once
// Target speeds along the racing line from what the car can do:
//   cornering   v ≤ √(a_lat / |κ|), a_lat = μ·(m·g + downforce(v)) / m
//   forwards    v²ᵢ₊₁ ≤ v²ᵢ + 2·a_drive(vᵢ)·s      (engine power and traction, less drag)
//   backwards   v²ᵢ ≤ v²ᵢ₊₁ + 2·a_brake(vᵢ₊₁)·s    (so every corner is braked for in time)
// with the longitudinal limits shrunk by the friction circle, √(1 − (a_y/a_lat)²), where the
// car is also cornering. Two laps of each pass settle the closed loop.

#include "sim/ai/car_limits.h"
#include "sim/ai/racing_line.h"

namespace redline {

/// Fills line.speed_mps, and line.limits with `limits`.
void fillSpeedProfile(RacingLine& line, const CarLimits& limits);

}  // namespace redline
