// The game window's controls with SDL's virtual joystick standing in for an unmapped wheel:
// its button reaches the car through the bindings as a gear request that waits for the next
// tick, and while a rebind capture listens the wheel feeds the capture instead of the car.
// Skipped, saying why, where SDL cannot start its joystick subsystem.
#include "app/io/game_controls.h"

#include <gtest/gtest.h>

namespace redline {
namespace {

class GameControlsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (SDL_Init(SDL_INIT_JOYSTICK | SDL_INIT_GAMECONTROLLER) != 0) GTEST_SKIP() << "no SDL joysticks: " << SDL_GetError();
    index_ = SDL_JoystickAttachVirtual(SDL_JOYSTICK_TYPE_WHEEL, 3, 8, 0);
    ASSERT_GE(index_, 0) << SDL_GetError();
    if (SDL_IsGameController(index_)) GTEST_SKIP() << "this SDL maps its virtual joystick as a game controller";
    for (ControlBindings& cb : settings_.bindings) {
      if (cb.control == Control::GearUp) cb.sources = {*bindingFromText("button:button3")};
      if (cb.control == Control::Throttle) cb.sources = {*bindingFromText("pedal:axis1+")};
    }
    settings_.throttle_axis = {0, 1, 1, false};
  }
  void TearDown() override {
    if (index_ >= 0) SDL_JoystickDetachVirtual(index_);
    SDL_Quit();
  }
  static SDL_Joystick* wheel(const GameControls& c) { return c.sticks().sticks().back().joystick; }
  static void set(SDL_Joystick* j, int button, bool down, Sint16 axis1) {
    SDL_JoystickSetVirtualButton(j, button, down ? SDL_PRESSED : SDL_RELEASED);
    SDL_JoystickSetVirtualAxis(j, 1, axis1);
    SDL_JoystickUpdate();
  }

  int index_ = -1;
  ControlMapperSettings settings_;
};

TEST_F(GameControlsTest, AWheelButtonsGearRequestWaitsForTheNextTickAndComesOnce) {
  GameControls controls(settings_);
  ASSERT_FALSE(controls.sticks().sticks().empty());
  SDL_Joystick* j = wheel(controls);
  set(j, 3, true, -32768);
  EXPECT_EQ(controls.frame(0.01).driver.gear, GearRequest::Up);
  EXPECT_EQ(controls.frame(0.01).driver.gear, GearRequest::None);  // Held: one press, one request.
  EXPECT_EQ(controls.tickInput().gear, GearRequest::Up);            // Two frames later, still there.
  EXPECT_EQ(controls.tickInput().gear, GearRequest::None);          // Once.
  set(j, 3, false, 32767);
  const MappedInput full = controls.frame(0.01);
  EXPECT_NEAR(full.driver.throttle, 1.0, 1e-6);                     // The pedal's whole travel.
  EXPECT_NEAR(controls.tickInput().throttle, 1.0, 1e-6);
}

TEST_F(GameControlsTest, WhileACaptureListensTheWheelBindsAndDoesNotDrive) {
  GameControls controls(settings_);
  ASSERT_FALSE(controls.sticks().sticks().empty());
  SDL_Joystick* j = wheel(controls);
  const std::string guid = controls.sticks().sticks().back().guid;
  set(j, 3, false, 32767);  // The throttle pedal already pressed: its rest reading is +1.
  controls.rebind().start(Control::Brake);
  EXPECT_EQ(controls.frame(0.01).driver.throttle, 0.0f);  // Listening: nothing drives.
  EXPECT_EQ(controls.tickInput().throttle, 0.0f);
  set(j, 3, false, -32768);  // Released all the way: moved from its rest towards the other end.
  controls.frame(0.01);
  ASSERT_EQ(controls.rebind().state(), RebindCapture::State::Bound);
  EXPECT_EQ(bindingText(*controls.rebind().result()), "pedal:axis1-@" + guid);
}

}  // namespace
}  // namespace redline
