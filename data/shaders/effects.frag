// u_shape 0, a skid mark: soft only across the tread, where rubber thins out at its edges.
// 1, a smoke puff: a round soft blob, densest at its centre. 2, the contact shadow: the sky's light
// kept from under the car, darkest at the middle, (1 − r²)².
// 3, a spark's streak: added light, soft across (its width is a pixel or two's blur), brightest
// at its head (v = 1, where it is now) and fading down its tail; its colour is already linear
// light (effects_pass.cpp), to be added, not decoded.
// u_linear: the scene target holds linear HDR (medium and up), so the sRGB colour is decoded.
in vec2 v_uv;
in vec4 v_colour;
uniform int u_shape;
uniform float u_linear;
out vec4 o_colour;
void main() {
  float a;
  if (u_shape == 3) {
    float across = 1.0 - v_uv.x * v_uv.x;
    o_colour = vec4(v_colour.rgb, v_colour.a * across * (0.45 + 0.55 * (0.5 + 0.5 * v_uv.y)));
    return;
  }
  if (u_shape == 0) {
    a = 1.0 - smoothstep(0.6, 1.0, abs(v_uv.x));
  } else {
    float r2 = dot(v_uv, v_uv);
    if (r2 >= 1.0) discard;
    a = u_shape == 1 ? 1.0 - smoothstep(0.1, 1.0, sqrt(r2)) : (1.0 - r2) * (1.0 - r2);
  }
  vec3 c = u_linear > 0.5 ? srgbToLinear(v_colour.rgb) : v_colour.rgb;
  o_colour = vec4(c, v_colour.a * a);
}
