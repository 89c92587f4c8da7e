#pragma once
// What a LAN client sends of its inputs (docs/design.md, "LAN races"): every kSendEveryTicks
// ticks, the last kInputsPerSend ticks' inputs, tagged with the last one's tick, so that each
// tick goes twice and one lost packet loses none. The headless client (race_client.cpp) and the
// window's link (window_link.cpp) both batch with this.
//
// The server reads a batch's inputs as consecutive ticks ending at its tick
// (RaceServer::queueInputs). A client that skips ticks (behind its clock past its catch-up, its
// thread starved of CPU) had, before, the inputs from before the skip still in its history, and
// sent them as the first ticks after it: the server's car took up to 7 ticks of steering and
// throttle from a quarter of a second and more before. A gap in the ticks starts the history
// again.

#include <cstdint>
#include <deque>
#include <optional>

#include "app/net/race_messages.h"

namespace redline::net {

class InputBatcher {
 public:
  static constexpr int kSendEveryTicks = 4;          ///< 60 messages a second at 240 Hz...
  static constexpr std::size_t kInputsPerSend = 8;   ///< ...each with the last 8 ticks.

  /// Tick `tick`'s input; the batch to send now, every kSendEveryTicks ticks.
  std::optional<InputBatch> add(std::uint32_t tick, const DriverInput& input) {
    if (last_tick_ && tick != *last_tick_ + 1) history_.clear();  // Skipped ticks: none of theirs.
    last_tick_ = tick;
    history_.push_back(input);
    while (history_.size() > kInputsPerSend) history_.pop_front();
    if (tick % kSendEveryTicks != 0) return std::nullopt;
    InputBatch batch;
    batch.last_tick = tick;
    batch.inputs.assign(history_.begin(), history_.end());
    return batch;
  }

 private:
  std::deque<DriverInput> history_;
  std::optional<std::uint32_t> last_tick_;
};

}  // namespace redline::net
