#include "app/cli/ffb_log.h"

#include <cstdio>

#include "assets/records/atomic_write.h"

namespace redline {

void FeedbackLog::onTick(double t_s, const VehicleState& state, bool in_contact) {
  const FeedbackForces& f = model_.update(state, in_contact, tick_s_);
  if (++ticks_ % every_ticks_ == 0) rows_.push_back({t_s, state.lateral_accel_g, state.longitudinal_accel_g, f});
}

Result<bool> writeFeedbackLog(const std::string& path, const std::vector<FeedbackLogRow>& rows) {
  std::string text = "t_s,lat_g,long_g,steer_force,throttle_force,aligning,collision,road,rumble\n";
  char line[192];
  for (const FeedbackLogRow& r : rows) {
    const FeedbackForces& f = r.forces;
    std::snprintf(line, sizeof line, "%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f\n", r.t_s, r.lat_g,
                  r.long_g, f.steer, f.throttle, f.aligning, f.collision_steer, f.road, f.rumble);
    text += line;
  }
  return writeFileAtomically(path, text, "--ffb-log");
}

}  // namespace redline
