#pragma once
// SDL 2.26's virtual joystick attached as a game controller (SDL_JoystickAttachVirtualEx,
// SDL_JOYSTICK_TYPE_GAMECONTROLLER, which SDL maps itself: a:b0 .. righttrigger:a5), for the
// tests that drive the game's pad paths. SDL's joystick subsystem must be started.

#include <SDL.h>

namespace redline::test {

/// Attaches the pad; its device index, or -1 with SDL_GetError() saying why.
inline int attachVirtualPad() {
  SDL_VirtualJoystickDesc pad;
  SDL_zero(pad);
  pad.version = SDL_VIRTUAL_JOYSTICK_DESC_VERSION;
  pad.type = SDL_JOYSTICK_TYPE_GAMECONTROLLER;
  pad.naxes = SDL_CONTROLLER_AXIS_MAX;
  pad.nbuttons = SDL_CONTROLLER_BUTTON_MAX;
  pad.name = "Redline test pad";
  return SDL_JoystickAttachVirtualEx(&pad);
}

}  // namespace redline::test
