in vec3 v_base;
in vec3 v_sun;
in vec3 v_light;
in vec3 v_light_car;
uniform sampler2DShadow u_shadow;
uniform sampler2DShadow u_shadow_car;  // 7.8 mm texels round the player's car.
uniform float u_car_cascade;           // 1: the car cascade is drawn this frame.
uniform float u_alpha;
out vec4 o_colour;
void main() {
  // Still one tap: the car's square where the fragment is in it, the near map elsewhere.
  vec2 d = abs(v_light_car.xy - 0.5);
  float lit;
  if (u_car_cascade > 0.5 && max(d.x, d.y) < 0.5) {
    lit = texture(u_shadow_car, v_light_car);
  } else {
    lit = texture(u_shadow, v_light);
  }
  o_colour = vec4(v_base + v_sun * lit, u_alpha);
}
