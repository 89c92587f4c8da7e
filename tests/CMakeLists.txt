# Tests mirror src/. Each directory's tests are one executable; ctest runs them all.
find_package(GTest REQUIRED)
include(GoogleTest)

function(redline_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE redline_app GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE
    REDLINE_DATA_DIR="${REDLINE_DATA_DIR}"
    REDLINE_TEST_DATA_DIR="${CMAKE_SOURCE_DIR}/tests/data"
    REDLINE_BINARY="$<TARGET_FILE:redline>")
  redline_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 600)
endfunction()

redline_test(core_tests core/state_hash_test.cpp core/error_test.cpp core/low_pass_test.cpp core/utf8_test.cpp)
redline_test(sim_unit_tests
  sim/aero/aero_test.cpp
  sim/engine/torque_curve_test.cpp
  sim/engine/classic_engine_test.cpp
  sim/gearbox/gearbox_test.cpp
  sim/gearbox/reverse_rule_test.cpp
  sim/tire/friction_step_test.cpp
  sim/tire/brush_tire_test.cpp
  sim/tire/tire_slip_test.cpp
  sim/driveline/differential_test.cpp
  sim/driveline/driveline_test.cpp
  sim/assists/assists_test.cpp
  sim/suspension/suspension_test.cpp
  sim/vehicle/raycast_geometry_test.cpp
  sim/vehicle/chassis_body_test.cpp)
redline_test(sim_vehicle_tests
  sim/vehicle/classic_vehicle_test.cpp
  sim/vehicle/sim_vehicle_test.cpp
  sim/simulation_test.cpp)
redline_test(sim_scenario_tests sim/scenarios/scenarios_test.cpp)
redline_test(sim_ai_tests sim/ai/ai_driver_test.cpp)
redline_test(sim_world_tests sim/world/physics_world_test.cpp)
redline_test(sim_track_tests sim/track/centerline_test.cpp sim/track/track_progress_test.cpp
  sim/race/race_test.cpp)
# The competition's pure parts: the lap delta and the lap buffer (ghost, delta, telemetry).
redline_test(sim_lap_tests sim/race/lap_delta_test.cpp sim/race/lap_trace_test.cpp)
redline_test(assets_tests assets/car_loader_test.cpp assets/car_spec_test.cpp
  assets/track_spec_test.cpp assets/mesh_roundtrip_test.cpp
  assets/terrain_city_test.cpp assets/city_detail_test.cpp assets/visual_winding_test.cpp
  assets/car_model_test.cpp assets/ground_plane_test.cpp assets/polygon_triangulation_test.cpp
  assets/io/regular_file_test.cpp assets/mesh_structure_check_test.cpp)
# The renderer's CPU side: the scene cut into chunks with their levels of detail (no GL context).
redline_test(render_tests render/chunked_mesh_test.cpp render/occlusion_culler_test.cpp render/skyline_test.cpp
  render/raster_placement_test.cpp render/smoothing_filter_test.cpp)
redline_test(app_tests app/cli_test.cpp app/records_cli_test.cpp app/ffb_log_test.cpp app/huge_pages_test.cpp)
add_dependencies(app_tests redline)
# Issue 21's hostile-user inputs, each through the binary under a time limit (SQLite directly, to
# make the databases it must refuse).
redline_test(hostile_input_tests app/hostile_input_test.cpp)
target_link_libraries(hostile_input_tests PRIVATE SQLite::SQLite3)
add_dependencies(hostile_input_tests redline)
# The game client: a frame rendered offscreen through the CLI (skips where no EGL display can
# be made), a tuning change reaching the sim at the next tick, play with a settings file, and
# play with ghost, records and replay files (offscreen too).
redline_test(client_tests app/render_test.cpp app/tuning_apply_test.cpp app/play_settings_test.cpp
  app/play_records_test.cpp)
target_include_directories(client_tests SYSTEM PRIVATE ${STB_INCLUDE_DIR})
add_dependencies(client_tests redline)
# The player's records: lap store, replay files, driver names, the race hooks they hang on, and
# the recorder that `drive` stores laps through (with its kill test). SQLite directly too, to make
# the files the store must refuse.
redline_test(records_tests assets/records/lap_store_test.cpp assets/records/replay_file_test.cpp
  assets/records/ghost_file_test.cpp
  assets/records/driver_name_test.cpp sim/race/race_hooks_test.cpp app/lap_recorder_test.cpp)
target_link_libraries(records_tests PRIVATE SQLite::SQLite3)
# The game's competition: records, ghosts and results from a session the AI drives, the session
# as a replay, and the replay viewer's timeline (headless).
redline_test(game_records_tests app/game_records_test.cpp app/replay_viewer_test.cpp)

# No uninitialised memory may reach the physics (docs/design.md, "Determinism"): a whole brake
# test under valgrind's memcheck, in the normal build (ASan and valgrind do not mix).
find_program(VALGRIND valgrind)
if(VALGRIND AND NOT REDLINE_SANITIZE)
  foreach(model sim classic)
    add_test(NAME valgrind.BrakeTestReadsNoUninitialisedMemory.${model}
             COMMAND ${VALGRIND} -q --error-exitcode=9 $<TARGET_FILE:redline> test brake --model ${model} --json)
    set_tests_properties(valgrind.BrakeTestReadsNoUninitialisedMemory.${model} PROPERTIES TIMEOUT 300)
  endforeach()
endif()

# Controls and force feedback: mapping, rebinding, the feedback model and the 3-axis device
# through a double (tests/input). The race-run check of the feedback signal is in app_tests.
redline_test(input_tests input/axis_curve_test.cpp input/pedal_calibration_test.cpp
  input/keyboard_ramp_test.cpp input/input_combiner_test.cpp input/binding_test.cpp
  input/rebind_test.cpp input/control_mapper_test.cpp input/feedback/feedback_model_test.cpp
  input/feedback/haptic3_device_test.cpp input/joystick_reading_test.cpp)
# The player's settings file: round trip, corrupt-file recovery, bad values.
redline_test(settings_tests app/settings/settings_file_test.cpp)
# The SDL controller layer with no device connected (headless).
redline_test(input_sdl_tests input/sdl/sdl_controllers_test.cpp input/sdl/sdl_joysticks_test.cpp)
target_link_libraries(input_sdl_tests PRIVATE redline_input_sdl)
# The car's sound: the synth's spectrum, and the SDL output on SDL's dummy audio driver.
redline_test(audio_tests audio/sound_synth_test.cpp audio/sdl_audio_output_test.cpp)
target_link_libraries(audio_tests PRIVATE redline_audio_sdl)
# The game window's devices: feedback device choice, display choice, controller mappings (with
# SDL's controller subsystem, no device), HUD units, the car's sound events, and the Settings
# menu drawn headless.
redline_test(app_io_tests app/io/io_choices_test.cpp app/io/car_sound_test.cpp app/io/controller_db_test.cpp
  app/io/settings_menu_test.cpp app/io/game_controls_test.cpp)

# Comments that cite docs/design.md or shared/DESIGN.md by heading, or a file under docs/, point at
# one that exists (issue 21: several cited a section of a design file that never existed).
find_package(Python3 COMPONENTS Interpreter)
if(Python3_FOUND)
  add_test(NAME docs.CommentsCiteHeadingsThatExist
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_references.py ${CMAKE_SOURCE_DIR})
endif()
# The loaders' fuzz harnesses, each run over its seed corpus and its regressions (tests/fuzz).
add_subdirectory(fuzz)
