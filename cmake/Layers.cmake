# Each layer's library exports only its own headers. src/ holds every layer side by side, so it
# cannot be an include root: a sim file could then include "render/frustum.h" and build. Instead
# each layer gets a root of its own in the build tree, holding one link, <root>/<layer> ->
# src/<layer> (Box2D's public include/ apart from src/, without moving the sources). A library
# puts its root on its PUBLIC include path, so `#include "sim/x.h"` works for sim and for what
# links sim, and the headers of a layer that sim does not link are not found.
# tests/layering checks that the build refuses such an include.
function(redline_layer_headers target layer)
  set(root "${CMAKE_BINARY_DIR}/layers/${layer}")
  file(MAKE_DIRECTORY "${root}")
  file(CREATE_LINK "${CMAKE_SOURCE_DIR}/src/${layer}" "${root}/${layer}" SYMBOLIC)
  target_include_directories(${target} PUBLIC "${root}")
endfunction()
