#pragma once
// What the tires give and hold where the road is banked, from the acceleration the car measures.
// The car's lateral_accel_g is its velocity's change across its own right axis (body_motion.h),
// gravity not in it; on a road banked φ (left edge up, so its right axis runs down the slope)
// gravity pulls the car along that axis by g·sin φ, and the tires give the rest. With a the
// horizontal acceleration to the right (the measured a_y ≈ a·cos φ):
//   lateral, in the road's plane   f_y = a_y − g·sin φ
//   normal, per unit mass          n   = g·cos φ + a·sin φ = g·cos φ + a_y·tan φ
// and the tires' grip grows with the load: the flat road's limit a_lat (at a normal load of g,
// plus the downforce) scales by n/g. On the Proving Ground's 10° turns at 210 km/h the car
// measures 1.0 g: the tires give 0.83 g of about a 1.16 g limit, where the flat road's sum said
// 1.0 of 1.0 and held the throttle at 0.40-0.65 (the cruise share and a little), 211 km/h where
// the plan asked 215. (The plan itself corners there as on a flat road: it does not yet know the
// slip drag that holding speed on the banking costs, which keeps the bound to 239 km/h.)
// On a flat road (φ = 0) f_y = a_y and the limit is a_lat, exactly.

namespace redline {

struct BankedGrip {
  double lateral_mps2 = 0;  ///< What the tires give across the road's plane, f_y (m/s², signed as a_y).
  double limit_mps2 = 0;    ///< What they hold there at the normal load, a_lat·n/g (m/s²).
};

/// `lateral_accel_mps2`: the car's measured a_y (positive right); `banking_rad`: the road's
/// (left edge up); `flat_limit_mps2`: the plan's lateral limit on a flat road at this speed.
BankedGrip bankedGrip(double lateral_accel_mps2, double banking_rad, double flat_limit_mps2);

}  // namespace redline
