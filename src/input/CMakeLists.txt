# input: controls mapping, rebinding and force feedback. Depends on core and sim only; pure
# logic here, tested headless. (SDL device backends live in redline_input_sdl below.)
add_library(redline_input STATIC
  axis_curve.cpp
  pedal_calibration.cpp
  keyboard_ramp.cpp
  input_combiner.cpp
  binding.cpp
  rebind.cpp
  feedback/feedback_model.cpp
  feedback/haptic3_device.cpp
)
target_link_libraries(redline_input PUBLIC redline_sim)
redline_warnings(redline_input)

