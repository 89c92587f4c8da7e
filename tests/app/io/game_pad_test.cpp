// A pad through the game window's own input path: SDL 2.26's virtual joystick attached as a game
// controller (SDL_JoystickAttachVirtualEx, SDL_JOYSTICK_TYPE_GAMECONTROLLER, which SDL maps
// itself: a:b0 .. righttrigger:a5), opened by GameControls as any pad is, read through the default
// bindings: the right trigger drives the throttle, the left stick steers, Start pauses, RB asks
// for a gear. And the labels the Settings and the controls overlay show for those bindings are
// the pads' glyph names. Skipped, saying why, where SDL cannot start its controller subsystem.
#include <gtest/gtest.h>

#include <algorithm>

#include "app/io/game_controls.h"
#include "input/binding_label.h"

#include "app/virtual_pad.h"

namespace redline {
namespace {

class GamePadTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (SDL_Init(SDL_INIT_JOYSTICK | SDL_INIT_GAMECONTROLLER) != 0) GTEST_SKIP() << "no SDL controllers: " << SDL_GetError();
    index_ = test::attachVirtualPad();
    ASSERT_GE(index_, 0) << SDL_GetError();
    ASSERT_TRUE(SDL_IsGameController(index_)) << "SDL did not map its virtual game controller";
  }
  void TearDown() override {
    if (index_ >= 0) SDL_JoystickDetachVirtual(index_);
    SDL_Quit();
  }
  static SDL_Joystick* joystickOf(const GameControls& c) {
    return SDL_GameControllerGetJoystick(c.pads().pads().back().controller);
  }
  // The virtual pad's axes and buttons are the controller's own indices (SDL's mapping above).
  static void axis(SDL_Joystick* j, SDL_GameControllerAxis a, Sint16 v) { SDL_JoystickSetVirtualAxis(j, a, v); }
  static void button(SDL_Joystick* j, SDL_GameControllerButton b, bool down) {
    SDL_JoystickSetVirtualButton(j, b, down ? SDL_PRESSED : SDL_RELEASED);
  }

  int index_ = -1;
};

TEST_F(GamePadTest, TheTriggerDrivesTheStickSteersStartPausesAndRBShiftsUp) {
  GameControls controls{ControlMapperSettings{}};
  ASSERT_EQ(controls.pads().pads().size(), 1u);
  EXPECT_EQ(controls.pads().pads().back().name, "Redline test pad");
  SDL_Joystick* j = joystickOf(controls);
  ASSERT_NE(j, nullptr);
  const MappedInput rest = controls.frame(0.01);
  EXPECT_EQ(rest.driver.throttle, 0.0f);
  EXPECT_EQ(rest.driver.steer, 0.0f);

  axis(j, SDL_CONTROLLER_AXIS_TRIGGERRIGHT, 32767);
  axis(j, SDL_CONTROLLER_AXIS_LEFTX, -32768);
  SDL_GameControllerUpdate();
  MappedInput driving = controls.frame(0.01);
  for (int frame = 0; frame < 100; ++frame) driving = controls.frame(0.01);  // Past any steering ramp.
  EXPECT_NEAR(driving.driver.throttle, 1.0, 1e-3);
  EXPECT_LT(driving.driver.steer, -0.5f) << "the stick held left steers left";
  EXPECT_NEAR(controls.tickInput().throttle, 1.0, 1e-3);

  // A virtual pad's trigger is a whole joystick axis: SDL maps -32768..32767 onto the trigger's
  // 0..1, so let go it is at -32768.
  axis(j, SDL_CONTROLLER_AXIS_TRIGGERRIGHT, -32768);
  axis(j, SDL_CONTROLLER_AXIS_TRIGGERLEFT, 32767);
  axis(j, SDL_CONTROLLER_AXIS_LEFTX, 32767);
  button(j, SDL_CONTROLLER_BUTTON_START, true);
  button(j, SDL_CONTROLLER_BUTTON_RIGHTSHOULDER, true);
  SDL_GameControllerUpdate();
  const MappedInput pressed = controls.frame(0.01);  // The buttons act on the frame they go down.
  EXPECT_TRUE(pressed.pause);
  EXPECT_EQ(pressed.driver.gear, GearRequest::Up);
  MappedInput braking = pressed;
  for (int frame = 0; frame < 100; ++frame) braking = controls.frame(0.01);  // The pedals' own ramps.
  EXPECT_FALSE(braking.pause);  // Held: one press.
  EXPECT_EQ(braking.driver.throttle, 0.0f);
  EXPECT_NEAR(braking.driver.brake, 1.0, 1e-3);
  EXPECT_GT(braking.driver.steer, 0.5f) << "the stick held right steers right";
}

TEST(GamePadLabels, TheDefaultPadBindingsReadAsThePadsGlyphs) {
  std::vector<std::string> pad_labels;
  for (const ControlBindings& cb : defaultBindings()) {
    for (const Binding& b : cb.sources) {
      const std::string text = bindingText(b);
      if (text.rfind("axis:", 0) == 0 || text.rfind("button:", 0) == 0) {
        const std::string label = bindingLabel(b);
        EXPECT_EQ(label.find(':'), std::string::npos) << text << " reads " << label << ": an id, not a glyph";
        pad_labels.push_back(label);
      }
    }
  }
  ASSERT_FALSE(pad_labels.empty());
  const auto has = [&](const std::string& s) { return std::find(pad_labels.begin(), pad_labels.end(), s) != pad_labels.end(); };
  EXPECT_TRUE(has("Right trigger (RT / R2)"));
  EXPECT_TRUE(has("Left trigger (LT / L2)"));
  EXPECT_TRUE(has("B / Circle"));
  EXPECT_TRUE(has("Menu / Options"));
}

}  // namespace
}  // namespace redline
