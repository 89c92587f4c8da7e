#pragma once
// The player's hands, from the window's frame loop to the window client's network thread
// (net_window_thread.h): the frame loop posts what the controls say once a frame; the thread
// takes an input at each of its 240 Hz ticks. The held controls (steer, pedals, handbrake) are
// the latest posted, so a slow frame loop only makes them coarser in time, never late or
// bunched; a gear request is an event, kept until one tick takes it, so a frame's Up is neither
// lost to the next frame's None nor taken by two ticks.

#include <cstdint>
#include <mutex>

#include "sim/driver_input.h"

namespace redline::net {

class InputMailbox {
 public:
  /// The frame loop, once a frame: the controls as they are now.
  void post(const DriverInput& input);
  /// The network thread, once a tick: the latest controls, and the gear request once.
  DriverInput take();
  /// Frames posted so far.
  [[nodiscard]] std::int64_t posted() const;

 private:
  mutable std::mutex mutex_;
  DriverInput latest_;
  GearRequest gear_ = GearRequest::None;
  std::int64_t posted_ = 0;
};

}  // namespace redline::net
