#pragma once
// A raw joystick (a wheel or pedals SDL does not map as a game controller) as RawInputs: its
// axes by index as "axis0", "axis1", ... (-1..1 from SDL's Sint16), its buttons as "button0",
// ..., and each hat's four directions as the buttons "hat0up", "hat0right", "hat0down",
// "hat0left". Such names cannot clash with SDL's GameController names, so the bindings tell
// the two kinds apart by the name alone ("axis:axis0-@GUID"). Pure: sdl/sdl_joysticks.h
// fills a JoystickReading from SDL, tests write one.

#include <cstdint>
#include <string>
#include <vector>

#include "input/raw_inputs.h"

namespace redline {

struct JoystickReading {
  std::string guid;
  std::vector<int> axes;            ///< SDL_JoystickGetAxis: −32768..32767.
  std::vector<bool> buttons;        ///< Held.
  std::vector<std::uint8_t> hats;   ///< SDL_HAT_* bit masks (up 1, right 2, down 4, left 8).
};

RawDevice rawDeviceFromJoystick(const JoystickReading& reading);

}  // namespace redline
