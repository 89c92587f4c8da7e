#include "input/rebind.h"

#include <cmath>

namespace redline {
namespace {
constexpr double kEndRest = 0.5;  ///< An axis resting this far from 0 rests at an end.
}  // namespace

void RebindCapture::start(Control control) {
  control_ = control;
  state_ = State::Listening;
  waited_s_ = 0;
  rest_.clear();
  result_.reset();
}

void RebindCapture::cancel() {
  if (state_ == State::Listening) state_ = State::Cancelled;
}

void RebindCapture::tick(double dt_s) {
  if (state_ != State::Listening || !(dt_s > 0)) return;
  waited_s_ += dt_s;
  if (waited_s_ >= settings_.timeout_s) state_ = State::TimedOut;
}

void RebindCapture::keyPressed(const std::string& key_name) {
  if (state_ == State::Listening && !key_name.empty()) bind({SourceKind::Key, "keyboard", key_name, AxisDirection::Positive, false});
}

void RebindCapture::buttonPressed(const std::string& device, const std::string& button) {
  if (state_ == State::Listening && !button.empty()) bind({SourceKind::Button, device, button, AxisDirection::Positive, false});
}

void RebindCapture::axisMoved(const std::string& device, const std::string& axis, double value) {
  if (state_ != State::Listening || !std::isfinite(value)) return;
  const std::string id = device + "/" + axis;
  const auto [it, first] = rest_.try_emplace(id, value);
  if (first) return;
  const double moved = value - it->second;
  if (std::abs(moved) < settings_.axis_threshold) return;
  // An axis resting at one end (a raw pedal at −1 or +1) and moved towards the other is a
  // pedal: its whole travel counts, or half of it would read as nothing.
  const bool whole = std::abs(it->second) >= kEndRest && it->second * moved < 0;
  bind({SourceKind::Axis, device, axis, moved < 0 ? AxisDirection::Negative : AxisDirection::Positive, whole});
}

void RebindCapture::bind(Binding b) {
  result_ = std::move(b);
  state_ = State::Bound;
}

}  // namespace redline
