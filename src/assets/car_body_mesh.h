#pragma once
// The R8 (Type 42) body as a smooth lofted surface, built from the car file's dimensions at
// several levels of detail. A grid of stations along the car (nose to tail) by points round a
// cross-section (floor, sill, the hips, the shoulder, then the greenhouse or the hood and deck
// as a superellipse cap to the centre line), rounded off at both ends and closed by a fan there.
// The profiles that shape it (heights, widths, the greenhouse's inset) are smooth monotone cubics
// through knots measured off the R8's side and plan views, as fractions of its length (4.43 m)
// and height (1.252 m), so another car file's dimensions stretch the same shape.
//
// Body and glass together (with the mirrors and the exhausts, each closed on its own) are closed
// surfaces wound counter-clockwise from outside: every edge is shared by two triangles, once each
// way. Colours are per quad with vertices shared inside a colour (the renderer's smooth normals
// weld across colours and split only at creases).

#include <array>
#include <cstdint>
#include <vector>

#include "sim/vehicle/car_settings.h"
#include "sim/world/triangle_mesh.h"

namespace redline {

/// Which lamp a body vertex belongs to (the renderer's u_lights, render/car_lights.h); carried
/// to the shaders in the vertex colour's alpha byte as kLightTagBase + the value.
enum class CarLamp : std::uint8_t { None = 0, Head = 1, Tail = 2, Reverse = 3 };
inline constexpr std::uint8_t kLightTagBase = 9;  ///< Head 10, tail 11, reverse 12.

struct CarBodyLevel {
  TriangleMesh body;                 ///< Opaque: paint, trim, grille, blades, lamps, mirrors, exhausts.
  std::vector<CarLamp> lamps;        ///< Per body vertex.
  TriangleMesh glass;                ///< Windscreen, side windows, the engine cover's glass.
};

/// Stations along the car and points round its section at each level: level 0 is the nearest
/// (about 30 000 triangles), each next one about a quarter of it.
inline constexpr int kCarLevels = 3;

/// `level` 0 (finest) .. kCarLevels − 1. Car frame: origin at the centre of mass, x right,
/// y forward, z up (m).
CarBodyLevel buildCarBody(const CarSettings& car, int level);

/// The body's paint (brilliant red): the renderer repaints it per car by matching this colour.
inline constexpr VertexColour kCarPaint{0.72f, 0.05f, 0.04f};

}  // namespace redline
