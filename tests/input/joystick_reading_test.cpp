// A raw joystick's axes, buttons and hats by index, and a wheel's axes bound and driven
// through the control mapper as a pad's would be.
#include "input/joystick_reading.h"

#include <gtest/gtest.h>

#include "input/control_mapper.h"

namespace redline {
namespace {

TEST(JoystickReading, AxesButtonsAndHatsByIndex) {
  JoystickReading r{"03000000wheel", {0, 32767, -32768, -16384}, {false, true, false, true}, {1 | 2, 0}};
  const RawDevice d = rawDeviceFromJoystick(r);
  EXPECT_EQ(d.guid, "03000000wheel");
  ASSERT_EQ(d.axes.size(), 4u);
  EXPECT_DOUBLE_EQ(d.axes.at("axis0"), 0.0);
  EXPECT_DOUBLE_EQ(d.axes.at("axis1"), 1.0);
  EXPECT_DOUBLE_EQ(d.axes.at("axis2"), -1.0);  // −32768 clamps to full travel.
  EXPECT_NEAR(d.axes.at("axis3"), -0.5, 1e-4);
  EXPECT_EQ(d.buttons, (std::set<std::string>{"button1", "button3", "hat0up", "hat0right"}));
}

TEST(JoystickReading, AWheelsAxesDriveTheControlsTheyAreBoundTo) {
  ControlMapperSettings s;
  s.steer_axis = {0, 1, 1, false};
  s.throttle_axis = {0, 1, 1, false};
  for (ControlBindings& cb : s.bindings) {
    if (cb.control == Control::SteerLeft) cb.sources = {*bindingFromText("axis:axis0-@w")};
    if (cb.control == Control::SteerRight) cb.sources = {*bindingFromText("axis:axis0+@w")};
    // A pedal that reads −1 at rest and +1 pressed, over its whole travel.
    if (cb.control == Control::Throttle) cb.sources = {*bindingFromText("pedal:axis1+@w")};
    if (cb.control == Control::GearUp) cb.sources = {*bindingFromText("button:button5@w")};
  }
  ControlMapper m(s);
  RawInputs raw;
  raw.devices.push_back(rawDeviceFromJoystick({"w", {-16384, 32767}, {false, false, false, false, false, true}, {}}));
  const MappedInput out = m.update(raw, 0.01);
  EXPECT_NEAR(out.driver.steer, -0.5, 1e-3);
  EXPECT_NEAR(out.driver.throttle, 1.0, 1e-6);
  EXPECT_EQ(out.driver.gear, GearRequest::Up);
  raw.devices[0] = rawDeviceFromJoystick({"w", {0, 0}, {}, {}});
  EXPECT_NEAR(m.update(raw, 0.01).driver.throttle, 0.5, 1e-6);  // Half way down.
  raw.devices[0] = rawDeviceFromJoystick({"w", {0, -32768}, {}, {}});
  EXPECT_EQ(m.update(raw, 0.01).driver.throttle, 0.0f);  // At rest.
  raw.devices[0] = rawDeviceFromJoystick({"another", {0, 32767}, {}, {}});  // Another device: nothing.
  EXPECT_EQ(m.update(raw, 0.01).driver.throttle, 0.0f);
}

}  // namespace
}  // namespace redline
