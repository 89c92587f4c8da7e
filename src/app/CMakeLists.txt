# app: the CLI, the game window and its loop. Everything else links in here.
add_library(redline_app STATIC cli/car_selection.cpp cli/result_json.cpp cli/test_command.cpp cli/soak_rollover.cpp
  cli/bench_command.cpp cli/play_command.cpp cli/drive_command.cpp cli/track_command.cpp cli/track_laptime_command.cpp cli/laptime_trace.cpp cli/track_import_command.cpp cli/race_json.cpp
  cli/race_results_text.cpp cli/bad_input.cpp
  records/lap_recorder.cpp records/records_path.cpp cli/ffb_log.cpp settings/settings_file.cpp settings/settings_keys.cpp cli/replay_command.cpp
  cli/leaderboard_command.cpp game/gl_window.cpp game/game_session.cpp game/screenshot.cpp cli/render_command.cpp
  game/game_window.cpp io/feedback_choice.cpp io/controller_db.cpp io/display_choice.cpp io/game_controls.cpp
  io/game_feedback.cpp io/car_sound.cpp io/game_audio.cpp io/settings_menu.cpp io/controls_overlay.cpp io/game_io.cpp
  records/game_records.cpp game/session_replay.cpp game/replay_scene.cpp game/replay_viewer.cpp game/replay_window.cpp game/game_competition.cpp
  game/process_clock.cpp cli/cpu_phase_timer.cpp
  game/opponents.cpp game/sector_clock.cpp game/field_view.cpp game/main_menu.cpp game/stop_signal.cpp
  game/race_view.cpp game/split_layout.cpp game/split_window.cpp
  scr/scr_udp.cpp scr/scr_race.cpp scr/scr_builtin_client.cpp
  scr/scr_drive_command.cpp scr/scr_bench.cpp scr/scr_realtime.cpp
  cli/server_command.cpp cli/server_json.cpp cli/drive_connect.cpp cli/server_bench.cpp
  net/message_codec.cpp net/enet_host.cpp net/race_server.cpp net/car_snapshot_of.cpp net/race_client.cpp net/dead_reckoning.cpp
  net/own_car_prediction.cpp net/remote_cars.cpp net/window_link.cpp net/race_car.cpp net/net_window.cpp
  net/net_window_input.cpp net/net_window_ticks.cpp net/net_window_thread.cpp net/put_back_watch.cpp)
# The SCR protocol's text and what a client's actuators mean to the sim (no sockets, no SDL): a
# library of its own, so the fuzzer and the unit tests link it alone.
add_library(redline_scr_wire STATIC scr/scr_wire.cpp scr/scr_driver_input.cpp scr/scr_simple_driver.cpp)
target_link_libraries(redline_scr_wire PUBLIC redline_sim)
redline_layer_headers(redline_scr_wire app)
redline_warnings(redline_scr_wire)
target_link_libraries(redline_app PUBLIC redline_scr_wire redline_ui redline_input_sdl redline_input_ftdi redline_audio_sdl nlohmann_json::nlohmann_json PkgConfig::ENET
  PRIVATE tomlplusplus::tomlplusplus PkgConfig::PQXX)
# The verified leaderboard: laps checked by re-simulation, kept in SQLite or PostgreSQL, served
# over ENet (messages 0x40-0x4F).
target_sources(redline_app PRIVATE records/verified/stock_car.cpp records/verified/track_catalog.cpp
  records/verified/lap_verifier.cpp records/verified/sqlite_records.cpp records/verified/postgres_records.cpp
  records/verified/records_config.cpp net/leaderboard_messages.cpp net/leaderboard_service.cpp
  net/leaderboard_host.cpp net/leaderboard_client.cpp net/board_submitter.cpp
  cli/leaderboard_server_command.cpp)
target_include_directories(redline_app SYSTEM PRIVATE ${STB_INCLUDE_DIR})
redline_layer_headers(redline_app app)
redline_warnings(redline_app)

add_executable(redline main.cpp)
target_link_libraries(redline PRIVATE redline_app CLI11::CLI11)
redline_warnings(redline)
