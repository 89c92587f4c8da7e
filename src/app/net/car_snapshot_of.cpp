#include "app/net/car_snapshot_of.h"

#include <algorithm>

#include "sim/race/race_field.h"

namespace redline::net {

CarSnapshot carSnapshotOf(const RaceField& field, std::size_t i, bool ai) {
  const VehicleState& s = field.state(i);
  CarSnapshot c;
  c.x_m = static_cast<float>(s.position.x);
  c.y_m = static_cast<float>(s.position.y);
  c.z_m = static_cast<float>(s.position.z);
  for (std::size_t k = 0; k < 4; ++k) c.orientation[k] = static_cast<float>(s.orientation[k]);
  c.vx_mps = static_cast<float>(s.velocity.x);
  c.vy_mps = static_cast<float>(s.velocity.y);
  c.vz_mps = static_cast<float>(s.velocity.z);
  c.yaw_rate_radps = static_cast<float>(s.yaw_rate_radps);
  c.forward_speed_mps = static_cast<float>(s.forward_speed_mps);
  c.lateral_accel_g = static_cast<float>(s.lateral_accel_g);
  c.engine_rpm = static_cast<float>(s.engine_rpm);
  c.gear = static_cast<std::int8_t>(std::clamp(s.gear, -1, 10));
  c.shifting = s.shifting;
  c.ai = ai;
  c.lap_distance_m = static_cast<float>(field.progress(i).lapDistanceM());
  if (const RaceControl* rc = field.control()) {
    const CarStanding& st = rc->standing(static_cast<int>(i));
    c.status = st.status;
    c.laps = static_cast<std::uint16_t>(std::clamp(st.laps_completed, 0, kMaxLaps + 1));
    c.position = static_cast<std::uint8_t>(std::clamp(st.position, 1, static_cast<int>(field.cars())));
  }
  return c;
}

}  // namespace redline::net
