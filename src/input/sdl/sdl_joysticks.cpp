#include "input/sdl/sdl_joysticks.h"

#include <algorithm>
#include <array>

#include "input/joystick_reading.h"

namespace redline {

SdlJoysticks::SdlJoysticks() {
  for (int i = 0; i < SDL_NumJoysticks(); ++i) open(i);
}

SdlJoysticks::~SdlJoysticks() {
  while (!sticks_.empty()) close(sticks_.back().id);
}

void SdlJoysticks::open(int device_index) {
  if (SDL_IsGameController(device_index)) return;  // SdlControllers reads it by name.
  const SDL_JoystickID id = SDL_JoystickGetDeviceInstanceID(device_index);
  if (std::any_of(sticks_.begin(), sticks_.end(), [id](const Stick& s) { return s.id == id; })) return;
  SDL_Joystick* j = SDL_JoystickOpen(device_index);
  if (j == nullptr) return;
  std::array<char, 33> guid{};
  SDL_JoystickGetGUIDString(SDL_JoystickGetGUID(j), guid.data(), static_cast<int>(guid.size()));
  const char* name = SDL_JoystickName(j);
  Stick stick{j, SDL_JoystickInstanceID(j), guid.data(), name != nullptr ? name : "", nullptr};
  if (SDL_JoystickIsHaptic(j) == SDL_TRUE) stick.haptic = SDL_HapticOpenFromJoystick(j);
  sticks_.push_back(stick);
}

void SdlJoysticks::close(SDL_JoystickID id) {
  const auto it = std::find_if(sticks_.begin(), sticks_.end(), [id](const Stick& s) { return s.id == id; });
  if (it == sticks_.end()) return;
  if (it->haptic != nullptr) SDL_HapticClose(it->haptic);
  SDL_JoystickClose(it->joystick);
  sticks_.erase(it);
}

void SdlJoysticks::handleEvent(const SDL_Event& event) {
  if (event.type == SDL_JOYDEVICEADDED) open(event.jdevice.which);
  if (event.type == SDL_JOYDEVICEREMOVED) close(event.jdevice.which);
}

void SdlJoysticks::read(RawInputs& out) const {
  for (const Stick& s : sticks_) {
    JoystickReading r;
    r.guid = s.guid;
    for (int a = 0; a < SDL_JoystickNumAxes(s.joystick); ++a) r.axes.push_back(SDL_JoystickGetAxis(s.joystick, a));
    for (int b = 0; b < SDL_JoystickNumButtons(s.joystick); ++b) {
      r.buttons.push_back(SDL_JoystickGetButton(s.joystick, b) != 0);
    }
    for (int h = 0; h < SDL_JoystickNumHats(s.joystick); ++h) r.hats.push_back(SDL_JoystickGetHat(s.joystick, h));
    out.devices.push_back(rawDeviceFromJoystick(r));
  }
}

}  // namespace redline
