# core: no dependencies. Errors, units, hashing, the fixed tick.
add_library(redline_core STATIC state_hash.cpp error.cpp utf8.cpp)
target_include_directories(redline_core PUBLIC ${CMAKE_SOURCE_DIR}/src)
redline_warnings(redline_core)
