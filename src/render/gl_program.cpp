#include "render/gl_program.h"

#include <stdexcept>
#include <string>

namespace redline {

namespace {

// The info log of a shader or program whose compile or link failed: `get_log` is
// glGetShaderInfoLog or glGetProgramInfoLog.
template <typename GetLog>
std::string infoLog(GLuint id, GetLog get_log) {
  char log[2048] = {};
  get_log(id, sizeof log, nullptr, log);
  return log;
}

GLuint compile(GLenum type, const char* source) {
  const GLuint shader = glCreateShader(type);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    const std::string log = infoLog(shader, glGetShaderInfoLog);
    glDeleteShader(shader);
    throw std::runtime_error("shader does not compile (fix its source in src/render): " + log);
  }
  return shader;
}

}  // namespace

GLuint linkProgram(const char* vertex_source, const char* fragment_source) {
  const GLuint vs = compile(GL_VERTEX_SHADER, vertex_source);
  const GLuint fs = compile(GL_FRAGMENT_SHADER, fragment_source);
  const GLuint program = glCreateProgram();
  glAttachShader(program, vs);
  glAttachShader(program, fs);
  glBindAttribLocation(program, 0, "a_position");
  glBindAttribLocation(program, 1, "a_colour");
  glBindAttribLocation(program, 2, "a_normal");
  glLinkProgram(program);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (!ok) {
    const std::string log = infoLog(program, glGetProgramInfoLog);
    glDeleteProgram(program);
    throw std::runtime_error("shader program does not link: " + log);
  }
  return program;
}

}  // namespace redline
