# Fuzz harnesses (docs/design.md, "Fuzzing"): one LLVMFuzzerTestOneInput per loader, built two
# ways from the same file. In the normal and sanitizer builds, each is a ctest test that runs its
# seed corpus and its regressions (replay_corpus_main.cpp); with REDLINE_FUZZ (clang-14,
# scripts/fuzz), each is a libFuzzer executable, <target>_fuzzer.
set(REDLINE_FUZZ_CORPUS_DIR ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
set(REDLINE_FUZZ_REGRESSIONS_DIR ${CMAKE_CURRENT_SOURCE_DIR}/regressions)

# The settings reader lives in the app, which pulls in SDL and GL; its two files need only the
# layers below the app, so the harness compiles them itself.
add_library(redline_fuzz_settings STATIC ${CMAKE_SOURCE_DIR}/src/app/settings/settings_file.cpp
  ${CMAKE_SOURCE_DIR}/src/app/settings/settings_keys.cpp ${CMAKE_SOURCE_DIR}/src/app/io/feedback_choice.cpp
  ${CMAKE_SOURCE_DIR}/src/render/quality_preset.cpp ${CMAKE_SOURCE_DIR}/src/render/time_of_day.cpp)
target_link_libraries(redline_fuzz_settings PUBLIC redline_assets redline_input redline_audio
  PRIVATE tomlplusplus::tomlplusplus)
# The app's include root (cmake/Layers.cmake) for those files' own headers, and the renderer's
# for the quality preset's and the time of day's names (quality_preset.cpp, time_of_day.cpp: plain
# text and arithmetic, no GL).
redline_layer_headers(redline_fuzz_settings app)
redline_layer_headers(redline_fuzz_settings render)
redline_warnings(redline_fuzz_settings)

# The LAN race's message codec lives in the app too; it needs only the assets (driver names).
add_library(redline_fuzz_net STATIC ${CMAKE_SOURCE_DIR}/src/app/net/message_codec.cpp)
target_link_libraries(redline_fuzz_net PUBLIC redline_assets)
redline_layer_headers(redline_fuzz_net app)
redline_warnings(redline_fuzz_net)
# The leaderboard service's decoder and the service itself (app/net, app/records/verified), without
# the rest of the app (SDL, GL): their files compiled here over the layers below.
add_library(redline_fuzz_board STATIC ${CMAKE_SOURCE_DIR}/src/app/net/leaderboard_messages.cpp
  ${CMAKE_SOURCE_DIR}/src/app/net/leaderboard_service.cpp ${CMAKE_SOURCE_DIR}/src/app/records/verified/lap_verifier.cpp
  ${CMAKE_SOURCE_DIR}/src/app/records/verified/stock_car.cpp ${CMAKE_SOURCE_DIR}/src/app/records/verified/track_catalog.cpp
  ${CMAKE_SOURCE_DIR}/src/app/records/verified/sqlite_records.cpp ${CMAKE_SOURCE_DIR}/src/app/records/lap_recorder.cpp)
target_link_libraries(redline_fuzz_board PUBLIC redline_assets PRIVATE tomlplusplus::tomlplusplus)
redline_layer_headers(redline_fuzz_board app)
redline_warnings(redline_fuzz_board)

function(redline_fuzz_target name)
  set(source ${CMAKE_CURRENT_SOURCE_DIR}/${name}_fuzz.cpp)
  if(REDLINE_FUZZ)
    add_executable(${name}_fuzzer ${source})
    target_link_options(${name}_fuzzer PRIVATE -fsanitize=fuzzer)
    set(exe ${name}_fuzzer)
  else()
    add_executable(${name}_corpus ${source} replay_corpus_main.cpp)
    set(exe ${name}_corpus)
    add_test(NAME fuzz_corpus.${name}
             COMMAND ${exe} ${REDLINE_FUZZ_CORPUS_DIR}/${name} ${REDLINE_FUZZ_REGRESSIONS_DIR}/${name})
    set_tests_properties(fuzz_corpus.${name} PROPERTIES TIMEOUT 300)
  endif()
  target_link_libraries(${exe} PRIVATE ${ARGN})
  target_include_directories(${exe} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  redline_warnings(${exe})
endfunction()

redline_fuzz_target(car_toml redline_assets)
redline_fuzz_target(track_spec redline_assets)
redline_fuzz_target(centerline_csv redline_assets)
redline_fuzz_target(tumftm_csv redline_assets)
redline_fuzz_target(heightmap redline_assets)
redline_fuzz_target(replay redline_assets)
redline_fuzz_target(ghost redline_assets)
redline_fuzz_target(settings redline_fuzz_settings)
redline_fuzz_target(records_db redline_assets)
redline_fuzz_target(mesh_import redline_assets)
redline_fuzz_target(torcs_track redline_assets)
# The SCR protocol's messages (app/scr/scr_wire.h: text only, no sockets or SDL). Its library
# is the app's, which the fuzz build leaves out; its files need only sim, so there the harness
# compiles them itself.
if(TARGET redline_scr_wire)
  redline_fuzz_target(scr_message redline_scr_wire)
else()
  add_library(redline_fuzz_scr STATIC ${CMAKE_SOURCE_DIR}/src/app/scr/scr_wire.cpp
    ${CMAKE_SOURCE_DIR}/src/app/scr/scr_driver_input.cpp ${CMAKE_SOURCE_DIR}/src/app/scr/scr_simple_driver.cpp)
  target_link_libraries(redline_fuzz_scr PUBLIC redline_sim)
  redline_layer_headers(redline_fuzz_scr app)
  redline_warnings(redline_fuzz_scr)
  redline_fuzz_target(scr_message redline_fuzz_scr)
endif()
redline_fuzz_target(race_message redline_fuzz_net)
redline_fuzz_target(board_message redline_fuzz_board)
