# Tests mirror src/. Each directory's tests are one executable; ctest runs them all.
find_package(GTest REQUIRED)
include(GoogleTest)

# Each executable links only the layers it tests: redline_test(name LINKS libs... SOURCES files...).
# Only the app's tests see redline_app (and so SDL, GL and ImGui); the core tests see core alone.
function(redline_test name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "LINKS;SOURCES")
  add_executable(${name} ${arg_SOURCES})
  target_link_libraries(${name} PRIVATE ${arg_LINKS} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE
    REDLINE_DATA_DIR="${REDLINE_DATA_DIR}"
    REDLINE_TEST_DATA_DIR="${CMAKE_SOURCE_DIR}/tests/data")
  redline_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 600)
endfunction()

# What a test drives, not what it tests: the shipped Audi R8 (test_car.h) and the short loop
# (test_track.h) are loaded by assets. A sim test that drives them links this beside redline_sim.
add_library(redline_test_fixtures INTERFACE)
target_link_libraries(redline_test_fixtures INTERFACE redline_assets)

# The tests that run the `redline` binary (run_redline.h) are app tests.
function(redline_cli_test name)
  target_compile_definitions(${name} PRIVATE REDLINE_BINARY="$<TARGET_FILE:redline>")
  add_dependencies(${name} redline)
endfunction()

redline_test(core_tests LINKS redline_core
  SOURCES core/state_hash_test.cpp core/error_test.cpp core/low_pass_test.cpp core/utf8_test.cpp)
redline_test(sim_unit_tests LINKS redline_sim redline_test_fixtures SOURCES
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
  sim/driveline/auto_clutch_test.cpp
  sim/assists/assists_test.cpp
  sim/assists/stability_control_test.cpp
  sim/suspension/suspension_test.cpp
  sim/vehicle/raycast_geometry_test.cpp
  sim/vehicle/chassis_body_test.cpp)
redline_test(sim_vehicle_tests LINKS redline_sim redline_test_fixtures SOURCES
  sim/vehicle/classic_vehicle_test.cpp
  sim/vehicle/classic_wall_hit_test.cpp
  sim/vehicle/sim_vehicle_test.cpp
  sim/vehicle/car_state_snapshot_test.cpp
  sim/vehicle/sim_vehicle_surface_test.cpp
  sim/simulation_test.cpp)
redline_test(sim_scenario_tests LINKS redline_sim redline_test_fixtures SOURCES sim/scenarios/scenarios_test.cpp
  sim/scenarios/rollover_scenarios_test.cpp sim/scenarios/in_gear_test.cpp)
redline_test(sim_ai_tests LINKS redline_sim redline_test_fixtures SOURCES sim/ai/ai_driver_test.cpp
  sim/ai/speed_profile_test.cpp sim/ai/racing_line_test.cpp sim/ai/gear_choice_test.cpp sim/ai/difficulty_test.cpp sim/ai/car_limits_test.cpp
  sim/ai/pedal_control_test.cpp sim/ai/wide_lift_test.cpp sim/ai/plan_acceleration_test.cpp sim/ai/banked_grip_test.cpp)
# The quasi-steady-state lap-time simulation: hand-made cars and paths with closed-form answers,
# and the shipped R8's values read from its file.
redline_test(sim_laptime_tests LINKS redline_sim redline_test_fixtures SOURCES
  sim/laptime/laptime_solver_test.cpp sim/laptime/grip_limits_test.cpp sim/laptime/wheel_drive_test.cpp
  sim/laptime/laptime_car_test.cpp sim/laptime/lap_path_test.cpp)
redline_test(sim_world_tests LINKS redline_sim redline_test_fixtures SOURCES sim/world/physics_world_test.cpp
  sim/world/body_contacts_test.cpp sim/world/long_edge_split_test.cpp
  sim/world/surface_test.cpp)
# Races build their track with assets (track_builder), as `redline drive` does. The race hooks:
# a race fed back its own recorded inputs is the same race.
redline_test(sim_track_tests LINKS redline_sim redline_test_fixtures SOURCES
  sim/track/centerline_test.cpp sim/track/track_progress_test.cpp sim/track/crossing_progress_test.cpp
  sim/race/race_test.cpp sim/race/crossing_race_test.cpp
  sim/race/race_hooks_test.cpp sim/race/race_flow_test.cpp sim/race/wrong_way_reset_test.cpp)
# The competition's pure parts: the lap delta, the lap buffer (ghost, delta, telemetry), race
# control's state machine on a made-up field and the stuck hint.
redline_test(sim_lap_tests LINKS redline_sim SOURCES sim/race/lap_delta_test.cpp sim/race/lap_trace_test.cpp
  sim/race/race_control_test.cpp sim/race/stuck_hint_test.cpp sim/race/stuck_watch_test.cpp)
# The SCR protocol's sensors (scr_sensors.h) on a hand-made stadium and a grid, and its control step.
redline_test(sim_sensor_tests LINKS redline_sim redline_test_fixtures SOURCES
  sim/sensors/scr_sensors_test.cpp sim/sensors/control_step_test.cpp)
# The env layer (src/env): the Python module's core, tested in C++ where it is C++.
redline_test(env_tests LINKS redline_env redline_test_fixtures SOURCES env/car_overrides_test.cpp env/env_action_test.cpp
  env/race_env_test.cpp)
# The physics pinned: the canonical scenarios' and races' state hashes, as numbers in the test.
redline_test(sim_golden_tests LINKS redline_sim redline_test_fixtures SOURCES sim/golden_hash_test.cpp)
redline_test(assets_tests LINKS redline_assets SOURCES assets/car_loader_test.cpp assets/car_spec_test.cpp
  assets/track_spec_test.cpp assets/track_runoff_test.cpp assets/mesh_roundtrip_test.cpp
  assets/terrain_city_test.cpp assets/city_detail_test.cpp assets/visual_winding_test.cpp
  assets/car_model_test.cpp assets/cockpit_mesh_test.cpp assets/ground_plane_test.cpp assets/polygon_triangulation_test.cpp
  assets/xdg_paths_test.cpp assets/io/regular_file_test.cpp assets/mesh_structure_check_test.cpp
  assets/car_body_mesh_test.cpp)
# The circuit's dressing placed from the built track (assets/scenery).
redline_test(scenery_tests LINKS redline_assets SOURCES assets/scenery/scenery_layout_test.cpp
  assets/scenery/guardrail_bank_test.cpp)
# Tracks from other formats (assets/track_import): TORCS track XML to a TUMFTM CSV and a spec,
# on small XML files of tests/data/torcs; and the TORCS tracks installed on the machine, if any.
redline_test(assets_track_import_tests LINKS redline_assets SOURCES assets/track_import/xml_text_test.cpp
  assets/track_import/torcs_track_xml_test.cpp assets/track_import/torcs_profile_test.cpp
  assets/track_import/torcs_geometry_test.cpp assets/track_import/torcs_import_test.cpp
  assets/track_import/imported_spec_writer_test.cpp assets/track_import/torcs_installed_tracks_test.cpp)
# Real circuits: the TUMFTM reader, the road made from it, a road whose width varies, the import.
redline_test(track_import_tests LINKS redline_assets SOURCES assets/tumftm_csv_test.cpp
  assets/tumftm_road_test.cpp assets/variable_width_test.cpp assets/ground_plane_width_test.cpp
  assets/city_clearance_width_test.cpp assets/road_crossings_test.cpp assets/crossing_raise_test.cpp
  assets/track_import/tumftm_import_test.cpp)
redline_test(sim_track_width_tests LINKS redline_sim SOURCES sim/track/centerline_width_test.cpp)
redline_test(track_import_cli_tests LINKS redline_app SOURCES app/cli/track_import_cli_test.cpp)
redline_cli_test(track_import_cli_tests)
# The renderer's CPU side: the scene cut into chunks with their levels of detail (no GL context).
redline_test(render_tests LINKS redline_render SOURCES render/chunked_mesh_test.cpp
  render/occlusion_culler_test.cpp render/skyline_test.cpp
  render/software/smoothing_filter_test.cpp render/smooth_normals_test.cpp render/quality_preset_test.cpp
  render/surface_detail_test.cpp render/gl/gpu_timer_test.cpp render/passes/effects_emit_test.cpp render/passes/effects_sparks_test.cpp
  render/car_lights_test.cpp render/render_scale_test.cpp render/software/bilinear_upscale_test.cpp
  render/shared_vertex_indices_test.cpp)
redline_test(app_tests LINKS redline_app SOURCES app/cli/cli_test.cpp app/cli/records_cli_test.cpp
  app/cli/ffb_log_test.cpp app/cli/soak_rollover_test.cpp)
redline_cli_test(app_tests)
# `track laptime` run as a user runs it (it only runs the binary: no layer to link).
redline_test(app_laptime_cli_tests LINKS redline_core nlohmann_json::nlohmann_json
  SOURCES app/cli/track_laptime_command_test.cpp)
redline_cli_test(app_laptime_cli_tests)
# Issue 21's hostile-user inputs, each through the binary under a time limit (SQLite directly, to
# make the databases it must refuse).
redline_test(hostile_input_tests LINKS redline_app SQLite::SQLite3 SOURCES app/cli/hostile_input_test.cpp)
redline_cli_test(hostile_input_tests)
# The game client: a frame rendered offscreen through the CLI (skips where no EGL display can
# be made), a tuning change reaching the sim at the next tick, play with a settings file, and
# play with ghost, records and replay files (offscreen too).
redline_test(client_tests LINKS redline_app SOURCES app/cli/render_test.cpp render/shader_compile_test.cpp
  app/game/tuning_apply_test.cpp
  app/cli/play_settings_test.cpp app/cli/play_records_test.cpp)
target_include_directories(client_tests SYSTEM PRIVATE ${STB_INCLUDE_DIR})
redline_cli_test(client_tests)
# A race in the game window: `play --mode race --autopilot --json` on the short loop, to the
# flag and the results (about 90 s of wall time); the race options' refusals. Apart from
# client_tests so that `ctest -R PlayRace` runs it alone.
redline_test(play_race_tests LINKS redline_app SOURCES app/cli/play_race_test.cpp)
redline_cli_test(play_race_tests)
# Split screen (issue 20 item 1): `play --players 2 ... --autopilot --json` offscreen to the flag
# (about a minute and a half of wall time), the viewports' layout, the seats of a session, and
# the refusals of --players and --names.
redline_test(play_split_tests LINKS redline_app SOURCES app/cli/play_split_test.cpp)
redline_cli_test(play_split_tests)
redline_test(split_layout_tests LINKS redline_app SOURCES app/game/split_layout_test.cpp app/game/field_view_test.cpp)
# SIGTERM to an offscreen `play` mid-race: it stops at once, cleanly, the laps stored (stop_signal.h).
redline_test(play_stop_signal_tests LINKS redline_app SOURCES app/game/stop_signal_test.cpp)
redline_cli_test(play_stop_signal_tests)
# The race HUD's pure parts: sector times marked against the session's bests, distances in the
# player's units; the race session's start (the AI held, a player's jump start) and finish.
redline_test(game_race_tests LINKS redline_app SOURCES app/game/sector_clock_test.cpp ui/hud_distance_test.cpp
  app/game/race_session_test.cpp app/game/main_menu_test.cpp)
# The main menu driven by a virtual pad through Dear ImGui's SDL backend, as the game window reads it.
redline_test(main_menu_pad_tests LINKS redline_app redline_imgui_backends SOURCES app/game/main_menu_pad_test.cpp)
# The player's records: lap store, replay files, ghosts and driver names. SQLite directly too, to
# make the files the store must refuse.
redline_test(records_tests LINKS redline_assets SQLite::SQLite3 SOURCES assets/records/lap_store_test.cpp
  assets/records/replay_file_test.cpp assets/records/ghost_file_test.cpp assets/records/driver_name_test.cpp)
# The game's competition: records, ghosts and results from a session the AI drives, the session
# as a replay, the replay viewer's timeline (headless), and the recorder that `drive` stores laps
# through (with its kill test).
redline_test(game_records_tests LINKS redline_app SOURCES app/records/game_records_test.cpp
  app/game/replay_viewer_test.cpp app/records/lap_recorder_test.cpp)

# The verified leaderboard (issue 20): laps re-simulated and accepted or refused with the reason,
# the records on SQLite and on a PostgreSQL server the tests start themselves (a throwaway
# cluster; skipped, saying so, where postgresql-15 is not installed), the service's messages
# bytes in and bytes out.
redline_test(board_tests LINKS redline_app SOURCES app/records/verified/lap_verifier_test.cpp
  app/records/verified/records_backend_test.cpp app/net/leaderboard_service_test.cpp app/net/leaderboard_host_test.cpp)
# The same through the binary: `leaderboard-server`, `drive --server`, `play --server` (offscreen,
# about a minute), `leaderboard --server`, and a server killed with SIGKILL keeping its laps.
redline_test(board_cli_tests LINKS redline_app SOURCES app/cli/board_cli_test.cpp)
redline_cli_test(board_cli_tests)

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

# Controls and force feedback: mapping, rebinding and the feedback model (tests/input). The
# race-run check of the feedback signal is in app_tests.
redline_test(input_tests LINKS redline_input SOURCES input/axis_curve_test.cpp
  input/keyboard_ramp_test.cpp input/input_combiner_test.cpp input/binding_test.cpp
  input/binding_label_test.cpp
  input/rebind_test.cpp input/control_mapper_test.cpp input/feedback/feedback_model_test.cpp
  input/joystick_reading_test.cpp input/speed_steer_reverse_test.cpp
  input/feedback/haptic3_device_test.cpp input/falcon/falcon_kinematics_test.cpp
  input/falcon/falcon_protocol_test.cpp input/falcon/falcon_driver_test.cpp
  input/falcon/falcon_crash_test.cpp input/split_controls_test.cpp)
# The interface's pure parts (tests/ui): the telemetry panel's span and zoom, the minimap's geometry.
redline_test(ui_tests LINKS redline_ui SOURCES ui/telemetry_window_test.cpp ui/minimap_test.cpp)
# The player's settings file: round trip, corrupt-file recovery, bad values.
redline_test(settings_tests LINKS redline_app SOURCES app/settings/settings_file_test.cpp)
# The SDL controller layer with no device connected (headless).
redline_test(input_sdl_tests LINKS redline_input_sdl SOURCES input/sdl/sdl_controllers_test.cpp
  input/sdl/sdl_joysticks_test.cpp)
# The car's sound: the synth's spectrum, and the SDL output on SDL's dummy audio driver.
redline_test(audio_tests LINKS redline_audio_sdl SOURCES audio/sound_synth_test.cpp
  audio/sdl_audio_output_test.cpp)
# The game window's devices: feedback device choice, display choice, controller mappings (with
# SDL's controller subsystem, no device), HUD units, the car's sound events, and the Settings
# menu drawn headless.
redline_test(app_io_tests LINKS redline_app SOURCES app/io/io_choices_test.cpp
  app/io/car_sound_test.cpp app/io/controller_db_test.cpp app/io/settings_menu_test.cpp
  app/io/game_controls_test.cpp app/io/controls_overlay_test.cpp app/io/game_feedback_test.cpp
  app/io/game_pad_test.cpp)
redline_cli_test(app_io_tests)

# The SCR protocol (issue 19): its messages read and written, a client's actuators as the sim's
# DriverInput (no sockets); then the server over loopback UDP with Redline's built-in client, as
# well-behaved, slow, garbled, silent, restarting and shutting down (tests/app/scr).
redline_test(scr_wire_tests LINKS redline_scr_wire SOURCES app/scr/scr_wire_test.cpp app/scr/scr_driver_input_test.cpp)
redline_test(scr_server_tests LINKS redline_app redline_test_fixtures SOURCES app/scr/scr_server_test.cpp
  app/scr/scr_cli_test.cpp)
redline_cli_test(scr_server_tests)
# Issue 19's must-show: examples/scr_client.py (written from the manual) drives 3 laps of Greeble
# City through `drive --driver scr`, and 4 of them race in a 6-car field (the other 2 the AI's).
find_package(Python3 COMPONENTS Interpreter)
if(Python3_FOUND)
  add_test(NAME scr.PythonClientDrivesThreeLapsOfGreebleCity
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/app/scr/run_scr_clients.py
                   $<TARGET_FILE:redline> ${CMAKE_SOURCE_DIR}/examples/scr_client.py
                   --port 3401 --clients 1 --cars 1 --laps 3)
  add_test(NAME scr.FourPythonClientsRaceInASixCarField
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/app/scr/run_scr_clients.py
                   $<TARGET_FILE:redline> ${CMAKE_SOURCE_DIR}/examples/scr_client.py
                   --port 3411 --clients 4 --cars 6 --laps 2)
  set_tests_properties(scr.PythonClientDrivesThreeLapsOfGreebleCity scr.FourPythonClientsRaceInASixCarField
                       PROPERTIES TIMEOUT 900)
endif()

# The layers the build enforces: probes that must not compile.
add_subdirectory(layering)

# Comments that cite docs/design.md or shared/DESIGN.md by heading, or a file under docs/, point at
# one that exists (issue 21: several cited a section of a design file that never existed).
find_package(Python3 COMPONENTS Interpreter)
if(Python3_FOUND)
  add_test(NAME docs.CommentsCiteHeadingsThatExist
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_references.py ${CMAKE_SOURCE_DIR})
endif()
# The loaders' fuzz harnesses, each run over its seed corpus and its regressions (tests/fuzz).
add_subdirectory(fuzz)

# LAN races (app/net): the messages' codec and its refusals, the server's input queue, dead
# reckoning; then races on loopback, in real time (a lap of the short loop is about 30 s): 8
# clients for 3 laps, 8 through a lossy relay (10 % loss, 150 ms each way) for 3 too, a client
# process killed mid-race, a hostile client; a peer's silence through the relay with its pings
# lost or its link cut (PeerSilence). Apart, so that `ctest -R LanRace` runs the races.
redline_test(net_tests LINKS redline_app SOURCES app/net/message_codec_test.cpp app/net/own_car_prediction_test.cpp
  app/net/put_back_watch_test.cpp app/net/input_batcher_test.cpp app/net/race_server_input_test.cpp)
redline_test(lan_race_tests LINKS redline_app SOURCES app/net/lan_race_test.cpp app/net/peer_silence_test.cpp)
redline_test(net_thread_tests LINKS redline_app SOURCES app/net/net_window_thread_test.cpp)
redline_cli_test(net_thread_tests)
redline_cli_test(lan_race_tests)
