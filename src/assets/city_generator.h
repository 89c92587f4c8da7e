#pragma once
// The procedural city inside the circuit (report 5.2: the Greeble plug-in covered a plane with
// buildings in a few steps). Blocks on a grid across the track's infield, each a building of
// random footprint, height and facade from a seed, kept clear of the road and its walls. Tall
// buildings step back in tiers above a podium. The walls keep the cars out of the infield, so the
// city is visual only; no building stands where a car can reach it.
//
// Two meshes come from one plan: the shells (a box per tier: what every level of detail draws)
// and the facade detail of city_detail.h (windows, ledges, parapets, roof plant: drawn near).

#include <cstdint>
#include <vector>

#include "assets/mesh_builder.h"
#include "sim/track/centerline.h"
#include "sim/track/occluder.h"
#include "sim/world/heightfield.h"
#include "sim/world/triangle_mesh.h"

namespace redline {

struct CitySettings {
  std::uint64_t seed = 2008;
  double block_m = 34;          ///< Grid pitch (m).
  double min_footprint_m = 12;  ///< Building width/depth range (m).
  double max_footprint_m = 26;
  double min_height_m = 8;
  double max_height_m = 70;
  double clearance_m = 10;      ///< From the road's edge to the nearest building (m).
  double podium_above_m = 30;   ///< Buildings taller than this (m) stand on a podium.
};

/// What a facade is made of; it sets the walls' colour and how the windows are laid out.
enum class Facade { Concrete, Sandstone, Brick, CurtainGlass };

struct Building {
  PlanFrame frame;              ///< Footprint centre and heading.
  std::vector<FrameBox> tiers;  ///< Bottom first; each stands on the roof of the one below.
  Facade facade = Facade::Concrete;
  VertexColour wall{0.6f, 0.6f, 0.6f};
  std::uint64_t detail_seed = 0;  ///< The facade detail's own random stream.
};

/// Where the buildings stand, from the seed: the same plan for the same line and settings.
std::vector<Building> planCity(const Centerline& line, const CitySettings& settings);

/// A box per tier, walls and roof (ten triangles a tier).
TriangleMesh cityShells(const std::vector<Building>& buildings);

/// The same boxes as cityShells, as solids a renderer may cull behind (Track::occluders). On a
/// terrain, only those of buildings whose foot is nowhere above the ground under them: the shells
/// have no floor, so one standing over a dip can be seen under and through.
std::vector<Occluder> cityOccluders(const std::vector<Building>& buildings, const Heightfield* terrain = nullptr);

/// The shells of planCity's buildings; `buildings` receives their count.
TriangleMesh generateCity(const Centerline& line, const CitySettings& settings, int* buildings = nullptr);

/// True when (x, y) lies inside the closed centerline (even–odd rule).
bool insideLap(const Centerline& line, double x, double y);

}  // namespace redline
