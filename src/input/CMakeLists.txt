# input: controls mapping, rebinding and force feedback. Depends on core and sim only; pure
# logic here, tested headless. (SDL device backends live in redline_input_sdl below.)
add_library(redline_input STATIC
  axis_curve.cpp
  keyboard_ramp.cpp
  input_combiner.cpp
  binding.cpp
  binding_label.cpp
  rebind.cpp
  control_mapper.cpp
  speed_sensitive_steering.cpp
  brake_to_reverse.cpp
  split_controls.cpp
  joystick_reading.cpp
  feedback/feedback_model.cpp
  feedback/haptic3_device.cpp
  falcon/falcon_kinematics.cpp
  falcon/falcon_protocol.cpp
  falcon/falcon_firmware.cpp
  falcon/falcon_safe_stop.cpp
  falcon/falcon_driver.cpp
  falcon/sim_falcon.cpp
  falcon/sim_falcon_rig.cpp
)
find_package(Threads REQUIRED)
target_link_libraries(redline_input PUBLIC redline_sim Threads::Threads)
redline_layer_headers(redline_input input)
redline_warnings(redline_input)

# The SDL2 backends: haptic wheels and pad rumble (libsdl2-dev). No window: the game client
# initialises SDL_INIT_GAMECONTROLLER | SDL_INIT_HAPTIC and hands the opened devices in. Not
# linked by the headless CLI, which needs no devices.
add_library(redline_input_sdl STATIC sdl/sdl_haptic_output.cpp sdl/sdl_rumble_output.cpp
  sdl/sdl_controllers.cpp sdl/sdl_joysticks.cpp)
target_link_libraries(redline_input_sdl PUBLIC redline_input PkgConfig::SDL2)
redline_warnings(redline_input_sdl)

# The Novint Falcon on USB (libftdi1-dev): the FtdiPort onto the real device. The driver and the
# simulated Falcon are in redline_input; only this needs the library.
add_library(redline_input_ftdi STATIC falcon/libftdi_port.cpp)
target_link_libraries(redline_input_ftdi PUBLIC redline_input PkgConfig::LIBFTDI)
redline_warnings(redline_input_ftdi)
