#include "app/net/net_window_input.h"

namespace redline::net {

void InputMailbox::post(const DriverInput& input) {
  const std::lock_guard<std::mutex> lock(mutex_);
  latest_ = input;
  latest_.gear = GearRequest::None;
  // A newer request replaces one not yet taken (two within a tick: the later is what was meant).
  if (input.gear != GearRequest::None) gear_ = input.gear;
  ++posted_;
}

DriverInput InputMailbox::take() {
  const std::lock_guard<std::mutex> lock(mutex_);
  DriverInput in = latest_;
  in.gear = gear_;
  gear_ = GearRequest::None;
  return in;
}

std::int64_t InputMailbox::posted() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return posted_;
}

}  // namespace redline::net
