#include "input/control_mapper.h"

#include <gtest/gtest.h>

namespace redline {
namespace {

constexpr double kDt = 0.1;

RawInputs pad(std::map<std::string, double> axes, std::set<std::string> buttons = {}, std::string guid = "pad1") {
  RawInputs r;
  r.devices.push_back({std::move(guid), std::move(buttons), std::move(axes)});
  return r;
}

ControlMapperSettings linear() {
  ControlMapperSettings s;
  s.steer_axis = s.throttle_axis = s.brake_axis = s.clutch_axis = AxisSettings{0.0, 1.0, 1.0, false};
  return s;
}

TEST(ControlMapper, ArrowKeysAndWasdRampByTheDefaults) {
  ControlMapper m(linear());
  RawInputs r;
  r.keys = {"Right", "W"};
  MappedInput out = m.update(r, kDt);
  EXPECT_NEAR(out.driver.steer, 0.25, 1e-6);    // 2.5/s for 0.1 s: not a step.
  EXPECT_NEAR(out.driver.throttle, 0.5, 1e-6);  // 5/s.
  r.keys = {"A", "Down"};
  out = m.update(r, kDt);
  EXPECT_NEAR(out.driver.steer, 0.0, 1e-6);     // Back to centre first.
  EXPECT_NEAR(out.driver.throttle, 0.0, 1e-6);  // Released at 10/s.
  EXPECT_NEAR(out.driver.brake, 0.5, 1e-6);
  out = m.update(r, kDt);
  EXPECT_NEAR(out.driver.steer, -0.25, 1e-6);
}

TEST(ControlMapper, TheDefaultPadStickAndTriggersAreShapedAxes) {
  ControlMapper m(linear());
  MappedInput out = m.update(pad({{"leftx", -0.6}, {"righttrigger", 0.8}, {"lefttrigger", 0.0}}), kDt);
  EXPECT_NEAR(out.driver.steer, -0.6, 1e-6);  // No ramp on an axis.
  EXPECT_NEAR(out.driver.throttle, 0.8, 1e-6);
  EXPECT_NEAR(out.driver.brake, 0.0, 1e-6);
}

TEST(ControlMapper, AWheelAndTheKeyboardTogetherTakeTheFurthest) {
  ControlMapper m(linear());
  RawInputs r = pad({{"leftx", 0.3}});
  r.keys = {"Left"};
  for (int i = 0; i < 3; ++i) m.update(r, kDt);  // Keyboard at -0.75 after 0.3 s.
  EXPECT_NEAR(m.update(r, kDt).driver.steer, -1.0, 1e-6);
  r.keys.clear();
  EXPECT_NEAR(m.update(r, kDt).driver.steer, -0.5, 1e-6);  // Keyboard returning, still further.
  EXPECT_NEAR(m.update(r, kDt).driver.steer, 0.3, 1e-6);   // At 0 now: the wheel.
}

TEST(ControlMapper, GearAndGameActionsFireOnThePressOnly) {
  ControlMapper m(linear());
  RawInputs r = pad({}, {"rightshoulder"});
  EXPECT_EQ(m.update(r, kDt).driver.gear, GearRequest::Up);
  EXPECT_EQ(m.update(r, kDt).driver.gear, GearRequest::None);  // Still held.
  r = pad({}, {});
  r.keys = {"Escape", "C"};
  MappedInput out = m.update(r, kDt);
  EXPECT_TRUE(out.pause);
  EXPECT_TRUE(out.camera);
  EXPECT_FALSE(out.reset_car);
  EXPECT_FALSE(m.update(r, kDt).pause);
  r.keys = {"Q", "Space"};
  out = m.update(r, kDt);
  EXPECT_EQ(out.driver.gear, GearRequest::Down);
  EXPECT_TRUE(out.driver.handbrake);
}

// The game window's keys (README, "Playing"): both gear keys of each pair, R and F, and V is not
// the camera (it toggles vsync in the window).
TEST(ControlMapper, DefaultKeysAreTheGameWindowsKeys) {
  const std::pair<const char*, GearRequest> gears[] = {{"E", GearRequest::Up},      {"X", GearRequest::Up},
                                                       {"Q", GearRequest::Down},    {"Z", GearRequest::Down},
                                                       {"R", GearRequest::Reverse}, {"F", GearRequest::Forward},
                                                       {"N", GearRequest::Neutral}};
  for (const auto& [key, gear] : gears) {
    ControlMapper m(linear());
    RawInputs r;
    r.keys = {key};
    EXPECT_EQ(m.update(r, kDt).driver.gear, gear) << key;
  }
  ControlMapper m(linear());
  RawInputs r;
  r.keys = {"V"};
  EXPECT_FALSE(m.update(r, kDt).camera);
  r.keys = {"C"};
  EXPECT_TRUE(m.update(r, kDt).camera);
  r.keys = {"Backspace"};
  EXPECT_TRUE(m.update(r, kDt).reset_car);
}

TEST(ControlMapper, ABindingForOneDeviceIgnoresAnother) {
  ControlMapperSettings s = linear();
  for (ControlBindings& cb : s.bindings) {
    if (cb.control == Control::Throttle) cb.sources = {*bindingFromText("axis:righty-@wheel")};
  }
  ControlMapper m(s);
  EXPECT_NEAR(m.update(pad({{"righty", -0.5}}, {}, "other"), kDt).driver.throttle, 0.0, 1e-6);
  EXPECT_NEAR(m.update(pad({{"righty", -0.5}}, {}, "wheel"), kDt).driver.throttle, 0.5, 1e-6);
}

TEST(ControlMapper, APedalBindingReadsTheWholeTravelOfItsAxis) {
  ControlMapperSettings s = linear();
  for (ControlBindings& cb : s.bindings) {
    if (cb.control == Control::Brake) cb.sources = {*bindingFromText("pedal:axis1-@w")};  // Rests at +1.
  }
  const double readings[][2] = {{1.0, 0.0}, {0.0, 0.5}, {-0.5, 0.75}, {-1.0, 1.0}};
  for (const auto& [raw, brake] : readings) {
    ControlMapper m(s);
    EXPECT_NEAR(m.update(pad({{"axis1", raw}}, {}, "w"), kDt).driver.brake, brake, 1e-6) << raw;
  }
}

}  // namespace
}  // namespace redline
