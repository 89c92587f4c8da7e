#pragma once
// The connected game controllers, kept current through SDL's hot-plug events, read into
// RawInputs by SDL GameController names (SDL's own mapping database, built into SDL2, names
// the buttons and axes of known pads and wheels). Needs SDL_Init(SDL_INIT_GAMECONTROLLER |
// SDL_INIT_HAPTIC), not a window; keyboard state is only there once the game has a window.

#include <SDL.h>

#include <memory>
#include <string>
#include <vector>

#include "input/raw_inputs.h"

namespace redline {

class SdlControllers {
 public:
  SdlControllers();  ///< Opens every controller already connected.
  ~SdlControllers();
  SdlControllers(const SdlControllers&) = delete;
  SdlControllers& operator=(const SdlControllers&) = delete;

  /// Feed every SDL event: CONTROLLERDEVICEADDED opens, CONTROLLERDEVICEREMOVED closes.
  void handleEvent(const SDL_Event& event);
  /// Every open controller's buttons and axes (sticks -1..1, triggers 0..1).
  void read(RawInputs& out) const;
  /// Keys held (SDL key names), from SDL's keyboard state.
  static void readKeyboard(RawInputs& out);

  struct Pad {
    SDL_GameController* controller = nullptr;
    SDL_JoystickID id = -1;
    std::string guid, name;
    SDL_Haptic* haptic = nullptr;  ///< Null when the device has no force feedback.
  };
  [[nodiscard]] const std::vector<Pad>& pads() const { return pads_; }

 private:
  void open(int device_index);
  void close(SDL_JoystickID id);
  std::vector<Pad> pads_;
};

}  // namespace redline
