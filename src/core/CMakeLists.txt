# core: no dependencies. Errors, units, hashing, the fixed tick.
add_library(redline_core STATIC state_hash.cpp error.cpp utf8.cpp)
redline_layer_headers(redline_core core)
redline_warnings(redline_core)
