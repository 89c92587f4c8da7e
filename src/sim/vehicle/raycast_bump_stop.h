#pragma once
// The bump stop btRaycastVehicle lacks. Bullet clamps a wheel's suspension length at max travel
// but puts no force there: compressed further, the spring force stops growing and the body sinks
// through the "stop" until its floor carries the car. On the proving ground's 10° bank at 200+ km/h
// the inside wheels ran on that clamp for seconds and the body rolled 6° past the bank on its
// floor's edge (issue 16's rollover soak).
//
// The stop is a stiff spring from max travel on, as the sim model's (suspension.h):
//   x = (rest − max travel) − (hit distance − radius),   F = k_stop · max(0, x)
// applied along the contact normal at the contact, where Bullet applies the spring's force.

class btRigidBody;
struct btWheelInfo;

namespace redline {

/// Compression of a wheel past its max travel (m), from its latest ray; 0 when not past it or
/// not in contact.
double bumpStopCompressionM(const btWheelInfo& wheel);

/// Pushes `body` at the wheel's contact for one step of `dt_s` and returns the stop's force (N),
/// which the tire carries as load. `rate_N_per_m` 0: no stop, 0 returned.
double applyBumpStop(btRigidBody& body, const btWheelInfo& wheel, double rate_N_per_m, double dt_s);

}  // namespace redline
