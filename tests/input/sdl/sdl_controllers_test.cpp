// The SDL controller layer, headless: with SDL's joystick and haptic subsystems up and no
// device connected (as on a build machine) it opens nothing, reads nothing and closes cleanly.
// Where SDL cannot start those subsystems at all, the test is skipped, saying why.

#include "input/sdl/sdl_controllers.h"

#include <gtest/gtest.h>

namespace redline {
namespace {

TEST(SdlControllers, WithoutDevicesReadsNoDeviceAndHandlesARemovalOfAnUnknownOne) {
  if (SDL_Init(SDL_INIT_GAMECONTROLLER | SDL_INIT_HAPTIC) != 0) {
    GTEST_SKIP() << "SDL could not start its controller subsystems here: " << SDL_GetError();
  }
  {
    SdlControllers pads;
    RawInputs raw;
    pads.read(raw);
    EXPECT_EQ(raw.devices.size(), pads.pads().size());
    SDL_Event e{};
    e.type = SDL_CONTROLLERDEVICEREMOVED;
    e.cdevice.which = 12345;
    pads.handleEvent(e);  // Not open: ignored.
    EXPECT_EQ(raw.devices.size(), pads.pads().size());
  }
  SDL_Quit();
}

}  // namespace
}  // namespace redline
