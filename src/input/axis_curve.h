#pragma once
// How a raw controller axis becomes a control value: inversion, deadzone, saturation and a
// gamma (linearity) curve, for centred axes (a wheel or a stick: -1..1) and for pedals (0..1).
// Pure functions of the settings, so the mapping is unit-tested without a device.

namespace redline {

struct AxisSettings {
  double deadzone = 0.05;    ///< |x| below this reads 0 (fraction of full travel, 0..0.9).
  double saturation = 1.0;   ///< |x| at and above this reads full (fraction, > deadzone, <= 1).
  double gamma = 1.0;        ///< Output = t^gamma of the travel t past the deadzone (> 0).
                             ///< 1 is linear; > 1 is finer near the centre.
  bool inverted = false;     ///< Flip the axis before anything else.
};

/// A centred axis, raw in -1..1 (values outside are clamped), to -1..1:
///   t = clamp((|x| - deadzone) / (saturation - deadzone), 0, 1),  out = sign(x) * t^gamma.
/// The deadzone is taken off, not cut out, so the output starts from 0 at its edge (no step).
double shapeCentredAxis(double raw, const AxisSettings& settings);

/// A pedal, raw travel 0..1 (0 released), to 0..1 with the same deadzone/saturation/gamma.
double shapePedal(double travel, const AxisSettings& settings);

}  // namespace redline
