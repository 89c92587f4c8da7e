layout(location = 0) in vec3 a_position;
// u_model: model_uniform.glsl, or model_instanced.glsl's per instance.
uniform mat4 u_view_projection;
void main() { gl_Position = u_view_projection * u_model * vec4(a_position, 1.0); }
