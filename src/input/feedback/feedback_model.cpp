#include "input/feedback/feedback_model.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace redline {
namespace {

constexpr double kSuspensionLowPassS = 0.1;   ///< Below ~1.6 Hz is body motion, not road (s).
constexpr double kRoughnessLowPassS = 0.05;   ///< Smooths the rectified road signal (s).
constexpr double kMinRumbleHz = 8, kMaxRumbleHz = 50;  ///< What wheels and pads render.

double clamp1(double x) { return std::isfinite(x) ? std::clamp(x, -1.0, 1.0) : 0.0; }

// One step of a first-order low-pass (core/low_pass.h's backward Euler) on a plain double.
double lowPass(double y, double x, double tau_s, double dt_s) { return y + (x - y) * dt_s / (tau_s + dt_s); }

}  // namespace

double FeedbackModel::aligningTerm(const VehicleState& state) const {
  double sum = 0;
  for (int i = 0; i < 2; ++i) {  // FL, FR.
    const WheelState& w = state.wheels[static_cast<std::size_t>(i)];
    if (!w.in_contact) continue;
    const double x = w.slip_angle_rad / s_.peak_slip_angle_rad;
    const double load = std::clamp(w.load_N / s_.nominal_wheel_load_N, 0.0, 2.0);
    sum += load * x * std::exp(0.5 * (1.0 - x * x));
  }
  return -0.5 * sum;
}

double FeedbackModel::roadRoughness(const VehicleState& state, double dt_s) {
  double rough = 0;
  for (int i = 0; i < 2; ++i) {
    const WheelState& w = state.wheels[static_cast<std::size_t>(i)];
    const double speed = (w.suspension_length_m - prev_susp_m_[i]) / dt_s;
    prev_susp_m_[i] = w.suspension_length_m;
    susp_speed_lp_[i] = lowPass(susp_speed_lp_[i], speed, kSuspensionLowPassS, dt_s);
    rough = std::max(rough, std::abs(speed - susp_speed_lp_[i]));  // High-passed.
  }
  roughness_ = lowPass(roughness_, rough, kRoughnessLowPassS, dt_s);
  return roughness_;
}

const FeedbackForces& FeedbackModel::update(const VehicleState& state, bool in_contact, double dt_s) {
  if (!(dt_s > 0)) return out_;
  if (!primed_) {
    prev_forward_mps_ = state.forward_speed_mps;
    prev_lateral_mps_ = state.lateral_speed_mps;
    for (int i = 0; i < 2; ++i) prev_susp_m_[i] = state.wheels[static_cast<std::size_t>(i)].suspension_length_m;
    primed_ = true;
  }
  // The jolt: decays, and a new contact sets it from this tick's velocity change (the impulse
  // Bullet's solver applied, divided by the mass), in the car's frame.
  const double decay = std::exp(-dt_s / s_.jolt_decay_s);
  jolt_steer_ *= decay;
  jolt_throttle_ *= decay;
  if (in_contact && !was_in_contact_) {
    jolt_steer_ = clamp1((state.lateral_speed_mps - prev_lateral_mps_) / s_.jolt_full_mps);
    jolt_throttle_ = clamp1((state.forward_speed_mps - prev_forward_mps_) / s_.jolt_full_mps);
  }
  was_in_contact_ = in_contact;
  prev_forward_mps_ = state.forward_speed_mps;
  prev_lateral_mps_ = state.lateral_speed_mps;

  const double amplitude = std::clamp(roadRoughness(state, dt_s) / s_.roughness_full_mps, 0.0, 1.0);
  const double hz = std::clamp(std::abs(state.forward_speed_mps) / s_.rumble_wavelength_m, kMinRumbleHz, kMaxRumbleHz);
  rumble_phase_ = std::fmod(rumble_phase_ + hz * dt_s, 1.0);

  out_.lateral = -s_.lateral_strength * state.lateral_accel_g / s_.full_scale_g;
  out_.aligning = s_.aligning_strength * aligningTerm(state);
  out_.collision_steer = s_.collision_strength * jolt_steer_;
  out_.collision_throttle = s_.collision_strength * jolt_throttle_;
  out_.road = s_.rumble_strength * amplitude * std::sin(2 * std::numbers::pi * rumble_phase_);
  out_.steer = clamp1(s_.gain * (out_.lateral + out_.aligning + out_.collision_steer + out_.road));
  out_.throttle = clamp1(s_.gain * (-s_.throttle_strength * state.longitudinal_accel_g / s_.full_scale_g +
                                    out_.collision_throttle));
  out_.rumble = std::clamp(s_.gain * (s_.rumble_strength * amplitude +
                                      s_.collision_strength * std::max(std::abs(jolt_steer_), std::abs(jolt_throttle_))),
                           0.0, 1.0);
  return out_;
}

}  // namespace redline
