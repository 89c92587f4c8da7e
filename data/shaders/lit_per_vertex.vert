// Low preset, for a software rasteriser: the lighting (sun, sky, fog, the glass's reflection)
// per vertex on flat-shaded triangles; per fragment only one shadow tap (one texel of a compare
// texture) and a multiply-add.
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec4 a_colour;
layout(location = 2) in vec3 a_normal;
// u_model: model_uniform.glsl, or model_instanced.glsl's per instance.
uniform mat4 u_view_projection;
uniform mat4 u_light;
uniform mat4 u_light_car;  // The car cascade's (RenderSettings::car_shadow_half_size_m).
uniform vec3 u_eye;
uniform vec3 u_sun;
uniform vec3 u_sun_colour;  // The time of day's (render/time_of_day.h): white at noon.
uniform vec3 u_sky;
// Another car of the race: its own paint where the body has the car mesh's paint colour
// (u_paint_from, assets/car_mesh.h's kCarPaint); u_paint.a 0 leaves every colour as it is.
uniform vec3 u_paint_from;
uniform vec4 u_paint;
vec3 paintOf(vec3 colour) {
  return u_paint.a > 0.5 && distance(colour, u_paint_from) < 0.02 ? u_paint.rgb : colour;
}
uniform float u_fog_density;
uniform float u_alpha;
// The car's lamps (render/car_lights.h): head, tail, reverse, added to the lamp's vertices
// (tagged 10, 11, 12 in the colour's alpha: assets/car_body_mesh.h) as a share of their colour.
uniform vec3 u_lights;
out vec3 v_base;
out vec3 v_sun;
out vec3 v_light;
out vec3 v_light_car;
void main() {
  vec4 w = u_model * vec4(a_position, 1.0);
  vec3 n = normalize(mat3(u_model) * a_normal);
  vec3 to_eye = u_eye - w.xyz;
  if (dot(n, to_eye) < 0.0) n = -n;  // Two-sided: walls and panes are seen from both sides.
  vec3 albedo = paintOf(a_colour.rgb);
  vec3 ambient = albedo * (0.36 + 0.14 * n.z);
  vec3 sun = albedo * u_sun_colour * (0.8 * max(dot(n, u_sun), 0.0));
  if (u_alpha < 1.0) {
    // Glass: the sky reflected more at grazing angles ((1 − cos θ)³, a softened Schlick).
    float f = pow(1.0 - abs(dot(n, normalize(to_eye))), 3.0);
    ambient = mix(ambient, u_sky, 0.25 + 0.5 * f);
  }
  // Exponential fog: the share of the colour left after d metres is exp(−density·d).
  float keep = exp(-u_fog_density * length(to_eye));
  int tag = int(a_colour.a * 255.0 + 0.5);
  // A lit lamp is brighter than any paint: its colour and some white (the hot centre).
  if (tag >= 10 && tag <= 12) ambient += u_lights[tag - 10] * (1.5 * albedo + 0.2);
  v_base = mix(u_sky, ambient, keep);
  v_sun = sun * keep;
  if (abs(a_colour.a * 255.0 - 4.0) < 0.5) {
    // Emissive (the start lights; scenery_pass.cpp's kEmissive): its own colour, unlit.
    v_base = mix(u_sky, albedo, keep);
    v_sun = vec3(0.0);
  }
  v_light = (u_light * w).xyz;
  v_light_car = (u_light_car * w).xyz;
  gl_Position = u_view_projection * w;
}
