// Raw joysticks through SDL, with SDL's virtual joystick standing in for a wheel that SDL does
// not map as a game controller: it is opened, its axes read by index, and it is closed when
// unplugged. Skipped, saying why, where SDL cannot start its joystick subsystem.
#include "input/sdl/sdl_joysticks.h"

#include <gtest/gtest.h>

namespace redline {
namespace {

TEST(SdlJoysticks, AVirtualWheelIsOpenedReadByIndexAndClosedWhenUnplugged) {
  if (SDL_Init(SDL_INIT_JOYSTICK | SDL_INIT_GAMECONTROLLER) != 0) {
    GTEST_SKIP() << "SDL could not start its joystick subsystem here: " << SDL_GetError();
  }
  {
    SdlJoysticks sticks;
    const std::size_t before = sticks.sticks().size();
    const int index = SDL_JoystickAttachVirtual(SDL_JOYSTICK_TYPE_WHEEL, 3, 8, 1);
    ASSERT_GE(index, 0) << SDL_GetError();
    if (SDL_IsGameController(index)) {
      SDL_JoystickDetachVirtual(index);
      GTEST_SKIP() << "this SDL maps its virtual joystick as a game controller";
    }
    SDL_Event added{};
    added.type = SDL_JOYDEVICEADDED;
    added.jdevice.which = index;
    sticks.handleEvent(added);
    sticks.handleEvent(added);  // Twice (the event of a device seen at start-up): opened once.
    ASSERT_EQ(sticks.sticks().size(), before + 1);
    SDL_Joystick* j = sticks.sticks().back().joystick;
    SDL_JoystickSetVirtualAxis(j, 0, -16384);
    SDL_JoystickSetVirtualAxis(j, 2, 32767);
    SDL_JoystickSetVirtualButton(j, 7, SDL_PRESSED);
    SDL_JoystickUpdate();
    RawInputs raw;
    sticks.read(raw);
    ASSERT_EQ(raw.devices.size(), before + 1);
    const RawDevice& d = raw.devices.back();
    EXPECT_EQ(d.guid, sticks.sticks().back().guid);
    EXPECT_NEAR(d.axes.at("axis0"), -0.5, 1e-4);
    EXPECT_DOUBLE_EQ(d.axes.at("axis2"), 1.0);
    EXPECT_EQ(d.buttons.count("button7"), 1u);
    EXPECT_EQ(d.buttons.count("button6"), 0u);

    SDL_Event removed{};
    removed.type = SDL_JOYDEVICEREMOVED;
    removed.jdevice.which = sticks.sticks().back().id;
    sticks.handleEvent(removed);
    EXPECT_EQ(sticks.sticks().size(), before);
    SDL_JoystickDetachVirtual(index);
  }
  SDL_Quit();
}

}  // namespace
}  // namespace redline
