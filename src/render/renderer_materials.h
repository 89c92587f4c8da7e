#pragma once
// The renderer's own constants shared by its files (renderer.cpp, renderer_car.cpp): the
// per-fragment materials and the double-to-float conversion. Not a public header.

#include "core/vec3.h"
#include "render/mat4.h"

namespace redline::render_detail {

// Per-fragment lighting's materials (data/shaders/pbr.frag): perceptual roughness and the
// reflectance at normal incidence. Dielectrics all: 4 % is glass's, paint's clear coat's and
// near enough asphalt's, concrete's and grass's (2 to 5 %).
struct Material {
  float roughness, f0;
};
inline constexpr Material kSceneMaterial{0.85f, 0.04f};
inline constexpr Material kPaint{0.32f, 0.05f};  // A clear coat over the colour.
// High and ultra: the paint under its clear coat (pbr.frag's u_clearcoat) is rougher, a
// metallic base's sheen; the coat gives the sharp reflection.
inline constexpr Material kPaintUnderCoat{0.45f, 0.04f};
inline constexpr Material kTyre{0.75f, 0.04f};
inline constexpr Material kGlass{0.05f, 0.04f};

inline Vec3f toF(const Vec3& v) { return {static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z)}; }

}  // namespace redline::render_detail
