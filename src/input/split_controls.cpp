#include "input/split_controls.h"

#include <algorithm>

namespace redline {

namespace {

Binding key(const char* name) { return {SourceKind::Key, "keyboard", name, AxisDirection::Positive, false}; }

}  // namespace

std::vector<ControlBindings> keyboardHalf(int player) {
  // Two people at one keyboard sit side by side: player 1's left hand on WASD with the keys
  // round it, player 2's right hand on the arrows with the keys above and left of them. No key
  // is in both halves, nor is one the window's own (Escape, F1, F11, V, Tab): tests check both.
  if (player == 1) {
    return {
        {Control::SteerLeft, {key("A")}},      {Control::SteerRight, {key("D")}},
        {Control::Throttle, {key("W")}},       {Control::Brake, {key("S")}},
        {Control::Clutch, {key("Left Shift")}}, {Control::Handbrake, {key("Space")}},
        {Control::GearUp, {key("E")}},         {Control::GearDown, {key("Q")}},
        {Control::Reverse, {key("R")}},        {Control::Forward, {key("F")}},
        {Control::Neutral, {key("X")}},        {Control::Camera, {key("C")}},
        {Control::ResetCar, {key("G")}},  {Control::Pause, {}},
    };
  }
  if (player == 2) {
    return {
        {Control::SteerLeft, {key("Left")}},    {Control::SteerRight, {key("Right")}},
        {Control::Throttle, {key("Up")}},       {Control::Brake, {key("Down")}},
        {Control::Clutch, {key("Right Alt")}},  {Control::Handbrake, {key("Right Ctrl")}},
        {Control::GearUp, {key("Right Shift")}}, {Control::GearDown, {key("/")}},
        {Control::Reverse, {key(".")}},         {Control::Forward, {key(";")}},
        {Control::Neutral, {key(",")}},         {Control::Camera, {key("Return")}},
        {Control::ResetCar, {key("Backspace")}}, {Control::Pause, {}},
    };
  }
  return {};
}

std::vector<ControlBindings> splitPlayerBindings(const std::vector<ControlBindings>& half,
                                                 const std::vector<ControlBindings>& shared) {
  std::vector<ControlBindings> out;
  for (int c = 0; c < static_cast<int>(Control::kCount); ++c) {
    const auto control = static_cast<Control>(c);
    // Pause is the window's (Escape pauses everyone), but a pad's Start pauses too.
    ControlBindings mine{control, {}};
    for (const ControlBindings& h : half) {
      if (h.control != control) continue;
      for (const Binding& b : h.sources) {
        if (b.kind == SourceKind::Key) mine.sources.push_back(b);
      }
    }
    for (const ControlBindings& s : shared) {
      if (s.control != control) continue;
      for (const Binding& b : s.sources) {
        if (b.kind == SourceKind::Key) continue;
        Binding any = b;
        any.device.clear();  // Whichever device is the player's (splitPlayerInputs).
        if (std::find(mine.sources.begin(), mine.sources.end(), any) == mine.sources.end()) mine.sources.push_back(any);
      }
    }
    out.push_back(std::move(mine));
  }
  return out;
}

RawInputs splitPlayerInputs(const RawInputs& raw, int player) {
  RawInputs out;
  out.keys = raw.keys;
  if (player >= 0 && static_cast<std::size_t>(player) < raw.devices.size()) {
    out.devices.push_back(raw.devices[static_cast<std::size_t>(player)]);
  }
  return out;
}

SplitControls::SplitControls(int players, const ControlMapperSettings& base,
                             const std::vector<std::vector<ControlBindings>>& halves) {
  for (int k = 0; k < std::clamp(players, 1, kMaxSplitPlayers); ++k) {
    ControlMapperSettings mine = base;
    const std::vector<ControlBindings> half =
        static_cast<std::size_t>(k) < halves.size() ? halves[static_cast<std::size_t>(k)] : keyboardHalf(k + 1);
    mine.bindings = splitPlayerBindings(half, base.bindings);
    players_.push_back(Player{ControlMapper(mine), {}, {}, GearRequest::None, 1, 0, 0});
  }
}

void SplitControls::update(const RawInputs& raw, double dt_s) {
  for (std::size_t k = 0; k < players_.size(); ++k) {
    Player& p = players_[k];
    p.mapped = p.mapper.update(splitPlayerInputs(raw, static_cast<int>(k)), dt_s);
    if (p.mapped.driver.gear != GearRequest::None) p.pending_gear = p.mapped.driver.gear;
  }
}

DriverInput SplitControls::tickInput(int k) {
  Player& p = players_[static_cast<std::size_t>(k)];
  DriverInput in = p.mapped.driver;
  in.gear = p.pending_gear;
  p.pending_gear = GearRequest::None;
  return p.reverse.apply(p.mapper.settings().brake_reverse, in, p.gear, p.forward_speed_mps, p.tick_s);
}

void SplitControls::observeCar(int k, int gear, double forward_speed_mps, double dt_s) {
  Player& p = players_[static_cast<std::size_t>(k)];
  p.gear = gear;
  p.forward_speed_mps = forward_speed_mps;
  p.tick_s = dt_s;
  p.mapper.setRoadSpeed(forward_speed_mps);
}

}  // namespace redline
