#include "input/sdl/sdl_controllers.h"

#include <algorithm>
#include <array>

namespace redline {
namespace {

constexpr double kAxisFull = 32767.0;  ///< SDL axes are Sint16.

}  // namespace

SdlControllers::SdlControllers() {
  for (int i = 0; i < SDL_NumJoysticks(); ++i) open(i);
}

SdlControllers::~SdlControllers() {
  while (!pads_.empty()) close(pads_.back().id);
}

void SdlControllers::open(int device_index) {
  if (!SDL_IsGameController(device_index)) return;
  SDL_GameController* c = SDL_GameControllerOpen(device_index);
  if (c == nullptr) return;
  SDL_Joystick* j = SDL_GameControllerGetJoystick(c);
  const SDL_JoystickID id = SDL_JoystickInstanceID(j);
  if (std::any_of(pads_.begin(), pads_.end(), [id](const Pad& p) { return p.id == id; })) {
    SDL_GameControllerClose(c);  // Already open (the ADDED event of a pad seen at start-up).
    return;
  }
  std::array<char, 33> guid{};
  SDL_JoystickGetGUIDString(SDL_JoystickGetGUID(j), guid.data(), static_cast<int>(guid.size()));
  const char* name = SDL_GameControllerName(c);
  Pad pad{c, id, guid.data(), name != nullptr ? name : "", nullptr};
  if (SDL_JoystickIsHaptic(j) == SDL_TRUE) pad.haptic = SDL_HapticOpenFromJoystick(j);
  pads_.push_back(pad);
}

void SdlControllers::close(SDL_JoystickID id) {
  const auto it = std::find_if(pads_.begin(), pads_.end(), [id](const Pad& p) { return p.id == id; });
  if (it == pads_.end()) return;
  if (it->haptic != nullptr) SDL_HapticClose(it->haptic);
  SDL_GameControllerClose(it->controller);
  pads_.erase(it);
}

void SdlControllers::handleEvent(const SDL_Event& event) {
  if (event.type == SDL_CONTROLLERDEVICEADDED) open(event.cdevice.which);
  if (event.type == SDL_CONTROLLERDEVICEREMOVED) close(event.cdevice.which);
}

void SdlControllers::read(RawInputs& out) const {
  for (const Pad& p : pads_) {
    RawDevice d;
    d.guid = p.guid;
    for (int b = 0; b < SDL_CONTROLLER_BUTTON_MAX; ++b) {
      const auto button = static_cast<SDL_GameControllerButton>(b);
      if (SDL_GameControllerGetButton(p.controller, button) != 0) {
        if (const char* n = SDL_GameControllerGetStringForButton(button)) d.buttons.insert(n);
      }
    }
    for (int a = 0; a < SDL_CONTROLLER_AXIS_MAX; ++a) {
      const auto axis = static_cast<SDL_GameControllerAxis>(a);
      if (const char* n = SDL_GameControllerGetStringForAxis(axis)) {
        d.axes[n] = std::clamp(SDL_GameControllerGetAxis(p.controller, axis) / kAxisFull, -1.0, 1.0);
      }
    }
    out.devices.push_back(std::move(d));
  }
}

void SdlControllers::readKeyboard(RawInputs& out) {
  int count = 0;
  const Uint8* state = SDL_GetKeyboardState(&count);
  for (int sc = 0; state != nullptr && sc < count; ++sc) {
    if (state[sc] == 0) continue;
    const char* name = SDL_GetKeyName(SDL_GetKeyFromScancode(static_cast<SDL_Scancode>(sc)));
    if (name != nullptr && *name != '\0') out.keys.insert(name);
  }
}

}  // namespace redline
