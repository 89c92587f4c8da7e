#pragma once
// Raw joysticks: the wheels, pedals and button boxes SDL does not map as game controllers
// (sdl_controllers.h has those), opened through SDL_Joystick as SDL reports them plugged and
// closed when unplugged, read by index (joystick_reading.h) so their axes can be bound and
// rebound like a pad's. A device with force feedback has its SDL_Haptic opened too, for
// SdlHapticOutput. Needs SDL_Init(SDL_INIT_JOYSTICK | SDL_INIT_HAPTIC).

#include <SDL.h>

#include <string>
#include <vector>

#include "input/raw_inputs.h"

namespace redline {

class SdlJoysticks {
 public:
  SdlJoysticks();  ///< Opens every raw joystick already connected.
  ~SdlJoysticks();
  SdlJoysticks(const SdlJoysticks&) = delete;
  SdlJoysticks& operator=(const SdlJoysticks&) = delete;

  /// Feed every SDL event: JOYDEVICEADDED opens (unless it is a game controller),
  /// JOYDEVICEREMOVED closes.
  void handleEvent(const SDL_Event& event);
  /// Every open joystick's axes, buttons and hats.
  void read(RawInputs& out) const;

  struct Stick {
    SDL_Joystick* joystick = nullptr;
    SDL_JoystickID id = -1;
    std::string guid, name;
    SDL_Haptic* haptic = nullptr;  ///< Null when the device has no force feedback.
  };
  [[nodiscard]] const std::vector<Stick>& sticks() const { return sticks_; }

 private:
  void open(int device_index);
  void close(SDL_JoystickID id);
  std::vector<Stick> sticks_;
};

}  // namespace redline
