#pragma once
// The effects pass: what render/passes/effects_emit.h keeps (skid marks, tyre smoke) and, on high
// and ultra, a contact shadow under each car, drawn as blended quads over the opaque scene.
// Input: the opaque scene's depth (tested, never written) and the effects' state. Output: the scene
// target's colour. Two draws a frame at most per kind, from one stream buffer rebuilt each frame.
//   - marks and the contact shadow (drawGround): on the road, before the glass, pulled towards the
//     eye by a polygon offset so that they never fight the road's depth;
//   - smoke (drawSmoke): squares facing the camera, after the glass;
//   - sparks (drawSparks, effects_pass_sparks.cpp): streaks added to the light, after the smoke.
// Needs a current OpenGL 3.3 core context for its whole life.

#include <epoxy/gl.h>

#include <span>
#include <vector>

#include "render/frustum.h"
#include "render/gl/program.h"
#include "render/mat4.h"
#include "render/passes/effects_emit.h"

namespace redline {

/// Where to darken under a car (the contact shadow): its footprint's centre on the road and its
/// half length and width (m), its heading (rad, 0 = +y).
struct ContactShadow {
  Vec3f centre;
  float half_length_m = 0, half_width_m = 0;
  double heading_rad = 0;
};

/// The box round every live spark and its streak (m): the low preset's skyline must reach it.
Aabb sparksBox(const SparkPool& sparks, double streak_s);

class EffectsPass {
 public:
  EffectsPass();
  ~EffectsPass();
  EffectsPass(const EffectsPass&) = delete;
  EffectsPass& operator=(const EffectsPass&) = delete;

  /// The skid marks and the cars' contact shadows; `linear`: the target is linear HDR. Returns the
  /// draw calls made.
  int drawGround(const EffectsState& fx, std::span<const ContactShadow> shadows, const Mat4& view_projection,
                 bool linear);
  /// The smoke, facing the camera whose view matrix is `view`. Returns the draw calls made.
  int drawSmoke(const EffectsState& fx, const Mat4& view, const Mat4& view_projection, bool linear);
  /// The sparks (effects_sparks.h), streaks facing the eye at `eye`, added to the scene's light.
  /// Returns the draw calls made (one, or none with no spark alive).
  int drawSparks(const EffectsState& fx, Vec3f eye, const Mat4& view_projection, bool linear);

 private:
  struct Vertex {
    float x, y, z, u, v, r, g, b, a;
  };
  void quad(Vec3f centre, Vec3f half_u, Vec3f half_v, const float colour[4]);
  int flush(const Mat4& view_projection, int shape, bool linear);
  /// flush() blended over the scene (source alpha times `dst_factor` of what is there), tested
  /// against the scene's depth but not writing it: smoke (GL_ONE_MINUS_SRC_ALPHA), sparks (GL_ONE).
  int flushOverScene(const Mat4& view_projection, int shape, bool linear, GLenum dst_factor);

  Program program_;
  GLuint vao_ = 0, vbo_ = 0;
  std::vector<Vertex> vertices_;
};

}  // namespace redline
