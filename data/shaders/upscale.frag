// The scene target scaled up to the window (render/render_scale.h, render/passes/upscale_pass.h):
// a bilinear tap at the window pixel's place in the target, sharpened in the same pass by
// contrast-adaptive sharpening (after AMD's FidelityFX CAS, Lottes 2019), its five-tap form.
// The tap's four neighbours one target texel away (bilinear taps too) give a local minimum mn and
// maximum mx per channel; the sharpening weight is
//     w = peak · sqrt(clamp(min(mn, 1 − mx) / mx, 0, 1)),   peak = −1 / mix(8, 5, sharpness),
// and the pixel (c + w·(n + s + e + w)) / (1 + 4w): a negative lobe that restores the contrast
// the bilinear stretch took from an edge, weakest where the neighbourhood is already near black
// or white (so it cannot ring past either), strongest in mid tones. 1 + 4w ≥ 1 − 4/5 > 0.
uniform sampler2D u_scene;  // The scene target, linear filtering, clamped to its edges.
uniform vec2 u_origin_px;   // The viewport's lower-left corner in the window (GL's rows, up).
uniform vec2 u_size_px;     // The viewport's size in the window (px).
uniform vec2 u_texel;       // One target texel in texture coordinates: 1 / the target's size.
uniform float u_peak;       // −1 / mix(8, 5, sharpness).
out vec4 o_colour;
void main() {
  vec2 uv = (gl_FragCoord.xy - u_origin_px) / u_size_px;
  vec3 c = texture(u_scene, uv).rgb;
  vec3 n = texture(u_scene, uv + vec2(0.0, u_texel.y)).rgb;
  vec3 s = texture(u_scene, uv - vec2(0.0, u_texel.y)).rgb;
  vec3 e = texture(u_scene, uv + vec2(u_texel.x, 0.0)).rgb;
  vec3 w = texture(u_scene, uv - vec2(u_texel.x, 0.0)).rgb;
  vec3 mn = min(c, min(min(n, s), min(e, w)));
  vec3 mx = max(c, max(max(n, s), max(e, w)));
  vec3 amp = sqrt(clamp(min(mn, 1.0 - mx) / max(mx, vec3(1.0 / 256.0)), 0.0, 1.0));
  vec3 lobe = amp * u_peak;
  o_colour = vec4(clamp((c + (n + s + e + w) * lobe) / (1.0 + 4.0 * lobe), 0.0, 1.0), 1.0);
}
