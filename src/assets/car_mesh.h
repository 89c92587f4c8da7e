#pragma once
// The R8 built from the car file's dimensions: the smooth lofted body with its lamps, grille,
// blades, mirrors and tailpipes (car_body_mesh.h) and the wheel with its disc and caliper
// (car_wheel_mesh.h), each at kCarLevels levels of detail, and the cockpit (cockpit_mesh.h). The
// renderer places the wheel four times. Car frame: origin at the centre of mass, x right, y forward, z up (m).

#include <array>
#include <vector>

#include "assets/car_body_mesh.h"
#include "assets/car_wheel_mesh.h"
#include "sim/vehicle/car_settings.h"
#include "sim/world/triangle_mesh.h"

namespace redline {

/// One level of detail of the outside of the car (car_body_mesh.h, car_wheel_mesh.h).
struct CarLevel {
  TriangleMesh body;           ///< Opaque: paint, trim, lamps, mirrors, tailpipes.
  std::vector<CarLamp> lamps;  ///< Per body vertex: which lamp it is part of.
  TriangleMesh glass;          ///< Windshield, side windows, engine-cover glass: drawn blended.
  /// Unit wheel (car_wheel_mesh.h): axis along x, x in −0.5..0.5 (scaled by the tire width),
  /// radius 1 (scaled by the tire's radius); the rim face is at +x (mirror it for the left side).
  TriangleMesh wheel;
  TriangleMesh caliper;        ///< In the wheel's frame; steers with it but does not spin.
};

struct CarMeshes {
  std::array<CarLevel, kCarLevels> levels;  ///< 0 the nearest (about 30 000 triangles).
  TriangleMesh dash;   ///< The cabin the inside camera sees (cockpit_mesh.h): dash, binnacle, pillars.
  TriangleMesh steering_wheel;  ///< cockpit_mesh.h's wheel, in its own plane.
  TriangleMesh needle;          ///< cockpit_mesh.h's gauge needle, in its dial's plane.
};

CarMeshes buildCarMeshes(const CarSettings& car);

}  // namespace redline
