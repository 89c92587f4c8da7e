#include "app/net/own_car_prediction.h"

#include <algorithm>
#include <cmath>

#include "render/interpolate.h"

namespace redline::net {
namespace {

using Quat = std::array<double, 4>;  // x, y, z, w

Quat multiply(const Quat& a, const Quat& b) {
  return {a[3] * b[0] + a[0] * b[3] + a[1] * b[2] - a[2] * b[1], a[3] * b[1] - a[0] * b[2] + a[1] * b[3] + a[2] * b[0],
          a[3] * b[2] + a[0] * b[1] - a[1] * b[0] + a[2] * b[3], a[3] * b[3] - a[0] * b[0] - a[1] * b[1] - a[2] * b[2]};
}
Quat conjugate(const Quat& q) { return {-q[0], -q[1], -q[2], q[3]}; }

// The car's up axis (the rotation's third column) for a unit quaternion.
Vec3 upAxis(const Quat& q) {
  const double x = q[0], y = q[1], z = q[2], w = q[3];
  return {2 * (x * z + w * y), 2 * (y * z - w * x), 1 - 2 * (x * x + y * y)};
}

double length(const Vec3& v) { return std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z); }
Vec3 minus(const Vec3& a, const Vec3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }

}  // namespace

OwnCarPrediction::OwnCarPrediction(const Track& track, const CarSettings& car, const Pose& pose, int tick_hz,
                                   PredictionSettings settings)
    : settings_(settings), sim_(std::make_unique<Simulation>(tick_hz)), dt_s_(1.0 / tick_hz) {
  addTrackToWorld(sim_->world(), track);
  sim_->addVehicle(VehicleModel::Sim, car, pose);
  previous_ = state();
}

void OwnCarPrediction::placeAt(const Pose& pose) {
  sim_->vehicle(0).resetTo(pose);
  history_.clear();
  ahead_.reset();
  gear_mismatch_since_.reset();
  previous_ = state();
}

void OwnCarPrediction::step(std::uint32_t tick, const DriverInput& input) {
  // Ticks skipped (the window stalled past its catch-up): the history holds one entry a tick,
  // so what is before the gap is no longer comparable.
  if (!history_.empty() && tick != tick_ + 1) history_.clear();
  previous_ = state();
  sim_->step(input);
  tick_ = tick;
  std::optional<CarStateSnapshot> after = saveCarState(sim_->vehicle(0));
  if (!after) return;  // Not the sim model: nothing to reconcile with (the server races it only).
  history_.push_back({tick, input, std::move(*after)});
  while (history_.size() > settings_.history_ticks) history_.pop_front();
  if (ahead_ && ahead_->first <= tick) {
    const std::pair<std::uint32_t, CarSnapshot> due = *ahead_;
    ahead_.reset();
    reconcile(due.first, due.second);
  }
}

void OwnCarPrediction::reconcile(std::uint32_t applied_tick, const CarSnapshot& server) {
  if (!history_.empty() && applied_tick > history_.back().tick) {
    if (!ahead_ || ahead_->first < applied_tick) ahead_ = std::make_pair(applied_tick, server);
    return;
  }
  if (history_.empty() || applied_tick < history_.front().tick) {
    ++stats_.missed;
    return;
  }
  const std::size_t at = applied_tick - history_.front().tick;  // One entry per tick, in order.
  Entry& then = history_[at];
  const Vec3 server_p{server.x_m, server.y_m, server.z_m};
  const Vec3 server_v{server.vx_mps, server.vy_mps, server.vz_mps};
  const double error_m = length(minus(then.after.body.position, server_p));
  const double error_mps = length(minus(then.after.body.velocity_mps, server_v));
  ++stats_.compared;
  stats_.sum_error_m += error_m;
  stats_.max_error_m = std::max(stats_.max_error_m, error_m);
  // The gears at that tick. Neutral on the server mid-race is its put-back (or our first gear
  // lost), which put_back_watch.h judges and answers with the whole car.
  bool gear_due = false;
  if (then.after.sim) {
    if (server.gear != 0 && server.gear != then.after.sim->gearbox.gear()) {
      ++stats_.gear_mismatched;
      if (!gear_mismatch_since_ || *gear_mismatch_since_ > applied_tick) gear_mismatch_since_ = applied_tick;
      const double for_s = static_cast<double>(applied_tick - *gear_mismatch_since_) * dt_s_;
      gear_due = settings_.gear_mismatch_s > 0 && for_s >= settings_.gear_mismatch_s;
    } else {
      gear_mismatch_since_.reset();
    }
  }
  if (!gear_due && error_m <= settings_.tolerance_m && error_mps <= settings_.tolerance_mps) return;
  ++stats_.corrections;
  if (gear_due) {
    // The server's gear, engaged, no shift under way: its driver shifts from there.
    then.after.sim->gearbox.engage(server.gear);
    then.after.sim->state.gear = server.gear;
    then.after.sim->state.target_gear = server.gear;
    gear_mismatch_since_.reset();
    ++stats_.gear_corrections;
  }

  // What is drawn now (before the correction), to fade from.
  const VehicleState before = drawn(1.0);
  // The server's body at that tick; its yaw rate about the car's up axis replaces ours, the
  // roll and pitch rates (not sent) stay our own.
  const Quat q{server.orientation[0], server.orientation[1], server.orientation[2], server.orientation[3]};
  const Vec3 up = upAxis(q);
  Vec3 w = then.after.body.angular_velocity_radps;
  const double about_up = w.x * up.x + w.y * up.y + w.z * up.z;
  const double wanted = -server.yaw_rate_radps;  // Yaw rate is positive turning right: -ω·up.
  w = {w.x + (wanted - about_up) * up.x, w.y + (wanted - about_up) * up.y, w.z + (wanted - about_up) * up.z};
  then.after.body = bodyAt(server_p, q, server_v, w);
  restoreCarState(sim_->vehicle(0), then.after);
  // Our inputs since, simulated again; the history takes the corrected states.
  for (std::size_t k = at + 1; k < history_.size(); ++k) {
    previous_ = state();
    sim_->step(history_[k].input);
    ++stats_.resimulated_ticks;
    if (std::optional<CarStateSnapshot> s = saveCarState(sim_->vehicle(0))) history_[k].after = std::move(*s);
  }
  if (at + 1 == history_.size()) previous_ = state();
  // The error to fade: what was drawn less the corrected car, unless it is a reset's jump.
  const VehicleState& now = state();
  const Vec3 d = minus(before.position, now.position);
  if (length(d) > settings_.snap_beyond_m) {
    offset_m_ = {};
    offset_rotation_ = {0, 0, 0, 1};
  } else {
    offset_m_ = d;
    offset_rotation_ = multiply(before.orientation, conjugate(now.orientation));
  }
  corrected_at_tick_ = tick_;
}

DrawnCar OwnCarPrediction::drawnCar() const {
  DrawnCar d;
  d.previous = previous_;
  d.state = state();
  d.offset_m = offset_m_;
  d.offset_rotation = offset_rotation_;
  d.tick = tick_;
  d.corrected_at_tick = corrected_at_tick_;
  d.tick_s = dt_s_;
  d.blend_s = settings_.blend_s;
  return d;
}

VehicleState DrawnCar::at(double alpha) const {
  VehicleState s = interpolate(previous, state, alpha);
  // The fade's clock starts at the last tick's pose as the correction saw it (alpha 1 of the
  // tick it came in), so the car drawn then is the car drawn before it.
  const double since_s = std::max(0.0, static_cast<double>(tick - corrected_at_tick) - 1 + alpha) * tick_s;
  const double left = blend_s > 0 ? std::clamp(1.0 - since_s / blend_s, 0.0, 1.0) : 0.0;
  if (left <= 0) return s;
  s.position = {s.position.x + offset_m.x * left, s.position.y + offset_m.y * left, s.position.z + offset_m.z * left};
  // The rotation's share `left` of the way from none to the whole error (nlerp, as interpolate.h).
  VehicleState none = s, all = s;
  all.orientation = multiply(offset_rotation, s.orientation);
  s.orientation = interpolate(none, all, left).orientation;
  return s;
}

}  // namespace redline::net
