#pragma once
// Compiling and linking GLSL 330 programs. A compile or link error is our bug (the sources are
// in the binary), so it throws with the driver's log rather than returning a user-facing error.

#include <epoxy/gl.h>

namespace redline {

/// Links a program from vertex and fragment sources; throws std::runtime_error with the log.
GLuint linkProgram(const char* vertex_source, const char* fragment_source);

}  // namespace redline
