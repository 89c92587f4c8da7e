# Google Benchmark micro-benchmarks of the race tick's hot parts. Built, never run by ctest:
# timings are figures, not pass/fail. Run build/benchmarks/race_tick_benchmarks by hand.
add_executable(race_tick_benchmarks race_tick_benchmarks.cpp)
target_link_libraries(race_tick_benchmarks PRIVATE redline_assets redline_sim benchmark::benchmark)
target_compile_definitions(race_tick_benchmarks PRIVATE REDLINE_DATA_DIR="${REDLINE_DATA_DIR}")
redline_warnings(race_tick_benchmarks)
