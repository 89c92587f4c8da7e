// The model matrix of an instanced prop (render/passes/scenery_pass.h): built from the
// instance's base (m), its heading about z (rad) and its uniform scale, so that a vertex shader
// written for one mesh (`u_model`) draws every instance unchanged.
layout(location = 3) in vec4 a_instance;  // x, y, z of the base (m), heading (rad)
layout(location = 4) in float a_instance_scale;
mat4 instanceModel() {
  float c = cos(a_instance.w) * a_instance_scale;
  float s = sin(a_instance.w) * a_instance_scale;
  return mat4(c, s, 0.0, 0.0, -s, c, 0.0, 0.0, 0.0, 0.0, a_instance_scale, 0.0, a_instance.xyz, 1.0);
}
#define u_model instanceModel()
