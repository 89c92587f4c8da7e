#pragma once
// Draws one frame of the world from a read-only car snapshot; never steps the sim. One pipeline
// whose options the quality preset picks (quality_preset.h). Passes, each with what it reads and
// writes:
//   1. shadow (this file, passes/shadow_map.h): the casters → depth from the sun into a square
//      map ahead of the car;
//   2. opaque (this file): the shadow map → the scene target: the car (from the seat, its cockpit:
//      the wheel turned by the steering, the dials by the revs and the speed), then the static
//      chunks in the view frustum and not hidden behind the city's buildings (occlusion_culler.h), nearest
//      first (facade detail near, the coarse level far, back faces culled). Low: lit per vertex
//      into the window or an RGBA8 texture; medium and up: lit per fragment (GGX, Lambert, the
//      sky's ambient) into a linear HDR target, multisampled on high and ultra;
//   3. sky (passes/sky_pass.h, per-fragment only): the opaque depth → the sky where it is clear;
//   4. transparent (this file, ghost_car.cpp): the car's glass sorted back to front, the ghosts;
//   5. post: low: the edge blend below the skyline (skyline.h), by a shader or, on a software
//      rasteriser, on the CPU (software/cpu_smoothing_pass.h); per-fragment: MSAA resolve, tone
//      map (passes/hdr_targets.h), and on medium the edge blend after it;
//   6. upscale (passes/upscale_pass.h), below render scale 1 (render_scale.h): every pass above
//      drew into a target that fraction of the viewport's sides; it is stretched and sharpened
//      over the viewport;
//   7. UI: the HUD, drawn by the caller into the window afterwards (ui/), at the window's pixels.
// Each pass is timed by a GPU timer query (gl/gpu_timer.h) where the driver has them.
// Needs a current OpenGL 3.3 core context for its whole life.

#include <epoxy/gl.h>

#include <array>
#include <chrono>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "assets/car_mesh.h"
#include "assets/cockpit_mesh.h"
#include "render/camera.h"
#include "render/chunked_mesh.h"
#include "render/field_car.h"
#include "render/ghost_car.h"
#include "render/gl/colour_target.h"
#include "render/gl/gpu_timer.h"
#include "render/gl/program.h"
#include "render/occlusion_culler.h"
#include "render/passes/effects_emit.h"
#include "render/passes/effects_pass.h"
#include "render/passes/hdr_targets.h"
#include "render/passes/scenery_pass.h"
#include "render/passes/shadow_map.h"
#include "render/passes/upscale_pass.h"
#include "render/quality_preset.h"
#include "render/render_settings.h"
#include "render/skyline.h"
#include "render/software/cpu_smoothing_pass.h"
#include "sim/track/track.h"

namespace redline {

class Renderer {
 public:
  /// `body`: a body made in another tool (assets/car_model.h) drawn instead of the lofted one.
  Renderer(const Track& track, const CarSettings& car, const TriangleMesh* body = nullptr);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Replaces the car's meshes (the tuning panel's car dropdown).
  void setCar(const CarSettings& car, const TriangleMesh* body = nullptr);

  /// Draws into the default framebuffer, `width`×`height` pixels (or its part
  /// RenderSettings::viewport); `ghosts` translucent after
  /// the opaque scene and the glass (ghost_car.h); `others`, the race's other cars, opaque in
  /// their own paint with their shadows (field_car.h).
  FrameStats draw(const VehicleState& car, CameraMode mode, const RenderSettings& settings,
                  int width, int height, std::span<const GhostPose> ghosts = {},
                  std::span<const FieldCar> others = {});

  /// Triangles in the whole scene at full detail: static geometry plus one car.
  [[nodiscard]] std::size_t sceneTriangles() const;


  /// Whether the smoothing pass runs on the CPU where RenderSettings::cpu_smoothing asks for it:
  /// GL_RENDERER names a software rasteriser.
  [[nodiscard]] bool smoothsOnCpu() const { return cpu_smoothing_ != nullptr; }
  /// Whether GL_RENDERER names a software rasteriser (quality_preset.h): QualityPreset::Auto
  /// resolves to low there.
  [[nodiscard]] bool softwareRasteriser() const { return software_; }
  /// With `on`, each frame is timed by GPU timer queries and glGetError is drained after it
  /// (FrameStats::gpu_ms, gl_errors); off (the default), neither: only `redline render` reads
  /// them, and the game's frames should not pay for them.
  void setMeasuring(bool on);
  /// The GPU timer's newest complete frame, per pass (ms; gl/gpu_timer.h).
  [[nodiscard]] const GpuTimer& gpuTimer() const { return *timer_; }
  [[nodiscard]] GpuTimer& gpuTimer() { return *timer_; }
  /// The sim time the next draw() shows past the last one (s): the effects (passes/effects_emit.h)
  /// age and emit by it. Without it, draw() takes the wall clock's time since the last draw (at most
  /// 0.1 s), right for a game shown at real time; `redline render`, slower than that, says.
  void advanceEffects(double dt_s) { effects_dt_s_ = dt_s; }
  /// Forgets the smoke and the marks (a new session, a replay restarted).
  void clearEffects() { effects_.clear(); }
  [[nodiscard]] const EffectsState& effects() const { return effects_; }
  /// The paint (RGB 0..1) of the car draw() follows, from the next draw on; unset, the body's own
  /// red. Split screen paints each player's car its entrant's colour, as the others' views do.
  void setCarPaint(const std::array<float, 3>& rgb) { car_paint_ = rgb; }
  /// The start lights on the gantry over the grid: red lights lit, 0..5 (passes/scenery_pass.h).
  void setStartLights(int lit) { scenery_->setStartLights(lit); }

 private:
  struct Mesh {
    GLuint vao = 0, vbo = 0, ibo = 0;
    GLsizei count = 0;
  };
  /// `lamps`, if any: per vertex, the lamp it belongs to (the colour's alpha byte; car_body_mesh.h).
  Mesh upload(const TriangleMesh& mesh, const std::vector<CarLamp>* lamps = nullptr);
  void release(Mesh& mesh);
  void ensureTargets(int width, int height, const RenderSettings& settings);
  /// The uniforms of a scene program that no frame changes (the sun, the sky, the paint's
  /// colour, the texture units), set once after it is built.
  /// `per_fragment`: pbr_, else one of the per-vertex programs (each is sent only the uniforms
  /// it has).
  void setConstantUniforms(Program& p, bool per_fragment);
  /// Builds the per-fragment presets' programs and the surface-detail texture, once.
  void ensurePerFragment();
  /// Full: every chunk's full detail (`--naive`); ByDistance: detail near, coarse far; ShadowCasters:
  /// near chunks' casters only (Track::visual_casters), without the facade detail; Base: as
  /// ByDistance without the facade detail (the mirror).
  enum class SceneLevel { Full, ByDistance, ShadowCasters, Base };
  /// `occlusion`, if any, has drawn the view's occluders (prepareOcclusion).
  /// With `skyline`, every drawn chunk's part boxes go into it. With `shadowed`, the chunks outside it are drawn with unshadowed_program_ (its uniforms set).
  /// `parts`: how many runs the chunks are flushed to the rasteriser in (RenderSettings::submit_parts).
  FrameStats drawScene(const Frustum* cull, const OcclusionCuller* occlusion, Vec3f eye, SceneLevel level,
                       GLint model_location, const Frustum* shadowed = nullptr, Skyline* skyline = nullptr,
                       int parts = 1);
  /// Draws into `culler` the track's solids that can hide chunks from `eye`: in the frustum, within
  /// the distance where chunks are still drawn at their base level (the coarse level is not held
  /// to the solids' shapes), not round the eye, and seen from above their open bottoms.
  void prepareOcclusion(OcclusionCuller& culler, const Mat4& view_projection, const Frustum& frustum,
                        Vec3f eye) const;
  /// Another car of the field takes its own paint from u_paint, set by the caller.
  void drawCar(const VehicleState& car, CameraMode mode, GLint model_location, FrameStats& stats);
  /// The level of detail `car` is drawn at this frame (car_lights.h's carDetailLevel).
  [[nodiscard]] int carLevel(const VehicleState& car) const;
  /// Per-fragment lighting's material uniforms on the bound scene program (no-ops on low's).
  void setMaterial(float roughness, float f0);
  /// The inside view's steering wheel (turned by the steering) and the binnacle's two needles.
  void drawCockpitParts(const VehicleState& car, const Mat4& body, GLint model_location, FrameStats& stats);
  void drawGlass(const VehicleState& car, Vec3f eye, GLint model_location, FrameStats& stats);
  /// The mirror into its strip of the current framebuffer, with the scene program bound.
  void drawMirror(const VehicleState& car, int width, int height, bool occlusion, bool hdr, FrameStats& stats);
  /// The edge blend from `colour` into the bound framebuffer, below the skyline.
  void smoothByShader(GLuint colour, int width, int height, bool sky_clear, FrameStats& stats);
  // In ghost_car.cpp.
  void drawGhosts(std::span<const GhostPose> ghosts, const VehicleState& player, GLint model_location,
                  FrameStats& stats);

  CarSettings car_;
  /// Null where the rasteriser is not llvmpipe or the plan does not apply.
  CarMeshes car_meshes_;
  ChunkedMesh scene_;
  GLuint scene_vao_ = 0, scene_vbo_ = 0;
  std::array<Mesh, kCarLevels> body_, glass_, wheel_, caliper_;  ///< Per level of detail.
  Mesh dash_, steering_wheel_, needle_;
  QualityPreset car_quality_ = QualityPreset::Low;  ///< This frame's preset (the car's level).
  Vec3f car_eye_{};                 ///< This frame's eye (the car's level by distance).
  bool clear_coat_ = false;         ///< This frame's RenderSettings::car_clear_coat.
  CockpitLayout cockpit_;  ///< Where the wheel and the dials sit (assets/cockpit_mesh.h).
  std::vector<std::uint32_t> glass_order_;
  std::vector<std::pair<float, std::size_t>> glass_sort_;  ///< drawGlass's (distance², triangle), reused.
  Program lit_, lit_unshadowed_, shadow_, fxaa_;
  Program pbr_, sky_, tonemap_;  ///< Built on the first per-fragment frame (ensurePerFragment).
  Program* active_ = nullptr;  ///< The scene program bound in the pass being drawn.
  ShadowMap shadow_map_, shadow_map_far_;  ///< The near square; the far cascade round it.
  ColourTarget scene_target_;  ///< Low: the edge blend's input (RGBA8, linear, with depth).
  /// A viewport short of the whole target: the frame drawn here as if it were the window, then
  /// copied into its rectangle (RGBA8 with depth, the viewport's size).
  ColourTarget viewport_target_;
  int viewport_w_ = 0, viewport_h_ = 0;
  GLuint empty_vao_ = 0;
  GLuint detail_tex_ = 0;  ///< surface_detail.h's texture (per-fragment presets).
  HdrTargets hdr_;
  UpscalePass upscale_;  ///< The scene target to the window below render scale 1 (render_scale.h).
  bool software_ = false;
  /// Null unless GL_RENDERER names a software rasteriser.
  std::unique_ptr<CpuSmoothingPass> cpu_smoothing_;
  std::unique_ptr<GpuTimer> timer_;
  bool measuring_ = false;  ///< setMeasuring.
  Aabb car_box_;  ///< The car's meshes' bounds in its own frame, grown for the wheels.
  std::vector<Aabb> other_boxes_;  ///< This frame's other cars' world boxes, as `others` in draw().
  std::vector<const FieldCar*> visible_others_;  ///< This frame's other cars in the view.
  std::optional<std::array<float, 3>> car_paint_;  ///< setCarPaint's.
  std::vector<const Aabb*> visible_other_boxes_;  ///< Their boxes, in other_boxes_.
  Skyline skyline_;
  int target_w_ = 0, target_h_ = 0;
  bool one_sided_ = false;  ///< Track::visual_one_sided: the scene may cull back faces.
  struct Solid {
    std::array<Vec3f, 8> corners;  ///< Track::occluders: the footprint at the bottom, then the top.
    Aabb box;
  };
  std::vector<Solid> solids_;
  OcclusionCuller culler_, mirror_culler_{128, 32};
  EffectsState effects_;
  std::unique_ptr<EffectsPass> effects_pass_;  ///< Made on the first frame with effects.
  double effects_dt_s_ = -1;                   ///< advanceEffects's, for the next draw only.
  std::chrono::steady_clock::time_point last_draw_{};
  std::vector<const VehicleState*> effect_cars_;  ///< This frame's cars, the player's first.
  std::vector<ContactShadow> contact_shadows_;
  Vec3f sun_dir_{0, 0, 1};  ///< This frame's, towards the sun (time_of_day.h).
  Vec3f low_sky_{0.62f, 0.75f, 0.90f};  ///< This frame's low-preset sky clear (time_of_day.h).
  std::unique_ptr<SceneryPass> scenery_;  ///< The circuit's dressing (passes/scenery_pass.h).
};

}  // namespace redline
