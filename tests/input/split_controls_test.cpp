// Split screen's controls (input/split_controls.h): the keyboard halves share no key and leave
// the window's own keys alone; each player drives only with their half and their own device,
// devices given out in the order they were connected; the settings' pad bindings reach every
// player's device whatever GUID it has.

#include <gtest/gtest.h>

#include <set>

#include "input/split_controls.h"

namespace redline {
namespace {

std::set<std::string> keysOf(const std::vector<ControlBindings>& bindings) {
  std::set<std::string> keys;
  for (const ControlBindings& cb : bindings) {
    for (const Binding& b : cb.sources) {
      if (b.kind == SourceKind::Key) keys.insert(b.code);
    }
  }
  return keys;
}

TEST(SplitControls, TheKeyboardHalvesShareNoKeyAndLeaveTheWindowsKeys) {
  const std::set<std::string> left = keysOf(keyboardHalf(1)), right = keysOf(keyboardHalf(2));
  EXPECT_GE(left.size(), 12u);
  EXPECT_GE(right.size(), 12u);
  for (const std::string& k : left) EXPECT_EQ(right.count(k), 0u) << k << " is in both halves";
  // Escape (pause), F1 (controls), F11 (fullscreen), V (vsync), Tab: the window's.
  for (const char* window : {"Escape", "F1", "F11", "V", "Tab"}) {
    EXPECT_EQ(left.count(window), 0u) << window;
    EXPECT_EQ(right.count(window), 0u) << window;
  }
  // No key drives two controls within a half either.
  for (int player : {1, 2}) {
    std::size_t sources = 0;
    for (const ControlBindings& cb : keyboardHalf(player)) sources += cb.sources.size();
    EXPECT_EQ(sources, keysOf(keyboardHalf(player)).size()) << "player " << player;
  }
  // Every control is in each half (pause with no key), in a table settings.toml can hold.
  EXPECT_EQ(keyboardHalf(1).size(), static_cast<std::size_t>(Control::kCount));
  EXPECT_TRUE(keyboardHalf(3).empty());
}

TEST(SplitControls, EachPlayerDrivesWithTheirOwnHalfAndDevice) {
  SplitControls controls(3, ControlMapperSettings{}, {});
  RawInputs raw;
  raw.keys = {"W", "Left"};  // Player 1's throttle, player 2's steer left.
  RawDevice first_pad{"03000000aaaa", {}, {{"righttrigger", 0.0}}, false};
  RawDevice second_pad{"03000000aaaa", {}, {{"righttrigger", 1.0}}, false};  // Same make, same GUID.
  raw.devices = {first_pad, second_pad};
  for (int frame = 0; frame < 60; ++frame) controls.update(raw, 1.0 / 60);  // Keys ramp up.
  const DriverInput p1 = controls.tickInput(0), p2 = controls.tickInput(1), p3 = controls.tickInput(2);
  EXPECT_GT(p1.throttle, 0.9);
  EXPECT_NEAR(p1.steer, 0.0, 1e-9);
  EXPECT_LT(p2.steer, -0.5);
  // Player 2 holds the second pad's trigger: theirs, not player 1's (the first pad is at rest).
  EXPECT_GT(p2.throttle, 0.9);
  // Player 3 has no half and no third device: nothing.
  EXPECT_NEAR(p3.throttle, 0.0, 1e-9);
  EXPECT_NEAR(p3.steer, 0.0, 1e-9);

  // The first pad's trigger is player 1's; W released, player 1 still drives with it.
  raw.keys.clear();
  raw.devices[0].axes["righttrigger"] = 1.0;
  raw.devices[1].axes["righttrigger"] = 0.0;
  for (int frame = 0; frame < 60; ++frame) controls.update(raw, 1.0 / 60);
  EXPECT_GT(controls.tickInput(0).throttle, 0.9);
  EXPECT_NEAR(controls.tickInput(1).throttle, 0.0, 1e-9);
}

TEST(SplitControls, ACameraPressIsOnlyItsPlayers) {
  SplitControls controls(2, ControlMapperSettings{}, {});
  RawInputs raw;
  controls.update(raw, 1.0 / 60);
  raw.keys = {"C"};
  controls.update(raw, 1.0 / 60);
  EXPECT_TRUE(controls.mapped(0).camera);
  EXPECT_FALSE(controls.mapped(1).camera);
  raw.keys = {"Return"};
  controls.update(raw, 1.0 / 60);
  EXPECT_FALSE(controls.mapped(0).camera);
  EXPECT_TRUE(controls.mapped(1).camera);
}

TEST(SplitControls, APlayersHalfFromTheSettingsReplacesTheDefault) {
  std::vector<ControlBindings> mine = keyboardHalf(1);
  for (ControlBindings& cb : mine) {
    if (cb.control == Control::Throttle) cb.sources = {*bindingFromText("key:I")};
  }
  SplitControls controls(2, ControlMapperSettings{}, {mine});
  RawInputs raw;
  raw.keys = {"W"};
  for (int frame = 0; frame < 30; ++frame) controls.update(raw, 1.0 / 60);
  EXPECT_NEAR(controls.tickInput(0).throttle, 0.0, 1e-9);
  raw.keys = {"I"};
  for (int frame = 0; frame < 60; ++frame) controls.update(raw, 1.0 / 60);
  EXPECT_GT(controls.tickInput(0).throttle, 0.9);
}

}  // namespace
}  // namespace redline
