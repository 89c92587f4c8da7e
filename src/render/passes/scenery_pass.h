#pragma once
// The circuit's dressing (assets/scenery/): barriers, fences, stands, the gantry and its start
// lights, distance boards, street lamps, painted lines (one static mesh, in grid cells culled to
// the view), and the trees and bushes, instanced: one glDrawElementsInstanced a kind.
//
// Reads: the scene program the renderer has bound and set up for the frame (view, sun, fog,
// shadow maps); the instanced programs take its uniforms' values each draw (copyUniforms), so
// that they always light as the scene does. Writes: the bound framebuffer's colour and depth.
// Needs a current OpenGL 3.3 core context for its whole life.

#include <epoxy/gl.h>

#include <cstddef>
#include <vector>

#include "assets/scenery/scenery_meshes.h"
#include "render/frustum.h"
#include "render/gl/program.h"
#include "render/render_settings.h"
#include "render/skyline.h"
#include "sim/track/track.h"

namespace redline {

class SceneryPass {
 public:
  explicit SceneryPass(const Track& track);
  ~SceneryPass();
  SceneryPass(const SceneryPass&) = delete;
  SceneryPass& operator=(const SceneryPass&) = delete;

  /// The red lights lit on the gantry, 0..5 (race control's lightsLit; 0 before and after).
  void setStartLights(int lit) { lights_lit_ = lit; }

  /// Shadow pass, the shadow program bound: the static dressing in the sun's box; the trees too
  /// where `props` (per-fragment presets: the cost of their shadows is not low's).
  void drawCasters(Program& shadow, const Frustum& sun_box, const RenderSettings& s, bool props, FrameStats& stats);
  /// Opaque pass, `scene` bound and set up for the frame; `props_from` is the program whose
  /// uniforms the instanced props take (low: the unshadowed one, the trees' shadows not drawn).
  /// With `skyline` (low's sky clear), every drawn cell's box and the props' goes into it, as
  /// the scene's chunks do: what stands above the skyline would be cleared to the sky.
  void drawOpaque(Program& scene, Program& props_from, bool per_fragment, const Frustum& view, Vec3f eye,
                  const RenderSettings& s, Skyline* skyline, FrameStats& stats);
  /// Transparent pass, blending on and depth writes off, `scene` bound: the catch fences' mesh.
  void drawTransparent(Program& scene, const Frustum& view, Vec3f eye, const RenderSettings& s, FrameStats& stats);

  [[nodiscard]] std::size_t trees() const { return trees_; }
  [[nodiscard]] std::size_t bushes() const { return bushes_; }

 private:
  struct Cell {
    Aabb box;
    GLint first = 0;
    GLsizei count = 0;
    std::vector<Aabb> parts;  ///< Boxes of its runs of triangles (for low's skyline).
  };
  struct Static {
    GLuint vao = 0, vbo = 0;
    std::vector<Cell> cells;
  };
  struct Prop {
    GLuint vao = 0, vbo = 0, ibo = 0, instances = 0;
    GLsizei indices = 0, count = 0;
    /// Every instance's five floats (base x, y, z, heading, scale), in the layout's shuffled
    /// order; each draw sends the GPU those in view (culled here: a software rasteriser would
    /// otherwise transform every tree of the lap each frame).
    std::vector<float> all;
    float radius_m = 0, low_m = 0, high_m = 0;  ///< The mesh's reach round z and its height span.
  };
  Static uploadStatic(const TriangleMesh& mesh, bool emissive);
  Prop uploadProp(const TriangleMesh& mesh, const std::vector<PropPlacement>& at);
  int drawCells(const Static& m, const Frustum& view, Vec3f eye, float max_distance_m, FrameStats& stats,
                Skyline* skyline = nullptr);
  /// The first `density` share of each kind, those in `view` within `max_distance_m` of `eye`,
  /// one glDrawElementsInstanced a kind.
  void drawProps(const Frustum& view, Vec3f eye, float max_distance_m, float density, FrameStats& stats,
                 Skyline* skyline = nullptr);
  std::vector<float> visible_;

  Static opaque_, fence_, lights_off_, lights_on_;
  int pod_triangles_ = 0;
  Prop tree_, bush_;
  Prop tree_low_, bush_low_;  ///< Low's meshes over the same placements.
  bool low_ = false;          ///< This draw is low's (per-vertex light): drawProps takes *_low_.
  std::size_t trees_ = 0, bushes_ = 0;
  int lights_lit_ = 0;
  Program lit_instanced_, pbr_instanced_, shadow_instanced_;  ///< Built on first use.
  std::vector<GLsizei> counts_;
  std::vector<GLint> firsts_;
};

/// Sets every active uniform of `to` that `from` also has to `from`'s current value (floats,
/// vectors, matrices, ints and samplers): an instanced variant of a program lit as it is.
void copyUniforms(const Program& from, const Program& to);

}  // namespace redline
