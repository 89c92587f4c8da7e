#pragma once
// The other cars of a LAN race as the window client draws them (docs/design.md, "LAN races"):
// interpolated between the two snapshots around a moment `delay_s` behind the server's newest,
// so that a late or lost snapshot (30 a second) still leaves one either side of what is drawn.
// Server time is estimated from the snapshots' ticks and their arrival: the offset between the
// two is smoothed, so the arrival's jitter does not shake the cars.

#include <deque>
#include <vector>

#include "app/net/race_messages.h"
#include "sim/vehicle/vehicle_state.h"

namespace redline::net {

class RemoteCars {
 public:
  /// `delay_s`: how far behind the newest snapshot the cars are drawn (2 snapshot intervals).
  RemoteCars(double tick_s, double delay_s) : tick_s_(tick_s), delay_s_(delay_s) {}

  /// A snapshot that arrived at `arrived_s` (the client's clock); older than the newest: dropped.
  void add(const Snapshot& snapshot, double arrived_s);
  /// Every car at `now_s` (the client's clock), interpolated; empty before the first snapshot.
  /// Cars' wheels are the caller's to fill (a snapshot has none).
  [[nodiscard]] std::vector<VehicleState> at(double now_s) const;
  /// The server tick being drawn at `now_s` (fractional).
  [[nodiscard]] double drawnTick(double now_s) const;
  [[nodiscard]] const Snapshot* newest() const { return buffer_.empty() ? nullptr : &buffer_.back(); }

 private:
  double tick_s_, delay_s_;
  std::deque<Snapshot> buffer_;
  bool have_offset_ = false;
  double offset_s_ = 0;  ///< Client time less server time (tick × tick_s), smoothed.
};

}  // namespace redline::net
