#pragma once
// The telemetry panel (T in the game): speed, rpm, throttle and brake, lateral and longitudinal
// g and tire slip, each plotted against distance into the lap, the lap being driven over the
// best lap. Needs a current ImGui frame.

#include "sim/race/lap_trace.h"

namespace redline {

/// `best` may be null (no best lap yet). `lap_length_m` sets the plots' distance axis.
void drawTelemetryPanel(const LapTrace& current, const LapTrace* best, double lap_length_m);

}  // namespace redline
