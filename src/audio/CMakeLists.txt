# audio: the car's sound synthesised as PCM (core only, tested headless) and its SDL output.
add_library(redline_audio STATIC sound_synth.cpp)
target_link_libraries(redline_audio PUBLIC redline_core)
redline_layer_headers(redline_audio audio)
redline_warnings(redline_audio)

# SDL2's audio device (no window needed; SDL_AUDIODRIVER=dummy runs it without a sound card).
add_library(redline_audio_sdl STATIC sdl_audio_output.cpp)
target_link_libraries(redline_audio_sdl PUBLIC redline_audio PkgConfig::SDL2)
redline_warnings(redline_audio_sdl)
