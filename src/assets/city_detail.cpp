#include "assets/city_detail.h"

#include <algorithm>
#include <cmath>

#include "core/split_mix.h"

namespace redline {
namespace {

// How a facade lays out its windows within each bay of a floor: bay width (m), the window's share
// of the bay's width, and its sill and head as shares of the storey.
struct WindowLayout {
  double bay_m;
  double width_share;
  double sill_share, head_share;
};

WindowLayout layoutOf(Facade facade) {
  switch (facade) {
    case Facade::Concrete: return {3.2, 0.55, 0.30, 0.82};
    case Facade::Sandstone: return {3.0, 0.42, 0.28, 0.84};
    case Facade::Brick: return {2.8, 0.40, 0.32, 0.80};
    case Facade::CurtainGlass: return {1.8, 0.92, 0.07, 0.93};  // Glass from floor to floor.
  }
  return {3.0, 0.5, 0.3, 0.8};
}

VertexColour lighter(VertexColour c, float k) {
  return {std::min(1.0f, c[0] * k), std::min(1.0f, c[1] * k), std::min(1.0f, c[2] * k)};
}

// One face of a tier in the building's plan frame: from corner (u, v) along (du, dv), `length` m,
// with outward normal (nu, nv) (the edge turned clockwise: the corners run anticlockwise).
struct Face {
  double u, v, du, dv, length, nu, nv;
};

class DetailBuilder {
 public:
  DetailBuilder(TriangleMesh& mesh, const CityDetailSettings& s) : mesh_(mesh), s_(s) {}

  void building(const Building& b) {
    SplitMix random(b.detail_seed);
    const WindowLayout layout = layoutOf(b.facade);
    const VertexColour frame = lighter(b.wall, b.facade == Facade::CurtainGlass ? 1.5f : 1.18f);
    for (std::size_t t = 0; t < b.tiers.size(); ++t) {
      const FrameBox& tier = b.tiers[t];
      const int floors = std::max(1, static_cast<int>((tier.z1 - tier.z0) / s_.floor_m));
      const double storey = (tier.z1 - tier.z0) / floors;
      for (const Face& face : faces(tier)) {
        const int bays = static_cast<int>(face.length / layout.bay_m);
        if (bays < 1) continue;
        const double bay = face.length / bays;
        for (int f = 0; f < floors; ++f) {
          const double z = tier.z0 + f * storey;
          // Shop fronts along the street: wider and taller glass on the ground floor.
          const bool shop = t == 0 && f == 0 && b.facade != Facade::CurtainGlass;
          const double width = bay * (shop ? 0.8 : layout.width_share);
          const double sill = z + (shop ? 0.45 : layout.sill_share * storey);
          const double head = z + (shop ? storey - 0.55 : layout.head_share * storey);
          for (int k = 0; k < bays; ++k) {
            const double mid = (k + 0.5) * bay;
            window(b.frame, face, mid - 0.5 * width, mid + 0.5 * width, sill, head, frame, glass(random),
                   b.facade != Facade::CurtainGlass);
          }
        }
      }
      // Ledges at the floors of masonry facades (every other floor on brick).
      if (b.facade != Facade::CurtainGlass) {
        const int every = b.facade == Facade::Brick ? 2 : 1;
        for (int f = every; f < floors; f += every) {
          const double z = tier.z0 + f * storey;
          slab(b.frame, {tier.u, tier.v, tier.half_u + s_.ledge_out_m, tier.half_v + s_.ledge_out_m, z - s_.ledge_thick_m, z},
               lighter(b.wall, 1.1f));
        }
      }
      parapet(b.frame, tier, lighter(b.wall, 0.92f));
    }
    roofPlant(b.frame, b.tiers.back(), random);
  }

 private:
  static std::vector<Face> faces(const FrameBox& box) {
    const double u0 = box.u - box.half_u, u1 = box.u + box.half_u;
    const double v0 = box.v - box.half_v, v1 = box.v + box.half_v;
    const double lu = u1 - u0, lv = v1 - v0;
    return {{u0, v0, 1, 0, lu, 0, -1}, {u1, v0, 0, 1, lv, 1, 0}, {u1, v1, -1, 0, lu, 0, 1}, {u0, v1, 0, -1, lv, -1, 0}};
  }

  // Window glass: dark with a blue cast, a little different pane to pane; about one pane in eight
  // catches the sky.
  static VertexColour glass(SplitMix& random) {
    const auto k = static_cast<float>(random.uniform(0.85, 1.15));
    if (random.uniform(0, 1) < 0.12) return {0.42f * k, 0.52f * k, 0.63f * k};
    return {0.13f * k, 0.18f * k, 0.25f * k};
  }

  // A window from a to b along the face and from z0 to z1: the pane in a frame that stands out of
  // the wall, its head, jambs and sill catching the light each from its own side (ten triangles).
  // Curtain glass has no frames: its panes sit just proud of the mullions (two triangles).
  void window(const PlanFrame& f, const Face& face, double a, double b, double z0, double z1,
              const VertexColour& frame, const VertexColour& pane, bool framed) {
    const auto at = [&](double t, double out, double z) {
      return f.at(face.u + face.du * t + face.nu * out, face.v + face.dv * t + face.nv * out, z);
    };
    const double out = framed ? s_.window_depth_m : s_.pane_out_m;
    const Vec3 bl = at(a, 0, z0), br = at(b, 0, z0), tr = at(b, 0, z1), tl = at(a, 0, z1);
    const Vec3 fbl = at(a, out, z0), fbr = at(b, out, z0), ftr = at(b, out, z1), ftl = at(a, out, z1);
    addQuad(mesh_, fbl, fbr, ftr, ftl, pane);
    if (!framed || !s_.frames) return;
    addQuad(mesh_, bl, br, fbr, fbl, frame);  // Sill.
    addQuad(mesh_, ftl, ftr, tr, tl, frame);  // Head.
    addQuad(mesh_, bl, fbl, ftl, tl, frame);
    addQuad(mesh_, fbr, br, tr, ftr, frame);
  }

  // A box with its underside (a ledge is seen from the street below): twelve triangles.
  void slab(const PlanFrame& f, const FrameBox& box, const VertexColour& colour) {
    addBox(mesh_, f, box, colour, colour);
    const double u0 = box.u - box.half_u, u1 = box.u + box.half_u;
    const double v0 = box.v - box.half_v, v1 = box.v + box.half_v;
    addQuad(mesh_, f.at(u0, v1, box.z0), f.at(u1, v1, box.z0), f.at(u1, v0, box.z0), f.at(u0, v0, box.z0), colour);
  }

  // The walls carried up round the roof: outer faces flush with the walls, inner faces a wall's
  // thickness in, and the coping between them (24 triangles).
  void parapet(const PlanFrame& f, const FrameBox& box, const VertexColour& colour) {
    constexpr double kThick = 0.3;
    const double top = box.z1 + s_.parapet_m;
    for (const Face& face : faces(box)) {
      const auto at = [&](double t, double in, double z) {
        return f.at(face.u + face.du * t - face.nu * in, face.v + face.dv * t - face.nv * in, z);
      };
      const double l = face.length;
      addQuad(mesh_, at(0, 0, box.z1), at(l, 0, box.z1), at(l, 0, top), at(0, 0, top), colour);
      addQuad(mesh_, at(l - kThick, kThick, box.z1), at(kThick, kThick, box.z1), at(kThick, kThick, top),
              at(l - kThick, kThick, top), colour);
      addQuad(mesh_, at(0, 0, top), at(l, 0, top), at(l - kThick, kThick, top), at(kThick, kThick, top),
              lighter(colour, 1.1f));
    }
  }

  // One to three boxes on the roof: a lift housing, plant, a water tank's casing.
  void roofPlant(const PlanFrame& f, const FrameBox& roof, SplitMix& random) {
    const int count = 1 + static_cast<int>(random.uniform(0, 3));
    for (int i = 0; i < count; ++i) {
      const double hu = std::min(random.uniform(1.0, 3.0), 0.3 * roof.half_u);
      const double hv = std::min(random.uniform(1.0, 3.0), 0.3 * roof.half_v);
      const double u = roof.u + random.uniform(-1, 1) * (roof.half_u - hu - 1.0);
      const double v = roof.v + random.uniform(-1, 1) * (roof.half_v - hv - 1.0);
      const auto grey = static_cast<float>(random.uniform(0.5, 0.65));
      const double height = random.uniform(1.5, 4.0);
      addBox(mesh_, f, {u, v, hu, hv, roof.z1, roof.z1 + height}, {grey, grey, grey * 1.03f},
             {grey * 0.9f, grey * 0.9f, grey * 0.92f});
    }
  }

  TriangleMesh& mesh_;
  const CityDetailSettings& s_;
};

// Quads a building's detail will hold, a little over: the mesh is reserved once, since growing a
// million-triangle mesh by doubling costs more than building it (copies and fresh pages).
std::size_t quadsAtMost(const Building& b, const CityDetailSettings& s) {
  std::size_t quads = 3 * 5;  // Roof plant.
  const WindowLayout layout = layoutOf(b.facade);
  for (const FrameBox& tier : b.tiers) {
    const auto floors = static_cast<std::size_t>(std::max(1.0, (tier.z1 - tier.z0) / s.floor_m));
    const auto bays = static_cast<std::size_t>(4.0 * (tier.half_u + tier.half_v) / layout.bay_m) + 4;
    quads += bays * floors * 5 + floors * 6 + 12;
  }
  return quads;
}

}  // namespace

TriangleMesh cityDetail(const std::vector<Building>& buildings, const CityDetailSettings& settings) {
  std::size_t quads = 0;
  for (const Building& b : buildings) quads += quadsAtMost(b, settings);
  TriangleMesh mesh;
  mesh.vertices.reserve(4 * quads);
  mesh.colours.reserve(4 * quads);
  mesh.triangles.reserve(2 * quads);
  DetailBuilder builder(mesh, settings);
  for (const Building& b : buildings) builder.building(b);
  return mesh;
}

}  // namespace redline
