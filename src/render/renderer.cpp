#include "render/renderer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string_view>

#include "render/car_lights.h"
#include "render/gl/debug_output.h"
#include "render/gl/scene_vertex_attributes.h"
#include "render/passes/shadow_map.h"
#include "render/passes/sky_pass.h"
#include "render/render_scale.h"
#include "render/renderer_materials.h"
#include "render/smooth_normals.h"
#include "render/surface_detail.h"
#include "render/time_of_day.h"
#include "assets/car_mesh.h"

namespace redline {

using namespace render_detail;  // renderer_materials.h: this file's own constants.

namespace {

// The low preset's sky, a clear in display colours.
constexpr Vec3f kSky{0.62f, 0.75f, 0.90f};
// The per-fragment presets' clear where the sky pass does not reach (the mirror's strip): about
// skyRadiance's blue above the horizon, linear.
constexpr Vec3f kSkyLinear{0.30f, 0.45f, 0.72f};
// Towards the sun: high in the south-west sky, so shadows fall short and to one side.
const Vec3f kSun = normalize(Vec3f{0.35f, -0.45f, 0.82f});
// 1/m: half the colour gone at ln 2 / 0.0005 ≈ 1.4 km. Per vertex, so kept light: the ground's
// big triangles would otherwise take the far vertices' haze into the near pixels.
constexpr float kFogDensity = 0.0005f;


float distanceToBox(Vec3f p, const Aabb& b) {
  const float dx = std::max({b.low.x - p.x, 0.0f, p.x - b.high.x});
  const float dy = std::max({b.low.y - p.y, 0.0f, p.y - b.high.y});
  const float dz = std::max({b.low.z - p.z, 0.0f, p.z - b.high.z});
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

// The blob under a car (RenderSettings::contact_shadow): over its wheels' footprint, a little past
// the tyres' outer edges and the axles, where the body still covers the road.
ContactShadow contactShadowOf(const VehicleState& car) {
  Vec3 mid;
  for (const WheelState& w : car.wheels) {
    const Vec3 c = contactPoint(w);
    mid = {mid.x + c.x / 4, mid.y + c.y / 4, mid.z + c.z / 4};
  }
  const auto gap = [&](std::size_t a, std::size_t b, std::size_t c, std::size_t d) {
    const Vec3 p = car.wheels[a].visual_centre, q = car.wheels[b].visual_centre;
    const Vec3 r = car.wheels[c].visual_centre, t = car.wheels[d].visual_centre;
    return 0.5 * std::hypot((p.x + q.x) - (r.x + t.x), (p.y + q.y) - (r.y + t.y));
  };
  ContactShadow s;
  s.centre = toF(mid);
  s.half_length_m = static_cast<float>(0.5 * gap(0, 1, 2, 3) + 0.8);   // FL+FR against RL+RR.
  s.half_width_m = static_cast<float>(0.5 * gap(0, 2, 1, 3) + 0.35);   // Lefts against rights.
  s.heading_rad = headingRad(car);
  return s;
}

// The world box round `local` placed by `pose`.
Aabb worldBox(const Aabb& local, const Mat4& pose) {
  Aabb out;
  for (int k = 0; k < 8; ++k) {
    out.add(transformPoint(pose, {(k & 1) ? local.high.x : local.low.x, (k & 2) ? local.high.y : local.low.y,
                                  (k & 4) ? local.high.z : local.low.z}));
  }
  return out;
}

// The whole box first (one test for a chunk far behind a block), then its parts one by one.
bool hiddenChunk(const OcclusionCuller& occlusion, const Chunk& c) {
  if (occlusion.hidden(c.box)) return true;
  return !c.parts.empty() &&
         std::all_of(c.parts.begin(), c.parts.end(), [&](const Aabb& part) { return occlusion.hidden(part); });
}

}  // namespace

Renderer::Renderer(const Track& track, const CarSettings& car, const TriangleMesh* body)
    : lit_(programRecipe(ProgramId::LitPerVertex)),
      lit_unshadowed_(programRecipe(ProgramId::LitPerVertexUnshadowed)),
      shadow_(programRecipe(ProgramId::Shadow)),
      fxaa_(programRecipe(ProgramId::FxaaBands)),
      one_sided_(track.visual_one_sided) {
  scene_ = buildChunkedMesh(track.visual, track.visual_detail, ChunkSettings{}, track.visual_casters,
                            track.visual_detail_far);
  glGenVertexArrays(1, &scene_vao_);
  glBindVertexArray(scene_vao_);
  glGenBuffers(1, &scene_vbo_);
  glBindBuffer(GL_ARRAY_BUFFER, scene_vbo_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(scene_.vertices.size() * sizeof(SceneVertex)),
               scene_.vertices.data(), GL_STATIC_DRAW);
  setSceneVertexAttributes();
  glBindVertexArray(0);

  if (glDebugOutputWanted() && !installGlDebugOutput()) {
    std::fprintf(stderr, "redline: GL debug output asked for, but the context has no KHR_debug\n");
  }
  const char* gl_renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  software_ = gl_renderer != nullptr && redline::softwareRasteriser(gl_renderer);
  // The CPU's smoothing pass only pays where the rasteriser is the CPU (render/software/).
  if (software_) cpu_smoothing_ = std::make_unique<CpuSmoothingPass>();
  timer_ = std::make_unique<GpuTimer>();
  setConstantUniforms(lit_, false);
  setConstantUniforms(lit_unshadowed_, false);
  glGenVertexArrays(1, &empty_vao_);
  scenery_ = std::make_unique<SceneryPass>(track);
  setCar(car, body);
  for (const Occluder& o : track.occluders) {
    Solid solid;
    for (std::size_t k = 0; k < 8; ++k) {
      const Vec3& f = o.footprint[k % 4];
      solid.corners[k] = {static_cast<float>(f.x), static_cast<float>(f.y),
                          static_cast<float>(k < 4 ? o.bottom_m : o.top_m)};
      solid.box.add(solid.corners[k]);
    }
    solids_.push_back(solid);
  }
}

void Renderer::setMeasuring(bool on) {
  measuring_ = on;
  timer_->setActive(on);
}

void Renderer::setConstantUniforms(Program& p, bool per_fragment) {
  p.use();
  glUniform3f(p.uniform("u_sun"), kSun.x, kSun.y, kSun.z);
  glUniform3f(p.uniform("u_sun_colour"), 1, 1, 1);  // Noon's; draw() sets the time of day's.
  // The glass's reflected sky per vertex; pbr.frag has its own (sky_common.glsl).
  if (!per_fragment) glUniform3f(p.uniform("u_sky"), kSky.x, kSky.y, kSky.z);
  // Another car of the field: its own paint where the body has the car mesh's (u_paint.a 1);
  // draw() sets u_paint for each such car and puts it back to none after.
  glUniform3f(p.uniform("u_paint_from"), kCarPaint[0], kCarPaint[1], kCarPaint[2]);
  glUniform4f(p.uniform("u_paint"), 0, 0, 0, 0);
  glUniform3f(p.uniform("u_lights"), 0, 0, 0);  // Only the car's lamps: drawCar sets them.
  if (per_fragment) glUniform1f(p.uniform("u_clearcoat"), 0);
  // Texture units: the near shadow map on 0, the surface detail on 1 (the far cascade's, 2 or
  // 0, is set each frame).
  if (&p != &lit_unshadowed_) glUniform1i(p.uniform("u_shadow"), 0);
  if (per_fragment) glUniform1i(p.uniform("u_detail"), 1);
  glUseProgram(0);
}

void Renderer::ensurePerFragment() {
  if (pbr_.id() != 0) return;
  // Built on the first per-fragment frame, not at start-up: the low preset never uses them, and
  // the preset can change while the game runs.
  pbr_ = Program(programRecipe(ProgramId::Pbr));
  sky_ = Program(programRecipe(ProgramId::Sky));
  tonemap_ = Program(programRecipe(ProgramId::Tonemap));
  setConstantUniforms(pbr_, true);
  // Anisotropic filtering only on a GPU: llvmpipe's is a loop of taps per pixel in its generic
  // sampler code, and made a high frame at 960×540 take over a minute here.
  detail_tex_ = makeSurfaceDetailTexture(512, software_ ? 1.0f : 16.0f);
}

Renderer::~Renderer() {
  for (std::size_t l = 0; l < kCarLevels; ++l) {
    release(body_[l]);
    release(glass_[l]);
    release(wheel_[l]);
    release(caliper_[l]);
  }
  release(dash_);
  release(steering_wheel_);
  release(needle_);
  if (detail_tex_ != 0) glDeleteTextures(1, &detail_tex_);
  glDeleteVertexArrays(1, &scene_vao_);
  glDeleteBuffers(1, &scene_vbo_);
  glDeleteVertexArrays(1, &empty_vao_);
}

void Renderer::setCar(const CarSettings& car, const TriangleMesh* body) {
  car_ = car;
  car_meshes_ = buildCarMeshes(car);
  if (body != nullptr) {
    // A body made in another tool replaces the lofted one and its glass at every level.
    for (CarLevel& l : car_meshes_.levels) {
      l.body = *body;
      l.lamps.assign(body->vertices.size(), CarLamp::None);
      l.glass = {};
    }
  }
  for (std::size_t l = 0; l < kCarLevels; ++l) {
    release(body_[l]);
    release(glass_[l]);
    release(wheel_[l]);
    release(caliper_[l]);
  }
  release(dash_);
  release(steering_wheel_);
  release(needle_);
  // What the car can cover on the screen, in its own frame: its meshes' bounds, grown to take in
  // the wheels (placed and spun from the snapshot, not in the meshes).
  car_box_ = Aabb{};
  for (const TriangleMesh* m : {&car_meshes_.levels[0].body, &car_meshes_.dash, &car_meshes_.levels[0].glass}) {
    for (const Vec3& v : m->vertices) car_box_.add(toF(v));
  }
  car_box_.low = car_box_.low - Vec3f{0.6f, 0.6f, 0.6f};
  car_box_.high = car_box_.high + Vec3f{0.6f, 0.6f, 0.6f};
  for (std::size_t l = 0; l < kCarLevels; ++l) {
    const CarLevel& level = car_meshes_.levels[l];
    body_[l] = upload(level.body, &level.lamps);
    glass_[l] = upload(level.glass);
    wheel_[l] = upload(level.wheel);
    caliper_[l] = upload(level.caliper);
  }
  dash_ = upload(car_meshes_.dash);
  steering_wheel_ = upload(car_meshes_.steering_wheel);
  needle_ = upload(car_meshes_.needle);
  cockpit_ = cockpitLayout(car);
}

Renderer::Mesh Renderer::upload(const TriangleMesh& mesh, const std::vector<CarLamp>* lamps) {
  std::vector<SceneVertex> indexed;
  indexed.reserve(mesh.vertices.size());
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const auto& c = mesh.colours[i];
    const Vec3f p = toF(mesh.vertices[i]);
    // A lamp's vertices carry it in the alpha byte (pbr.vert's v_material); 255 is none.
    const CarLamp lamp = lamps != nullptr && i < lamps->size() ? (*lamps)[i] : CarLamp::None;
    const std::uint8_t tag =
        lamp == CarLamp::None ? std::uint8_t{255} : static_cast<std::uint8_t>(kLightTagBase + static_cast<std::uint8_t>(lamp));
    indexed.push_back({p.x, p.y, p.z, toUnorm8(c[0]), toUnorm8(c[1]), toUnorm8(c[2]), tag, 0, 0, 0, 0});
  }
  std::vector<std::uint32_t> flat_indices;
  for (const auto& t : mesh.triangles) flat_indices.insert(flat_indices.end(), t.begin(), t.end());
  // Smooth across the body's facets, hard at its creases (smooth_normals.h): triangle t is the
  // mesh's own triangle t.
  const std::vector<Vec3f> normals = creaseNormals(mesh);
  std::vector<std::uint32_t> tris(mesh.triangles.size());
  for (std::uint32_t t = 0; t < tris.size(); ++t) tris[t] = t;
  std::vector<SceneVertex> vertices;
  vertices.reserve(flat_indices.size());
  appendSmooth(indexed, flat_indices, tris, normals, vertices);
  // Triangle t is vertices 3t..3t+2; the index list is there to be reordered (the glass).
  std::vector<std::uint32_t> indices(vertices.size());
  for (std::uint32_t i = 0; i < indices.size(); ++i) indices[i] = i;
  Mesh m;
  glGenVertexArrays(1, &m.vao);
  glBindVertexArray(m.vao);
  glGenBuffers(1, &m.vbo);
  glBindBuffer(GL_ARRAY_BUFFER, m.vbo);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(SceneVertex)),
               vertices.data(), GL_STATIC_DRAW);
  glGenBuffers(1, &m.ibo);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, m.ibo);
  // Dynamic: the glass's order is rewritten every frame, back to front.
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(indices.size() * sizeof(std::uint32_t)),
               indices.data(), GL_DYNAMIC_DRAW);
  setSceneVertexAttributes();
  glBindVertexArray(0);
  m.count = static_cast<GLsizei>(indices.size());
  return m;
}

void Renderer::release(Mesh& m) {
  if (m.vao == 0) return;
  glDeleteVertexArrays(1, &m.vao);
  glDeleteBuffers(1, &m.vbo);
  glDeleteBuffers(1, &m.ibo);
  m = Mesh{};
}

std::size_t Renderer::sceneTriangles() const {
  const CarLevel& l = car_meshes_.levels[0];
  return scene_.triangles + l.body.triangleCount() + l.glass.triangleCount() +
         4 * (l.wheel.triangleCount() + l.caliper.triangleCount());
}

void Renderer::ensureTargets(int width, int height, const RenderSettings& s) {
  // Low's car cascade shares the near map's texture, side by side (an atlas twice as wide): one
  // sampler and one tap, the square picked by the tap's coordinates (lit_per_vertex.frag).
  const bool car_atlas = s.lighting == Lighting::PerVertex && s.car_shadow_half_size_m > 0;
  shadow_map_.ensure(car_atlas ? 2 * s.shadow_map_px : s.shadow_map_px, s.shadow_map_px);
  // The scene's texture, for the smoothing shader to read; the CPU's pass reads the window.
  const bool shader_smooths =
      s.lighting == Lighting::PerVertex && s.antialias && !(s.cpu_smoothing && cpu_smoothing_ != nullptr);
  if (shader_smooths && (target_w_ != width || target_h_ != height)) {
    scene_target_.make(width, height, GL_RGBA8, GL_LINEAR, true);
    target_w_ = width, target_h_ = height;
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

void Renderer::prepareOcclusion(OcclusionCuller& culler, const Mat4& view_projection, const Frustum& frustum,
                                Vec3f eye) const {
  culler.begin(view_projection);
  const auto range = static_cast<float>(ChunkSettings{}.lod_distance_m);
  for (const Solid& s : solids_) {
    // From below its bottom a shell is open (its boxes have no floor): it hides nothing.
    if (eye.z <= s.box.low.z) continue;
    const float d = distanceToBox(eye, s.box);
    if (d <= 0.0f || d > range || !frustum.intersects(s.box)) continue;
    // Its farthest corner too: beyond the range a chunk may be drawn coarse, and the coarse level
    // is a simplified mesh, not held to the box.
    float far = 0;
    for (const Vec3f& c : s.corners) far = std::max(far, dot(c - eye, c - eye));
    if (far > range * range) continue;
    culler.addBox(s.corners);
  }
}

FrameStats Renderer::drawScene(const Frustum* cull, const OcclusionCuller* occlusion, Vec3f eye, SceneLevel level,
                               GLint model_location, const Frustum* shadowed, Skyline* skyline, int parts) {
  const bool lod = level != SceneLevel::Full;
  // The visible chunks in a few multi-draw calls (one a run, below, and one more where `shadowed`
  // splits them), not one call a chunk: on a software rasteriser the per-call cost matters as
  // much as the triangles. Nearest first, so that what stands behind fails the depth test before
  // it is shaded (llvmpipe tests depth ahead of the fragment shader).
  static thread_local std::vector<GLsizei> counts;
  static thread_local std::vector<GLint> firsts;
  static thread_local std::vector<std::pair<float, const Chunk*>> visible;
  counts.clear();
  firsts.clear();
  visible.clear();
  int hidden = 0;
  for (const Chunk& c : scene_.chunks) {
    if (cull != nullptr && !cull->intersects(c.box)) continue;
    if (occlusion != nullptr && hiddenChunk(*occlusion, c)) {
      ++hidden;
      continue;
    }
    visible.emplace_back(distanceToBox(eye, c.box), &c);
  }
  if (lod) std::sort(visible.begin(), visible.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  // Those within reach of the shadow map first (they are the nearest, mostly), then the rest
  // with the program without the tap; each part still nearest first.
  const auto far_part = shadowed == nullptr
                            ? visible.end()
                            : std::stable_partition(visible.begin(), visible.end(),
                                                    [&](const auto& v) { return shadowed->intersects(v.second->box); });
  std::size_t first_unshadowed = SIZE_MAX;
  FrameStats stats;
  stats.chunks_hidden = hidden;
  const ChunkSettings defaults;
  for (auto v = visible.begin(); v != visible.end(); ++v) {
    if (v == far_part) first_unshadowed = counts.size();
    const auto& [box_distance, chunk] = *v;
    const Chunk& c = *chunk;
    const float distance = lod ? box_distance : 0.0f;
    const bool coarse = distance > static_cast<float>(defaults.lod_distance_m);
    const bool with_detail = level == SceneLevel::Full || level == SceneLevel::ByDistance;
    const bool detail = with_detail && distance <= static_cast<float>(defaults.near_detail_m);
    const bool far_detail = with_detail && !detail && distance <= static_cast<float>(defaults.detail_distance_m);
    std::uint32_t first = c.first, count = c.base_count;
    if (coarse) {
      first = c.lod_first, count = c.lod_count;
    } else if (level == SceneLevel::ShadowCasters) {
      count = c.caster_count;
    } else if (detail) {
      count = c.count;
    } else if (far_detail) {
      first = c.mid_first, count = c.mid_count;
    }
    if (count == 0) continue;
    if (skyline != nullptr) {
      for (const Aabb& part : c.parts) skyline->addBox(part);
    }
    counts.push_back(static_cast<GLsizei>(count));
    firsts.push_back(static_cast<GLint>(first));
    stats.triangles_drawn += count / 3;
  }
  const Mat4 identity;
  glUniformMatrix4fv(model_location, 1, GL_FALSE, identity.m.data());
  glBindVertexArray(scene_vao_);
  // A procedural track's every triangle faces the side it is seen from (up, or the road), so
  // back faces can go before they are rasterised: the far walls of buildings, window frames'
  // hidden sides. On llvmpipe this is about a sixth of the frame at 1280×720. Not for --naive,
  // nor for an imported mesh, whose winding nobody promised.
  const bool cull_back_faces = lod && one_sided_;
  if (cull_back_faces) glEnable(GL_CULL_FACE);
  // The chunks in `parts` runs of about equal triangles, each handed to the rasteriser (glFlush)
  // as soon as it is set up: llvmpipe shades nothing of a batch until it is flushed, so with one
  // flush at the end its threads would wait for the whole scene's vertices and binning, and this
  // thread then for them. A run also ends where the unshadowed chunks begin.
  const std::size_t split = std::min(first_unshadowed, counts.size());
  std::size_t total = 0;
  for (const GLsizei n : counts) total += static_cast<std::size_t>(n);
  const auto runs = static_cast<std::size_t>(std::max(parts, 1));
  std::size_t from = 0, done = 0, run = 1;
  for (std::size_t i = 0; i < counts.size(); ++i) {
    done += static_cast<std::size_t>(counts[i]);
    const bool last = i + 1 == counts.size();
    const bool run_ends = !last && done * runs >= total * run;
    if (!last && !run_ends && i + 1 != split) continue;
    if (from == split) {
      lit_unshadowed_.use();
      glUniformMatrix4fv(lit_unshadowed_.uniform("u_model"), 1, GL_FALSE, identity.m.data());
    }
    glMultiDrawArrays(GL_TRIANGLES, firsts.data() + from, counts.data() + from, static_cast<GLsizei>(i + 1 - from));
    ++stats.draw_calls;
    if (run_ends) {
      glFlush();
      ++run;
    }
    from = i + 1;
  }
  if (split < counts.size()) lit_.use();
  if (cull_back_faces) glDisable(GL_CULL_FACE);
  return stats;
}

void Renderer::drawMirror(const VehicleState& car, int width, int height, bool occlusion, bool hdr, FrameStats& stats) {
  // A strip a third of the screen wide at the top centre, 4:1, a little below the edge.
  const int w = std::max(16, width * 3 / 10), h = std::max(4, w / 4);
  const int x = (width - w) / 2, y = height - h - height / 40;
  glEnable(GL_SCISSOR_TEST);
  constexpr int kFramePx = 3;  // A dark surround, as the mirror's housing.
  skyline_.addRect(x - kFramePx, y - kFramePx, x + w + kFramePx, y + h + kFramePx);
  glScissor(x - kFramePx, y - kFramePx, w + 2 * kFramePx, h + 2 * kFramePx);
  glClearColor(0.08f, 0.08f, 0.09f, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glScissor(x, y, w, h);
  glViewport(x, y, w, h);
  const Vec3f sky = hdr ? kSkyLinear : low_sky_;
  glClearColor(sky.x, sky.y, sky.z, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  const CameraView m = mirrorView(car, car_, static_cast<float>(w) / static_cast<float>(h));
  const Mat4 vp = m.projection * m.view;
  Program& p = *active_;
  glUniformMatrix4fv(p.uniform("u_view_projection"), 1, GL_FALSE, vp.m.data());
  glUniform3f(p.uniform("u_eye"), m.eye.x, m.eye.y, m.eye.z);
  glUniform1f(p.uniform("u_alpha"), 1.0f);
  glFrontFace(GL_CW);  // Mirrored left to right: what faces the eye now winds clockwise.
  const Frustum view(vp);
  if (occlusion) prepareOcclusion(mirror_culler_, vp, view, m.eye);
  const FrameStats sc =
      drawScene(&view, occlusion ? &mirror_culler_ : nullptr, m.eye, SceneLevel::Base, p.uniform("u_model"));
  glFrontFace(GL_CCW);
  stats.triangles_drawn += sc.triangles_drawn;
  stats.draw_calls += sc.draw_calls;
  glDisable(GL_SCISSOR_TEST);
  glViewport(0, 0, width, height);
}

FrameStats Renderer::draw(const VehicleState& car, CameraMode mode, const RenderSettings& s, int target_width,
                          int target_height, std::span<const GhostPose> ghosts, std::span<const FieldCar> others) {
  // A viewport short of the whole target (split screen): every pass below runs as for a window
  // the viewport's size, into viewport_target_ where they would write the window, and the
  // result is copied into the viewport's rectangle at the end.
  // A render scale below 1 (render_scale.h) draws the same way into viewport_target_ at the
  // scaled size, and the upscale pass (passes/upscale_pass.h) stretches it over the rectangle.
  const ViewportPx port = s.viewport.w > 0 && s.viewport.h > 0 ? s.viewport : ViewportPx{0, 0, target_width, target_height};
  const bool part = port.x != 0 || port.y != 0 || port.w != target_width || port.h != target_height;
  const int width = scaledSidePx(port.w, s.render_scale), height = scaledSidePx(port.h, s.render_scale);
  const bool scaled = width != port.w || height != port.h;
  if ((part || scaled) && (viewport_w_ != width || viewport_h_ != height)) {
    // Linear: the upscale's taps fall between the target's texels (a same-size blit reads none).
    viewport_target_.make(width, height, GL_RGBA8, GL_LINEAR, true);
    viewport_w_ = width, viewport_h_ = height;
  }
  const GLuint window = part || scaled ? viewport_target_.framebuffer() : 0;
  const bool hdr = s.lighting == Lighting::PerFragment;
  // The software rasteriser's own work (render/software/): only for the low preset there.
  const bool software_low = software_ && !hdr;
  timer_->beginFrame();
  // The time of day (time_of_day.h): the sun, and on low the sky's clear and the sunlight's colour.
  sun_dir_ = sunDirection(s.time_of_day);
  low_sky_ = lowSkyColour(s.time_of_day);
  // The car cascade reaches the end of the roof's shadow: the body's half length (2.2 m) and its
  // 1.3 m roof's shadow thrown 1/tan(elevation) per metre of height, within the near map.
  const float car_shadow_half_m = std::min(
      s.shadow_half_size_m,
      std::max(s.car_shadow_half_size_m, 2.2f + 1.3f * std::sqrt(1 - sun_dir_.z * sun_dir_.z) / std::max(sun_dir_.z, 0.05f)));
  // The effects age and emit by the sim time this frame shows past the last (advanceEffects), or
  // else the wall clock's, and are fed the cars as they are drawn: the player's first.
  {
    const auto now = std::chrono::steady_clock::now();
    double fx_dt = effects_dt_s_;
    if (fx_dt < 0) {
      fx_dt = last_draw_ == std::chrono::steady_clock::time_point{}
                  ? 0.0
                  : std::min(0.1, std::chrono::duration<double>(now - last_draw_).count());
    }
    last_draw_ = now;
    effects_dt_s_ = -1;
    if (s.effects) {
      effect_cars_.assign(1, &car);
      for (const FieldCar& o : others) effect_cars_.push_back(&o.state);
      effects_.step(fx_dt, effect_cars_);
    } else if (effects_.marks().size() > 0 || effects_.smoke().alive() > 0) {
      effects_.clear();
    }
  }
  if (hdr) ensurePerFragment();
  ensureTargets(width, height, s);
  // Per-fragment: MSAA where asked (high, ultra), else the edge blend after the tone map (medium).
  const bool msaa = hdr && s.antialias && s.msaa_samples > 0;
  const bool hdr_blend = hdr && s.antialias && !msaa;
  if (hdr) hdr_.ensure(width, height, msaa ? s.msaa_samples : 0, hdr_blend);
  // The viewport's own aspect: the scaled sides are rounded each to a whole pixel.
  const float aspect = static_cast<float>(port.w) / static_cast<float>(std::max(port.h, 1));
  CameraView cam = cameraView(mode, car, car_, aspect);
  if (s.view_distance_m > 0) {
    const double b = headingRad(car) + std::numbers::pi + s.view_bearing_deg * std::numbers::pi / 180;
    const Vec3f target = toF(car.position);
    cam.eye = target + Vec3f{static_cast<float>(std::sin(b)), static_cast<float>(std::cos(b)), 0.25f} * s.view_distance_m;
    cam.forward = normalize(target - cam.eye);
    cam.view = lookAt(cam.eye, target, {0, 0, 1});
    cam.projection = perspective(0.6f, aspect, 0.1f, 2500.0f);
  }
  car_eye_ = cam.eye;
  car_quality_ = s.quality;
  clear_coat_ = hdr && s.car_clear_coat;
  const Mat4 view_projection = cam.projection * cam.view;
  const Frustum frustum(view_projection);
  FrameStats stats;
  // The other cars' world boxes, once a frame for the shadow cascades, the view and the skyline.
  other_boxes_.clear();
  for (const FieldCar& o : others) {
    other_boxes_.push_back(worldBox(car_box_, rigid(o.state.orientation, toF(o.state.position))));
  }

  // Shadow pass. Input: the casters. Output: the shadow map (passes/shadow_map.h), and on the
  // presets with two cascades the far map, four times as wide round it.
  const SunView sun = sunView(sun_dir_, toF(car.position), headingRad(car), s.shadow_half_size_m, s.shadow_map_px);
  const Mat4& sun_vp = sun.view_projection;
  const bool far_cascade = hdr && s.shadow_cascades > 1;
  const SunView sun_far =
      sunView(sun_dir_, toF(car.position), headingRad(car), 4.0f * s.shadow_half_size_m, s.shadow_map_px);
  if (far_cascade) shadow_map_far_.ensure(s.shadow_map_px);
  // Low's car cascade (RenderSettings::car_shadow_half_size_m): drawn last, so cascade 2.
  const bool car_cascade = !hdr && s.car_shadow_half_size_m > 0;
  const SunView sun_car = sunView(sun_dir_, toF(car.position), headingRad(car), car_shadow_half_m, s.shadow_map_px, 0.0f);
  // The car's square in texels: its side in the window's pixels at render scale 1
  // (RenderSettings::car_shadow_half_size_m), scaled with the scene's pixels below it: a texel
  // finer than the pixel it lands on is drawn and read for nothing. Its corner of the atlas's
  // right half (lit_per_vertex.frag's u_car_extent).
  const int car_square_px = std::clamp(scaledSidePx(s.shadow_map_px, s.render_scale), 1, s.shadow_map_px);
  // No scene program in the shadow pass: drawCar's material uniforms are not the shadow program's.
  active_ = nullptr;
  if (s.shadows) {
    timer_->begin(GpuPass::Shadow);
    const std::size_t triangles_before_shadow = stats.triangles_drawn;
    for (int cascade = 0; cascade < 3; ++cascade) {
      if ((cascade == 1 && !far_cascade) || (cascade == 2 && !car_cascade)) continue;
      const SunView& view = cascade == 0 ? sun : cascade == 1 ? sun_far : sun_car;
      // The car's square is the right half of the near map's texture, cleared with it.
      glBindFramebuffer(GL_FRAMEBUFFER, (cascade == 1 ? shadow_map_far_ : shadow_map_).framebuffer());
      const int side = cascade == 2 ? car_square_px : s.shadow_map_px;
      glViewport(cascade == 2 ? s.shadow_map_px : 0, 0, side, side);
      if (cascade != 2) glClear(GL_DEPTH_BUFFER_BIT);
      glEnable(GL_DEPTH_TEST);
      glEnable(GL_POLYGON_OFFSET_FILL);
      glPolygonOffset(2.0f, 4.0f);
      shadow_.use();
      const GLint model = shadow_.uniform("u_model");
      glUniformMatrix4fv(shadow_.uniform("u_view_projection"), 1, GL_FALSE, view.view_projection.m.data());
      const Frustum sun_box(view.view_projection);
      // Casters only: without the road and the ground, which would fill the whole map to cast on
      // nothing, and without the facade detail (a window frame 15 cm proud of its wall casts no
      // shadow worth its triangles).
      const FrameStats sh = drawScene(s.naive ? nullptr : &sun_box, nullptr, cam.eye,
                                      s.naive ? SceneLevel::Full : SceneLevel::ShadowCasters, model);
      stats.triangles_drawn += sh.triangles_drawn;
      stats.draw_calls += sh.draw_calls;
      scenery_->drawCasters(shadow_, sun_box, s, hdr, stats);
      drawCar(car, mode == CameraMode::Bumper ? CameraMode::Chase : mode, model, stats);
      for (std::size_t i = 0; i < others.size(); ++i) {
        if (sun_box.intersects(other_boxes_[i])) drawCar(others[i].state, CameraMode::Chase, model, stats);
      }
      glDisable(GL_POLYGON_OFFSET_FILL);
    }
    stats.triangles_shadow = stats.triangles_drawn - triangles_before_shadow;
    timer_->end();
  }

  // Opaque pass. Input: the shadow map. Output: the scene target's colour and depth.
  // Low, smoothed on the CPU: the window itself (the pass then rewrites only what it changes
  // there); smoothed by the shader: a texture for the pass to read. Per-fragment: the HDR target.
  const bool cpu_smooth = !hdr && s.antialias && s.cpu_smoothing && cpu_smoothing_ != nullptr;
  const GLuint scene_target = hdr ? hdr_.sceneFramebuffer() : s.antialias && !cpu_smooth ? scene_target_.framebuffer() : window;
  timer_->begin(GpuPass::Opaque);
  glBindFramebuffer(GL_FRAMEBUFFER, scene_target);
  glViewport(0, 0, width, height);
  const Vec3f clear = hdr ? kSkyLinear : low_sky_;
  glClearColor(clear.x, clear.y, clear.z, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  // With the car's square beside it, the near map is the texture's left half.
  const Mat4 light = car_cascade ? scaling({0.5f, 1.0f, 1.0f}) * sun.to_map : sun.to_map;
  const std::array<Program*, 2> programs = hdr ? std::array<Program*, 2>{&pbr_, nullptr}
                                               : std::array<Program*, 2>{&lit_unshadowed_, &lit_};
  for (Program* p : programs) {
    if (p == nullptr) continue;
    p->use();
    glUniformMatrix4fv(p->uniform("u_view_projection"), 1, GL_FALSE, view_projection.m.data());
    glUniformMatrix4fv(p->uniform("u_light"), 1, GL_FALSE, light.m.data());
    glUniform3f(p->uniform("u_eye"), cam.eye.x, cam.eye.y, cam.eye.z);
    glUniform1f(p->uniform("u_fog_density"), s.fog ? kFogDensity : 0.0f);
    glUniform1f(p->uniform("u_alpha"), 1.0f);
    glUniform3f(p->uniform("u_sun"), sun_dir_.x, sun_dir_.y, sun_dir_.z);
    if (!hdr) {
      glUniform3f(p->uniform("u_sky"), low_sky_.x, low_sky_.y, low_sky_.z);
      const Vec3f sun_colour = lowSunColour(s.time_of_day);
      glUniform3f(p->uniform("u_sun_colour"), sun_colour.x, sun_colour.y, sun_colour.z);
    }
  }
  if (!hdr) {
    // Low's car cascade, the atlas's right half (the lit program only; the unshadowed one has no taps).
    lit_.use();
    glUniformMatrix4fv(lit_.uniform("u_light_car"), 1, GL_FALSE, sun_car.to_map.m.data());
    glUniform1f(lit_.uniform("u_car_cascade"), car_cascade ? 1.0f : 0.0f);
    glUniform1f(lit_.uniform("u_car_extent"),
                static_cast<float>(car_square_px) / static_cast<float>(std::max(s.shadow_map_px, 1)));
  }
  if (hdr) {
    // Only pbr.frag filters its shadow taps, has a far cascade and the surface detail: the
    // per-vertex programs have none of these uniforms.
    Program& p = pbr_;  // Bound: the loop above ends with it.
    glUniform1i(p.uniform("u_shadow_taps"), s.shadow_taps);
    glUniform1f(p.uniform("u_shadow_texel"), 1.0f / static_cast<float>(s.shadow_map_px));
    glUniformMatrix4fv(p.uniform("u_light_far"), 1, GL_FALSE, sun_far.to_map.m.data());
    glUniform1i(p.uniform("u_cascades"), far_cascade ? 2 : 1);
    // Without the far cascade its sampler shares the near map's unit (never read then).
    glUniform1i(p.uniform("u_shadow_far"), far_cascade ? 2 : 0);
    glUniform1f(p.uniform("u_detail_on"), s.surface_detail ? 1.0f : 0.0f);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, detail_tex_);
  }
  active_ = hdr ? &pbr_ : &lit_;
  setMaterial(kSceneMaterial.roughness, kSceneMaterial.f0);
  const GLint model = active_->uniform("u_model");
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, shadow_map_.texture());
  shadow_map_.setFiltering(hdr);
  if (far_cascade) {
    glActiveTexture(GL_TEXTURE2);
    glBindTexture(GL_TEXTURE_2D, shadow_map_far_.texture());
    shadow_map_far_.setFiltering(true);
    glActiveTexture(GL_TEXTURE0);
  }
  if (!s.shadows) {
    // No shadow pass: maps cleared to the far plane light everything.
    if (far_cascade) {
      glBindFramebuffer(GL_FRAMEBUFFER, shadow_map_far_.framebuffer());
      glClear(GL_DEPTH_BUFFER_BIT);
    }
    glBindFramebuffer(GL_FRAMEBUFFER, shadow_map_.framebuffer());
    glClear(GL_DEPTH_BUFFER_BIT);
    glBindFramebuffer(GL_FRAMEBUFFER, scene_target);
  }

  // The car first: in the chase and inside views it is the nearest thing and hides the most.
  // On a software rasteriser it is handed on at once (as the scene's runs are, below), to be
  // shaded while the culling runs.
  const GLint paint = active_ != nullptr ? active_->uniform("u_paint") : -1;
  if (car_paint_) glUniform4f(paint, (*car_paint_)[0], (*car_paint_)[1], (*car_paint_)[2], 1);
  drawCar(car, mode, model, stats);
  // The other cars of the field in view, each in its own paint.
  visible_others_.clear();
  visible_other_boxes_.clear();
  for (std::size_t i = 0; i < others.size(); ++i) {
    const FieldCar& o = others[i];
    if (!frustum.intersects(other_boxes_[i])) continue;
    visible_others_.push_back(&o);
    visible_other_boxes_.push_back(&other_boxes_[i]);
    glUniform4f(paint, o.paint[0], o.paint[1], o.paint[2], 1);
    drawCar(o.state, CameraMode::Chase, model, stats);
  }
  glUniform4f(paint, 0, 0, 0, 0);
  // From here to the smoothing pass this thread sets up the scene while the rasteriser shades
  // what it has been handed (the car's draw above waited for the shadow map). Only on a software
  // rasteriser's low preset: a GPU driver batches and submits on its own, and a flush there only
  // costs a submission. Not for --naive: with its 1.6 million triangles this thread's setup is
  // the bottleneck, and the rasteriser's threads working beside it only take its cores (10.9 fps
  // in one run, 8.3 in eight).
  const int parts = s.naive || !software_low ? 1 : s.submit_parts;
  if (parts > 1) glFlush();
  const bool occlusion = s.occlusion && !s.naive && !solids_.empty();
  if (occlusion) prepareOcclusion(culler_, view_projection, frustum, cam.eye);
  // Low: the chunks the shadow map cannot reach (those outside the sun's box: its sides; its
  // depth, ±300 m along the sun, reaches past everything) with the program without the tap.
  const Frustum shadowed(sun_vp);
  const bool split = !hdr && s.shadows && !s.naive;
  // Low: the smoothing pass below the skyline only, the flat sky above a clear: everything drawn
  // goes into it. Per-fragment lighting's sky is a gradient, not a clear: the blend runs everywhere.
  const bool sky_clear = !hdr && s.antialias && s.sky_clear;
  skyline_.begin(view_projection, width, height);
  if (sky_clear) {
    skyline_.addBox(worldBox(car_box_, rigid(car.orientation, toF(car.position))));
    for (const GhostPose& g : ghosts) skyline_.addBox(worldBox(car_box_, rigid(g.orientation, toF(g.position))));
    for (const Aabb* box : visible_other_boxes_) skyline_.addBox(*box);
  } else {
    skyline_.addRect(0, 0, width, height);
  }
  const FrameStats sc = drawScene(s.naive ? nullptr : &frustum, occlusion ? &culler_ : nullptr, cam.eye,
                                  s.naive ? SceneLevel::Full : SceneLevel::ByDistance, model, split ? &shadowed : nullptr,
                                  sky_clear ? &skyline_ : nullptr, parts);
  stats.triangles_drawn += sc.triangles_drawn;
  stats.draw_calls += sc.draw_calls;
  stats.chunks_hidden = sc.chunks_hidden;
  scenery_->drawOpaque(*active_, hdr ? pbr_ : lit_unshadowed_, hdr, frustum, cam.eye, s, sky_clear ? &skyline_ : nullptr, stats);
  // The effects on the road (passes/effects_pass.h): the skid marks, and the contact shadow on high.
  if (s.effects || s.contact_shadow) {
    if (!effects_pass_) effects_pass_ = std::make_unique<EffectsPass>();
    contact_shadows_.clear();
    if (s.contact_shadow) {
      contact_shadows_.push_back(contactShadowOf(car));
      for (const FieldCar* o : visible_others_) contact_shadows_.push_back(contactShadowOf(o->state));
    }
    stats.draw_calls += effects_pass_->drawGround(effects_, contact_shadows_, view_projection, hdr);
    active_->use();
  }
  timer_->end();

  // Sky pass (per-fragment lighting). Input: the opaque depth. Output: the sky where it is clear.
  if (hdr) {
    timer_->begin(GpuPass::Sky);
    stats.draw_calls += drawSkyPass(sky_, empty_vao_, SkyPassInputs{view_projection, sun_dir_, s.clouds});
    timer_->end();
    active_->use();
  }

  // Transparent pass. Input: the opaque scene. Output: the glass and the ghosts blended over it.
  timer_->begin(GpuPass::Transparent);
  if (mode != CameraMode::Bumper) {
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glDepthMask(GL_FALSE);
    glUniform1f(active_->uniform("u_alpha"), mode == CameraMode::Inside ? 0.3f : 0.55f);
    drawGlass(car, cam.eye, model, stats);
    glUniform1f(active_->uniform("u_alpha"), 0.55f);
    for (const FieldCar* o : visible_others_) drawGlass(o->state, cam.eye, model, stats);
    glUniform1f(active_->uniform("u_alpha"), 1.0f);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
  }
  scenery_->drawTransparent(*active_, frustum, cam.eye, s, stats);
  drawGhosts(ghosts, car, model, stats);
  timer_->end();
  // Effects pass: the tyre smoke over everything drawn so far, facing the camera.
  if (s.effects && effects_pass_ && effects_.smoke().alive() > 0) {
    timer_->begin(GpuPass::Effects);
    stats.draw_calls += effects_pass_->drawSmoke(effects_, cam.view, view_projection, hdr);
    timer_->end();
    active_->use();
    if (sky_clear) {
      // The smoothing pass leaves the sky above the skyline as cleared: the smoke must be under it.
      Aabb smoke;
      for (const SmokePuff& p : effects_.smoke().puffs()) {
        if (!p.alive()) continue;
        const Vec3f c = toF(p.position);
        const float r = static_cast<float>(p.size_m);
        smoke.add(c - Vec3f{r, r, r});
        smoke.add(c + Vec3f{r, r, r});
      }
      skyline_.addBox(smoke);
    }
  }
  // Sparks from the bodies' scrapes (passes/effects_pass_sparks.cpp): light added over the smoke.
  if (s.effects && effects_pass_ && effects_.sparks().alive() > 0) {
    stats.draw_calls += effects_pass_->drawSparks(effects_, cam.eye, view_projection, hdr);
    active_->use();
    if (sky_clear) skyline_.addBox(sparksBox(effects_.sparks(), effects_.settings().sparks.streak_s));
  }
  if (s.mirror) drawMirror(car, width, height, s.occlusion && !s.naive, hdr, stats);

  // Post pass. Input: the scene target. Output: the window's framebuffer, where the HUD draws next.
  timer_->begin(GpuPass::Post);
  glBindVertexArray(empty_vao_);
  if (hdr) {
    hdr_.resolve();
    stats.draw_calls += hdr_.toneMap(tonemap_, empty_vao_, hdr_blend ? hdr_.ldrFramebuffer() : window, s.exposure);
    if (hdr_blend) {
      glBindFramebuffer(GL_FRAMEBUFFER, window);
      glDisable(GL_DEPTH_TEST);
      smoothByShader(hdr_.ldrTexture(), width, height, false, stats);
      glEnable(GL_DEPTH_TEST);
    }
  } else if (s.antialias) {
    glBindFramebuffer(GL_FRAMEBUFFER, window);
    glDisable(GL_DEPTH_TEST);
    if (cpu_smooth) {
      const std::uint32_t sky = 0xff000000u | toUnorm8(low_sky_.x) | (std::uint32_t{toUnorm8(low_sky_.y)} << 8) |
                                (std::uint32_t{toUnorm8(low_sky_.z)} << 16);
      // Below render scale 1 the frame stays in memory for the upscale (on the CPU too, below).
      stats.draw_calls += cpu_smoothing_->run(skyline_, width, height, sky, window, !scaled);
      stats.smoothed_on_cpu = true;
    } else {
      smoothByShader(scene_target_.texture(), width, height, sky_clear, stats);
    }
    glEnable(GL_DEPTH_TEST);
  }
  timer_->end();
  if (scaled) {
    // Upscale pass. Input: the scene target at the render scale's size. Output: the viewport's
    // rectangle of the window (GL counts rows from the bottom), where the HUD draws next.
    timer_->begin(GpuPass::Upscale);
    const ViewportPx to{port.x, target_height - port.y - port.h, port.w, port.h};
    // After the smoothing pass on the CPU, the frame is in memory already: scaled up there
    // (software/bilinear_upscale.h: on llvmpipe a window-sized pass costs by the pixel).
    stats.draw_calls += cpu_smooth ? cpu_smoothing_->upscale(0, to, s.upscale_sharpness)
                                   : upscale_.run(window, viewport_target_.texture(), width, height, 0, to,
                                                  s.upscale_sharpness, empty_vao_);
    timer_->end();
    glViewport(0, 0, target_width, target_height);
    glEnable(GL_DEPTH_TEST);
  } else if (part) {
    // Into the viewport's rectangle; GL counts rows from the bottom.
    glBindFramebuffer(GL_READ_FRAMEBUFFER, window);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    const int y0 = target_height - port.y - height;
    glBlitFramebuffer(0, 0, width, height, port.x, y0, port.x + width, y0 + height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  }
  stats.scene_width_px = width, stats.scene_height_px = height;
  if (measuring_ && (part || scaled)) {
    // What GL holds, not what was asked: the test of the render scale reads this (render_test.cpp).
    glBindTexture(GL_TEXTURE_2D, viewport_target_.texture());
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &stats.scene_width_px);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_HEIGHT, &stats.scene_height_px);
    glBindTexture(GL_TEXTURE_2D, 0);
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glBindVertexArray(0);
  glUseProgram(0);
  active_ = nullptr;
  stats.gpu_ms = timer_->lastFrameMs().value_or(-1.0);
  stats.gl_errors = measuring_ ? frameGlErrors() : 0;
  return stats;
}

void Renderer::smoothByShader(GLuint colour, int width, int height, bool sky_clear, FrameStats& stats) {
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, colour);
  if (sky_clear) {
    // The sky as the scene cleared it, then the pass below each band's skyline. Where all five
    // taps are sky the pass writes the sky colour back: the same pixels either way. Without
    // sky_clear every band is the screen's full height (skyline_.addRect in draw()).
    glClearColor(low_sky_.x, low_sky_.y, low_sky_.z, 1);
    glClear(GL_COLOR_BUFFER_BIT);
  }
  std::array<float, 3 * 32> bands{};
  const int n = std::min(skyline_.bands(), 32);
  for (int b = 0; b < n; ++b) {
    bands[static_cast<std::size_t>(3 * b)] = 2.0f * static_cast<float>(skyline_.bandX0(b)) / static_cast<float>(width) - 1.0f;
    bands[static_cast<std::size_t>(3 * b + 1)] = 2.0f * static_cast<float>(skyline_.bandX1(b)) / static_cast<float>(width) - 1.0f;
    bands[static_cast<std::size_t>(3 * b + 2)] = 2.0f * static_cast<float>(skyline_.top(b)) / static_cast<float>(height) - 1.0f;
  }
  fxaa_.use();
  glUniform1i(fxaa_.uniform("u_colour"), 0);
  glUniform3fv(fxaa_.uniform("u_bands"), n, bands.data());
  glBindVertexArray(empty_vao_);
  glDrawArrays(GL_TRIANGLES, 0, 6 * n);
  ++stats.draw_calls;
}

}  // namespace redline
