// Per-fragment light in linear HDR (tonemap.frag maps it to the display):
//   L = (1 − F)·albedo/π · E_sun·(n·l)·shadow   Lambert diffuse
//     + D·G·F / (4 (n·l)(n·v)) · E_sun·(n·l)·shadow   GGX specular (Walter et al. 2007),
//       Smith–Schlick G with k = (r + 1)²/8, Schlick's Fresnel from F0
//     + albedo · sky irradiance by the normal's elevation   the sky's ambient light
//     + F(n·v) · sky radiance in the mirror direction · (1 − r)²   its reflection (paint, glass)
// then the aerial perspective: mixed towards the sky's radiance along the view by exp(−σd).
in vec3 v_world;
in vec3 v_normal;
in vec3 v_albedo;
in vec3 v_light;
in vec3 v_light_far;
flat in int v_material;
uniform sampler2D u_detail;    // render/surface_detail.h: R asphalt, G grass, B concrete; 0.5 = as is.
uniform float u_detail_on;
uniform sampler2DShadow u_shadow;
uniform int u_shadow_taps;     // 1, 9 (3×3) or 16 (Poisson disc); each a bilinear 2×2 compare.
uniform float u_shadow_texel;  // One texel of the map, in its texture coordinates.
uniform sampler2DShadow u_shadow_far;  // The far cascade: the same texels over 4× the width.
uniform int u_cascades;        // 1, or 2 with the far cascade.
uniform vec3 u_eye;
uniform float u_fog_density;   // σ, 1/m.
uniform float u_roughness;     // Perceptual roughness r; α = r².
uniform float u_f0;            // Reflectance at normal incidence (0.04 for dielectrics).
uniform float u_alpha;
// The car's lamps (render/car_lights.h): head, tail, reverse, each a multiple of its colour's
// radiance added to the lamp's vertices (v_material 10, 11, 12: assets/car_body_mesh.h).
uniform vec3 u_lights;
// 1 on the car's paint on high and ultra: a clear coat over it, a second, smoother interface.
uniform float u_clearcoat;
out vec4 o_colour;

const float kPi = 3.14159265;
const vec2 kPoisson[16] = vec2[](
    vec2(-0.94201624, -0.39906216), vec2(0.94558609, -0.76890725), vec2(-0.09418410, -0.92938870),
    vec2(0.34495938, 0.29387760), vec2(-0.91588581, 0.45771432), vec2(-0.81544232, -0.87912464),
    vec2(-0.38277543, 0.27676845), vec2(0.97484398, 0.75648379), vec2(0.44323325, -0.97511554),
    vec2(0.53742981, -0.47373420), vec2(-0.26496911, -0.41893023), vec2(0.79197514, 0.19090188),
    vec2(-0.24188840, 0.99706507), vec2(-0.81409955, 0.91437590), vec2(0.19984126, 0.78641367),
    vec2(0.14383161, -0.14100790));

float sunShadow() {
  // Beyond the near map (less the filter's reach), the far cascade: four bilinear compares
  // half a texel apart, a 3×3-texel footprint of texels four times as wide.
  float reach = 3.0 * u_shadow_texel;
  bool near = all(greaterThan(v_light.xy, vec2(reach))) && all(lessThan(v_light.xy, vec2(1.0 - reach)));
  if (u_cascades > 1 && !near) {
    float lit = 0.0;
    for (int i = 0; i < 4; ++i) {
      vec2 o = (vec2(i % 2, i / 2) - 0.5) * u_shadow_texel;
      lit += texture(u_shadow_far, v_light_far + vec3(o, 0.0));
    }
    return lit / 4.0;
  }
  if (u_shadow_taps <= 1) return texture(u_shadow, v_light);
  float lit = 0.0;
  if (u_shadow_taps == 9) {
    for (int y = -1; y <= 1; ++y)
      for (int x = -1; x <= 1; ++x) lit += texture(u_shadow, v_light + vec3(vec2(x, y) * u_shadow_texel, 0.0));
    return lit / 9.0;
  }
  for (int i = 0; i < 16; ++i) lit += texture(u_shadow, v_light + vec3(kPoisson[i] * 2.5 * u_shadow_texel, 0.0));
  return lit / 16.0;
}

void main() {
  vec3 to_eye = u_eye - v_world;
  float dist = length(to_eye);
  vec3 v = to_eye / dist;
  vec3 n = normalize(v_normal);
  if (dot(n, v) < 0.0) n = -n;  // Two-sided: walls and panes are seen from both sides.
  vec3 albedo = v_albedo;
  if (u_detail_on > 0.5 && v_material >= 1 && v_material <= 3) {
    // Planar by the normal's dominant axis (the ground from above, walls from the side); a
    // second, seven times coarser lookup breaks up the first's tiling.
    vec3 an = abs(n);
    vec2 p = an.z > 0.7 ? v_world.xy : (an.x > an.y ? v_world.yz : v_world.xz);
    float tile_m = v_material == 1 ? 2.0 : (v_material == 2 ? 3.0 : 4.0);
    vec4 d = texture(u_detail, p / tile_m);
    vec4 e = texture(u_detail, p / (7.0 * tile_m) + vec2(0.37, 0.61));
    float k = v_material == 1 ? d.r : (v_material == 2 ? d.g : d.b);
    float k2 = v_material == 1 ? e.r : (v_material == 2 ? e.g : e.b);
    albedo *= (2.0 * k) * (0.7 + 0.6 * k2);
  }
  vec3 l = u_sun;
  vec3 h = normalize(l + v);
  float nl = max(dot(n, l), 0.0);
  float nv = max(dot(n, v), 1e-4);
  float nh = max(dot(n, h), 0.0);
  float vh = max(dot(v, h), 0.0);
  float a = u_roughness * u_roughness;
  float a2 = a * a;
  float dd = nh * nh * (a2 - 1.0) + 1.0;
  float D = a2 / (kPi * dd * dd);
  float k = (u_roughness + 1.0) * (u_roughness + 1.0) / 8.0;
  float G = (nl / (nl * (1.0 - k) + k)) * (nv / (nv * (1.0 - k) + k));
  float F = u_f0 + (1.0 - u_f0) * pow(1.0 - vh, 5.0);
  float spec = D * G * F / max(4.0 * nl * nv, 1e-4);
  float shadow = nl > 0.0 ? sunShadow() : 0.0;
  vec3 sun = sunIlluminance() * nl * shadow;
  vec3 colour = ((1.0 - F) * albedo / kPi + spec) * sun;
  // The sky's irradiance: the zenith's colour for a face looking up, the horizon's for a wall,
  // the ground's bounce (a darker horizon) for one looking down.
  // A face looking up sees the whole dome, whose mean is between the zenith and the horizon.
  vec3 side = skyHorizon(), up = 0.5 * (skyRadiance(vec3(0.0, 0.0, 1.0)) + side);
  vec3 sky = n.z >= 0.0 ? mix(side, up, n.z) : mix(side, side * 0.35, -n.z);
  float fv = u_f0 + (1.0 - u_f0) * pow(1.0 - nv, 5.0);
  float smooth_share = (1.0 - u_roughness) * (1.0 - u_roughness);
  vec3 r = reflect(-v, n);
  // Below the horizon the mirror direction meets the ground (or, through a windscreen from
  // inside, the dash): far darker than the sky.
  float sees_sky = mix(0.12, 1.0, smoothstep(-0.25, 0.05, r.z));
  vec3 reflected = fv * smooth_share * sees_sky * skyRadiance(normalize(vec3(r.xy, max(r.z, 0.0))));
  float alpha = u_alpha;
  if (u_alpha < 1.0) {
    // Glass: blended as bg·(1 − α) + colour·α, it has no diffuse light of its own; α is what
    // its tint absorbs, and the sky's reflection adds over what shows through (hence ÷ α).
    colour = albedo * sky * 0.25 + reflected / max(alpha, 0.05);
  } else {
    colour += albedo * sky * 0.55 + reflected;
    if (u_clearcoat > 0.0) {
      // The clear coat: a smooth dielectric layer (r 0.08, F0 0.04) over the paint, whose
      // Fresnel share takes its light away from the paint under it and gives back the sun's
      // sharp highlight and the sky's mirror image: GGX with Smith–Schlick G, as above.
      const float rc = 0.08;
      float ac = rc * rc, ac2 = ac * ac;
      float ddc = nh * nh * (ac2 - 1.0) + 1.0;
      float Dc = ac2 / (kPi * ddc * ddc);
      float kc = (rc + 1.0) * (rc + 1.0) / 8.0;
      float Gc = (nl / (nl * (1.0 - kc) + kc)) * (nv / (nv * (1.0 - kc) + kc));
      float Fc = 0.04 + 0.96 * pow(1.0 - vh, 5.0);
      float fcv = 0.04 + 0.96 * pow(1.0 - nv, 5.0);
      vec3 coat = Dc * Gc * Fc / max(4.0 * nl * nv, 1e-4) * sun +
                  fcv * sees_sky * skyRadiance(normalize(vec3(r.xy, max(r.z, 0.0))));
      colour = colour * (1.0 - fcv) + coat * u_clearcoat;
    }
  }
  // Emissive (the start lights; scenery_pass.cpp's kEmissive): half again a sunlit face's light.
  if (v_material == 4) colour = albedo * sunIlluminance() * 0.5;
  if (v_material >= 10 && v_material <= 12) colour += u_lights[v_material - 10] * (6.0 * albedo + 0.5);
  float keep = exp(-u_fog_density * dist);
  vec3 air = skyRadiance(normalize(vec3(-v.xy, max(-v.z, 0.0) + 0.02)));
  o_colour = vec4(mix(air, colour, keep), alpha);
}
