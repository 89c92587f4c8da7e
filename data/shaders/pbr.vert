// Medium and up: the lighting per fragment (pbr.frag). The normal goes through the inverse
// transpose of the model matrix: the wheels are scaled unevenly (width against radius).
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec4 a_colour;
layout(location = 2) in vec3 a_normal;
// u_model: model_uniform.glsl, or model_instanced.glsl's per instance.
uniform mat4 u_view_projection;
uniform mat4 u_light;
uniform mat4 u_light_far;  // The far cascade's (pbr.frag).
// Another car of the race: its own paint where the body has the car mesh's paint colour
// (u_paint_from, assets/car_mesh.h's kCarPaint); u_paint.a 0 leaves every colour as it is.
uniform vec3 u_paint_from;
uniform vec4 u_paint;
vec3 paintOf(vec3 colour) {
  return u_paint.a > 0.5 && distance(colour, u_paint_from) < 0.02 ? u_paint.rgb : colour;
}
out vec3 v_world;
out vec3 v_normal;
out vec3 v_albedo;
out vec3 v_light;
out vec3 v_light_far;
flat out int v_material;  // render/surface_detail.h's SurfaceMaterial, from the alpha byte.
void main() {
  v_material = int(a_colour.a * 255.0 + 0.5);
  vec4 w = u_model * vec4(a_position, 1.0);
  v_world = w.xyz;
  v_normal = transpose(inverse(mat3(u_model))) * a_normal;
  v_albedo = srgbToLinear(clamp(paintOf(a_colour.rgb), 0.0, 1.0));
  v_light = (u_light * w).xyz;
  v_light_far = (u_light_far * w).xyz;
  gl_Position = u_view_projection * w;
}
