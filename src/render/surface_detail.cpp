#include "render/surface_detail.h"

#include <algorithm>
#include <cmath>

#include "render/chunked_mesh.h"

namespace redline {

namespace {

// A 32-bit integer hash (Wellons' "lowbias32"): decorrelated bits from a lattice point.
std::uint32_t hash(std::uint32_t x) {
  x ^= x >> 16;
  x *= 0x7feb352dU;
  x ^= x >> 15;
  x *= 0x846ca68bU;
  x ^= x >> 16;
  return x;
}

float lattice(int x, int y, int period_x, int period_y, std::uint32_t seed) {
  const auto px = static_cast<std::uint32_t>(((x % period_x) + period_x) % period_x);
  const auto py = static_cast<std::uint32_t>(((y % period_y) + period_y) % period_y);
  return static_cast<float>(hash(px * 73856093U ^ py * 19349663U ^ seed) & 0xffffffU) / 16777215.0f;
}

float lattice(int x, int y, int period, std::uint32_t seed) { return lattice(x, y, period, period, seed); }

// Value noise that tiles with `period_x` by `period_y` lattice cells across the texture,
// smoothstep-interpolated.
float noise(float u, float v, int period_x, int period_y, std::uint32_t seed) {
  const float x = u * static_cast<float>(period_x), y = v * static_cast<float>(period_y);
  const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
  float fx = x - static_cast<float>(x0), fy = y - static_cast<float>(y0);
  fx = fx * fx * (3 - 2 * fx), fy = fy * fy * (3 - 2 * fy);
  const float a = lattice(x0, y0, period_x, period_y, seed), b = lattice(x0 + 1, y0, period_x, period_y, seed);
  const float c = lattice(x0, y0 + 1, period_x, period_y, seed), d = lattice(x0 + 1, y0 + 1, period_x, period_y, seed);
  return (a + (b - a) * fx) + ((c + (d - c) * fx) - (a + (b - a) * fx)) * fy;
}

float noise(float u, float v, int period, std::uint32_t seed) { return noise(u, v, period, period, seed); }

float fbm(float u, float v, int period, int octaves, std::uint32_t seed) {
  float sum = 0, amp = 0.5f, norm = 0;
  for (int o = 0; o < octaves; ++o) {
    sum += amp * noise(u, v, period << o, seed + static_cast<std::uint32_t>(o) * 101U);
    norm += amp;
    amp *= 0.5f;
  }
  return sum / norm;
}

}  // namespace

SurfaceMaterial surfaceMaterial(const std::array<float, 3>& c) {
  const float hi = std::max({c[0], c[1], c[2]}), lo = std::min({c[0], c[1], c[2]});
  const float mean = (c[0] + c[1] + c[2]) / 3.0f;
  if (hi - lo < 0.05f && mean > 0.12f && mean < 0.35f) return SurfaceMaterial::Asphalt;
  if (hi - lo < 0.05f && mean > 0.45f && mean < 0.72f) return SurfaceMaterial::Concrete;
  if (c[1] > c[0] + 0.08f && c[1] > c[2] + 0.1f) return SurfaceMaterial::Grass;
  return SurfaceMaterial::Plain;
}

std::vector<std::uint8_t> surfaceDetailTexels(int size) {
  std::vector<std::uint8_t> out(static_cast<std::size_t>(size) * static_cast<std::size_t>(size) * 4);
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      const float u = static_cast<float>(x) / static_cast<float>(size);
      const float v = static_cast<float>(y) / static_cast<float>(size);
      // Asphalt: grains about a texel or two, a quarter of the stones brighter, over a faint
      // low-frequency mottle (patches laid at different times).
      const float grain = noise(u, v, size / 2, 11U);
      const float stone = lattice(x / 3, y / 3, size / 3, 23U) > 0.86f ? 0.22f : 0.0f;
      const float mottle = fbm(u, v, 4, 3, 31U);
      const float asphalt = 0.5f + 0.32f * (grain - 0.5f) + stone + 0.18f * (mottle - 0.5f);
      // Grass: streaks (stretched along v) over clumps, darker between the blades.
      const float blades = noise(u, v, size / 16, size / 4, 41U);
      const float clumps = fbm(u, v, 8, 3, 53U);
      const float grass = 0.5f + 0.35f * (blades - 0.5f) + 0.3f * (clumps - 0.5f);
      // Concrete: a fine grain over soft blotches.
      const float concrete = 0.5f + 0.12f * (noise(u, v, size / 4, 61U) - 0.5f) + 0.2f * (fbm(u, v, 4, 4, 67U) - 0.5f);
      std::uint8_t* t = &out[(static_cast<std::size_t>(y) * static_cast<std::size_t>(size) + static_cast<std::size_t>(x)) * 4];
      t[0] = toUnorm8(asphalt), t[1] = toUnorm8(grass), t[2] = toUnorm8(concrete), t[3] = 255;
    }
  }
  return out;
}

GLuint makeSurfaceDetailTexture(int size, float anisotropy) {
  const std::vector<std::uint8_t> texels = surfaceDetailTexels(size);
  GLuint t = 0;
  glGenTextures(1, &t);
  glBindTexture(GL_TEXTURE_2D, t);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, size, size, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
  glGenerateMipmap(GL_TEXTURE_2D);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
  if (epoxy_gl_version() >= 46 || epoxy_has_gl_extension("GL_EXT_texture_filter_anisotropic") ||
      epoxy_has_gl_extension("GL_ARB_texture_filter_anisotropic")) {
    GLfloat most = 1;
    glGetFloatv(GL_MAX_TEXTURE_MAX_ANISOTROPY_EXT, &most);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY_EXT, std::min(anisotropy, most));
  }
  glBindTexture(GL_TEXTURE_2D, 0);
  return t;
}

}  // namespace redline
