#pragma once
// `drive --ffb-log F.csv` (shared/CLI.md): the force-feedback signal of the first car over the
// run, as the feedback model (input/feedback) computes it each tick, sampled at 60 Hz.

#include <string>
#include <vector>

#include "core/error.h"
#include "input/feedback/feedback_model.h"

namespace redline {

struct FeedbackLogRow {
  double t_s = 0, lat_g = 0, long_g = 0;
  FeedbackForces forces;
};

/// Runs the model on every tick it is fed and keeps every `every_ticks`-th result.
class FeedbackLog {
 public:
  FeedbackLog(double tick_s, int every_ticks, FeedbackSettings settings = {})
      : model_(settings), tick_s_(tick_s), every_ticks_(every_ticks) {}
  void onTick(double t_s, const VehicleState& state, bool in_contact);
  [[nodiscard]] const std::vector<FeedbackLogRow>& rows() const { return rows_; }

 private:
  FeedbackModel model_;
  double tick_s_;
  int every_ticks_;
  long long ticks_ = 0;
  std::vector<FeedbackLogRow> rows_;
};

/// The CSV: t_s,lat_g,long_g,steer_force,throttle_force (the contract), then the terms that
/// make the steering force (aligning, collision, road) and the pad rumble. Written atomically.
Result<bool> writeFeedbackLog(const std::string& path, const std::vector<FeedbackLogRow>& rows);

}  // namespace redline
