# app: the CLI, the game window and its loop. Everything else links in here.
add_library(redline_app STATIC car_selection.cpp result_json.cpp test_command.cpp
  bench_command.cpp play_command.cpp drive_command.cpp track_command.cpp race_json.cpp
  lap_recorder.cpp records_path.cpp ffb_log.cpp settings/settings_file.cpp replay_command.cpp
  leaderboard_command.cpp gl_window.cpp game_session.cpp screenshot.cpp render_command.cpp
  game_window.cpp io/feedback_choice.cpp io/controller_db.cpp io/display_choice.cpp io/game_controls.cpp
  io/game_feedback.cpp io/car_sound.cpp io/game_audio.cpp io/settings_menu.cpp io/game_io.cpp
  game_records.cpp session_replay.cpp replay_scene.cpp replay_viewer.cpp replay_window.cpp game_competition.cpp
  huge_pages.cpp process_clock.cpp cpu_phase_timer.cpp)
target_link_libraries(redline_app PUBLIC redline_ui redline_input_sdl redline_audio_sdl nlohmann_json::nlohmann_json
  PRIVATE tomlplusplus::tomlplusplus)
target_include_directories(redline_app SYSTEM PRIVATE ${STB_INCLUDE_DIR})
redline_warnings(redline_app)

add_executable(redline main.cpp)
target_link_libraries(redline PRIVATE redline_app CLI11::CLI11)
redline_warnings(redline)
