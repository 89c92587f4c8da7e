// The effects pass (render/passes/effects_pass.h): skid marks, the contact shadow and tyre smoke,
// each a quad with its own colour and opacity, in world space.
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec2 a_uv;  // −1..1 across the quad.
layout(location = 2) in vec4 a_colour;
uniform mat4 u_view_projection;
out vec2 v_uv;
out vec4 v_colour;
void main() {
  v_uv = a_uv;
  v_colour = a_colour;
  gl_Position = u_view_projection * vec4(a_position, 1.0);
}
