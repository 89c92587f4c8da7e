#include "sim/world/surface.h"

#include <array>

namespace redline {

namespace {

// Rolling resistance of pneumatic tyres (Carvill, Mechanical Engineer's Data Handbook, 1993):
// new asphalt/concrete 0.01, loose worn gravel 0.04, medium hard soil 0.08, sand 0.1-0.2.
// Grass run-off is turf on soil: "medium hard soil", 0.08 - 0.01 = 0.07 more than asphalt. A
// gravel trap is a deep bed of loose rounded gravel that the tire sinks into, built to stop a
// car, which rolls as sand does rather than as a gravel road: the middle of sand's range, 0.15,
// so 0.15 - 0.01 = 0.14 more.
//
// Peak friction (Noon, Engineering Analysis of Vehicular Accidents, 1994, averages for car
// tyres): dry asphaltic concrete 0.65, gravel and dirt road 0.35, wet grassy field 0.20. As
// ratios to asphalt: gravel 0.35 / 0.65 = 0.54, grass 0.20 / 0.65 = 0.31 (wet grass: the one
// grass figure in the table, and the state run-off grass is in when it matters).
constexpr double kAsphaltRollingResistance = 0.01;
constexpr double kAsphaltMu = 0.65;

const std::array<SurfaceSettings, 3> kSurfaces{{
    {"asphalt", 1.0, 0.0},
    {"grass", 0.20 / kAsphaltMu, 0.08 - kAsphaltRollingResistance},
    {"gravel", 0.35 / kAsphaltMu, 0.15 - kAsphaltRollingResistance},
}};

}  // namespace

const SurfaceSettings& surfaceSettings(Surface surface) {
  const auto i = static_cast<std::size_t>(surface);
  return kSurfaces[i < kSurfaces.size() ? i : 0];
}

std::optional<Surface> surfaceNamed(std::string_view name) {
  for (std::size_t i = 0; i < kSurfaces.size(); ++i) {
    if (name == kSurfaces[i].name) return static_cast<Surface>(i);
  }
  return std::nullopt;
}

}  // namespace redline
