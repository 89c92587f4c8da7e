in vec3 v_base;
in vec3 v_sun;
in vec3 v_light;
in vec3 v_light_car;
// The near map; with u_car_cascade 1 its texture also holds, in its right half, the square round
// the player's car (7.8 mm texels; RenderSettings::car_shadow_half_size_m), and v_light's x is
// already in the left half.
uniform sampler2DShadow u_shadow;
uniform float u_car_cascade;
// The car's square drawn into this share of the right half's side, from its bottom-left corner:
// the render scale's (RenderSettings::render_scale), so that its texels keep to the pixels'.
uniform float u_car_extent;
uniform float u_alpha;
out vec4 o_colour;
void main() {
  // Still one tap: the car's square where the fragment is in it, the near map elsewhere, picked by
  // the coordinates (a second sampler behind a branch cost llvmpipe both taps).
  vec2 d = abs(v_light_car.xy - 0.5);
  bool in_car = u_car_cascade > 0.5 && max(d.x, d.y) < 0.5;
  vec3 at = in_car ? vec3(0.5 + 0.5 * u_car_extent * v_light_car.x, u_car_extent * v_light_car.y, v_light_car.z) : v_light;
  float lit = texture(u_shadow, at);
  // Past the near map's side the tap would land in the car's half: lit there, as the border is.
  if (!in_car && u_car_cascade > 0.5 && (v_light.x < 0.0 || v_light.x > 0.5)) lit = 1.0;
  o_colour = vec4(v_base + v_sun * lit, u_alpha);
}
