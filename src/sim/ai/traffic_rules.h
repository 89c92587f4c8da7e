#pragma once
// The AI's traffic rules (ai_driver.h lists them): follow a car ahead in my lane at a time gap,
// pass one that holds me up where the road allows, keep my line clear of a car beside me, and
// yield when kept off my line. The result bounds the driver's speed and says where across the
// road its line should go; the driver's pace never depends on the other cars otherwise (no
// rubber-banding).

#include <vector>

#include "sim/ai/ai_driver_settings.h"
#include "sim/ai/line_position.h"
#include "sim/ai/racing_line.h"
#include "sim/track/centerline.h"

namespace redline {

/// Another car as the AI sees it.
struct TrafficCar {
  double lap_distance_m = 0;
  double lateral_m = 0;   ///< Left of the centre (m).
  double speed_mps = 0;
};

/// What the car is doing, as the rules need it.
struct TrafficSituation {
  LinePosition at;
  double lap_distance_m = 0;
  double speed_mps = 0;
  double line_now_m = 0;  ///< Where the line alone (and the join) puts me, left of the centre (m).
  double shift_m = 0;     ///< How far I am shifted off it now (m).
};

struct TrafficPlan {
  double speed_cap_mps = 1e9;  ///< No faster than this (m/s): following or yielding.
  double wanted_shift_m = 0;   ///< Where to shift off my line, to pass or hold my place (m).
  double lo_m = 0, hi_m = 0;   ///< Where my line may go across the road, for the cars beside me (m).
};

class TrafficRules {
 public:
  /// The rules applied to `traffic` this tick (`dt_s` long) for a car `body_width_m` wide.
  TrafficPlan plan(const Centerline& c, const RacingLine& r, const AiDriverSettings& s, double body_width_m,
                   const TrafficSituation& me, const std::vector<TrafficCar>& traffic, double dt_s);

  void reset() { held_up_s_ = 0; }

 private:
  double held_up_s_ = 0;  // How long a car ahead has held me up (s).
};

}  // namespace redline
