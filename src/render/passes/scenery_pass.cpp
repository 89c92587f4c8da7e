#include "render/passes/scenery_pass.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <string>

#include "assets/scenery/scenery_layout.h"
#include "render/chunked_mesh.h"
#include "render/gl/scene_vertex_attributes.h"
#include "render/smooth_normals.h"
#include "render/surface_detail.h"

namespace redline {
namespace {

// The vertex alpha byte the scene programs read as "emits its own colour" (lit_per_vertex.vert,
// pbr.frag): beyond surface_detail.h's materials (1–3, 255).
constexpr std::uint8_t kEmissive = 4;
// Static dressing in grid cells this wide (m): culled to the view and by distance.
constexpr double kCellM = 100;

// Three vertices a triangle, each with its corner's crease normal (smooth_normals.h): the
// barrier's stripe and face share a plane and a normal, the tyres' facets keep theirs.
std::vector<SceneVertex> cornerVertices(const TriangleMesh& mesh, bool emissive, float crease_deg) {
  const std::vector<Vec3f> normals = creaseNormals(mesh, crease_deg);
  std::vector<SceneVertex> out;
  out.reserve(3 * mesh.triangles.size());
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    for (std::size_t k = 0; k < 3; ++k) {
      const std::uint32_t i = mesh.triangles[t][k];
      const Vec3& p = mesh.vertices[i];
      const auto& c = mesh.colours[i];
      const Vec3f& n = normals[3 * t + k];
      const auto material = emissive ? kEmissive : static_cast<std::uint8_t>(surfaceMaterial(c));
      out.push_back({static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z), toUnorm8(c[0]),
                     toUnorm8(c[1]), toUnorm8(c[2]), material, toSnorm(n.x), toSnorm(n.y), toSnorm(n.z), 0});
    }
  }
  return out;
}

float distanceToBox(Vec3f p, const Aabb& b) {
  const float dx = std::max({b.low.x - p.x, 0.0f, p.x - b.high.x});
  const float dy = std::max({b.low.y - p.y, 0.0f, p.y - b.high.y});
  const float dz = std::max({b.low.z - p.z, 0.0f, p.z - b.high.z});
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

}  // namespace

void copyUniforms(const Program& from, const Program& to) {
  GLint active = 0;
  glGetProgramiv(to.id(), GL_ACTIVE_UNIFORMS, &active);
  std::array<char, 128> name{};
  for (GLint u = 0; u < active; ++u) {
    GLint size = 0;
    GLenum type = 0;
    GLsizei length = 0;
    glGetActiveUniform(to.id(), static_cast<GLuint>(u), name.size(), &length, &size, &type, name.data());
    std::string base(name.data(), static_cast<std::size_t>(length));
    if (const auto bracket = base.find('['); bracket != std::string::npos) base.resize(bracket);
    for (GLint e = 0; e < size; ++e) {
      const std::string n = size > 1 ? base + "[" + std::to_string(e) + "]" : base;
      const GLint src = glGetUniformLocation(from.id(), n.c_str());
      const GLint dst = glGetUniformLocation(to.id(), n.c_str());
      if (src < 0 || dst < 0) continue;
      std::array<GLfloat, 16> f{};
      std::array<GLint, 4> i{};
      switch (type) {
        case GL_FLOAT: glGetUniformfv(from.id(), src, f.data()); glUniform1fv(dst, 1, f.data()); break;
        case GL_FLOAT_VEC2: glGetUniformfv(from.id(), src, f.data()); glUniform2fv(dst, 1, f.data()); break;
        case GL_FLOAT_VEC3: glGetUniformfv(from.id(), src, f.data()); glUniform3fv(dst, 1, f.data()); break;
        case GL_FLOAT_VEC4: glGetUniformfv(from.id(), src, f.data()); glUniform4fv(dst, 1, f.data()); break;
        case GL_FLOAT_MAT3: glGetUniformfv(from.id(), src, f.data()); glUniformMatrix3fv(dst, 1, GL_FALSE, f.data()); break;
        case GL_FLOAT_MAT4: glGetUniformfv(from.id(), src, f.data()); glUniformMatrix4fv(dst, 1, GL_FALSE, f.data()); break;
        case GL_INT:
        case GL_BOOL:
        case GL_SAMPLER_2D:
        case GL_SAMPLER_2D_SHADOW: glGetUniformiv(from.id(), src, i.data()); glUniform1i(dst, i[0]); break;
        default: break;  // No other kind is in the scene programs.
      }
    }
  }
}

SceneryPass::SceneryPass(const Track& track) {
  const SceneryLayout layout = layScenery(track);
  const SceneryMeshes meshes = buildSceneryMeshes(track, layout);
  opaque_ = uploadStatic(meshes.opaque, false);
  fence_ = uploadStatic(meshes.fence, false);
  lights_off_ = uploadStatic(meshes.lights_off, false);
  lights_on_ = uploadStatic(meshes.lights_on, true);
  pod_triangles_ = meshes.pod_triangles;
  tree_ = uploadProp(meshes.tree, layout.trees);
  bush_ = uploadProp(meshes.bush, layout.bushes);
  tree_low_ = uploadProp(meshes.tree_low, layout.trees);
  bush_low_ = uploadProp(meshes.bush_low, layout.bushes);
  trees_ = layout.trees.size();
  bushes_ = layout.bushes.size();
}

SceneryPass::~SceneryPass() {
  for (Static* m : {&opaque_, &fence_, &lights_off_, &lights_on_}) {
    if (m->vao == 0) continue;
    glDeleteVertexArrays(1, &m->vao);
    glDeleteBuffers(1, &m->vbo);
  }
  for (Prop* p : {&tree_, &bush_, &tree_low_, &bush_low_}) {
    if (p->vao == 0) continue;
    glDeleteVertexArrays(1, &p->vao);
    glDeleteBuffers(1, &p->vbo);
    glDeleteBuffers(1, &p->ibo);
    glDeleteBuffers(1, &p->instances);
  }
}

SceneryPass::Static SceneryPass::uploadStatic(const TriangleMesh& mesh, bool emissive) {
  Static out;
  if (mesh.triangles.empty()) return out;
  // Triangles sorted into grid cells by their centroids, each cell a contiguous run.
  const std::vector<SceneVertex> corners = cornerVertices(mesh, emissive, 40.0f);
  const std::size_t n = mesh.triangles.size();
  std::vector<std::pair<std::int64_t, std::size_t>> keyed(n);
  for (std::size_t t = 0; t < n; ++t) {
    const SceneVertex* v = &corners[3 * t];
    const double cx = (v[0].x + v[1].x + v[2].x) / 3.0, cy = (v[0].y + v[1].y + v[2].y) / 3.0;
    const auto ix = static_cast<std::int64_t>(std::floor(cx / kCellM)), iy = static_cast<std::int64_t>(std::floor(cy / kCellM));
    keyed[t] = {ix * 1000003 + iy, t};
  }
  std::stable_sort(keyed.begin(), keyed.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<SceneVertex> sorted;
  sorted.reserve(corners.size());
  for (std::size_t k = 0; k < n; ++k) {
    if (k == 0 || keyed[k].first != keyed[k - 1].first) {
      out.cells.push_back({Aabb{}, static_cast<GLint>(sorted.size()), 0, {}});
    }
    // A part box every 48 triangles, in the order they were built (a few metres of one wall, a
    // board, a stand's tier): low's skyline takes these, since a whole cell's box, 4 m tall
    // round the eye, would put it at the top of the screen.
    Cell& cell = out.cells.back();
    if (cell.count % (3 * 48) == 0) cell.parts.emplace_back();
    for (int c = 0; c < 3; ++c) {
      const SceneVertex& v = corners[3 * keyed[k].second + static_cast<std::size_t>(c)];
      sorted.push_back(v);
      cell.box.add({v.x, v.y, v.z});
      cell.parts.back().add({v.x, v.y, v.z});
    }
    out.cells.back().count += 3;
  }
  glGenVertexArrays(1, &out.vao);
  glBindVertexArray(out.vao);
  glGenBuffers(1, &out.vbo);
  glBindBuffer(GL_ARRAY_BUFFER, out.vbo);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(sorted.size() * sizeof(SceneVertex)), sorted.data(),
               GL_STATIC_DRAW);
  setSceneVertexAttributes();
  glBindVertexArray(0);
  return out;
}

SceneryPass::Prop SceneryPass::uploadProp(const TriangleMesh& mesh, const std::vector<PropPlacement>& at) {
  Prop out;
  if (at.empty() || mesh.triangles.empty()) return out;
  // Round things: smooth across the facets of a cone (40° apart at nine sides), hard at the
  // tier's rim.
  const std::vector<SceneVertex> corners = cornerVertices(mesh, false, 50.0f);
  std::vector<std::uint32_t> indices(corners.size());
  for (std::uint32_t i = 0; i < indices.size(); ++i) indices[i] = i;
  // Per instance: base x, y, z (m), heading (rad), then the scale.
  std::vector<float> instances;
  instances.reserve(5 * at.size());
  for (const PropPlacement& p : at) {
    instances.insert(instances.end(), {static_cast<float>(p.base.x), static_cast<float>(p.base.y),
                                       static_cast<float>(p.base.z), static_cast<float>(p.yaw_rad),
                                       static_cast<float>(p.scale)});
  }
  glGenVertexArrays(1, &out.vao);
  glBindVertexArray(out.vao);
  glGenBuffers(1, &out.vbo);
  glBindBuffer(GL_ARRAY_BUFFER, out.vbo);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(corners.size() * sizeof(SceneVertex)), corners.data(),
               GL_STATIC_DRAW);
  setSceneVertexAttributes();
  glGenBuffers(1, &out.instances);
  glBindBuffer(GL_ARRAY_BUFFER, out.instances);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(instances.size() * sizeof(float)), nullptr, GL_STREAM_DRAW);
  glEnableVertexAttribArray(3);
  glVertexAttribPointer(3, 4, GL_FLOAT, GL_FALSE, 5 * sizeof(float), nullptr);
  glVertexAttribDivisor(3, 1);
  glEnableVertexAttribArray(4);
  glVertexAttribPointer(4, 1, GL_FLOAT, GL_FALSE, 5 * sizeof(float), reinterpret_cast<const void*>(4 * sizeof(float)));
  glVertexAttribDivisor(4, 1);
  glGenBuffers(1, &out.ibo);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, out.ibo);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(indices.size() * sizeof(std::uint32_t)),
               indices.data(), GL_STATIC_DRAW);
  glBindVertexArray(0);
  out.indices = static_cast<GLsizei>(indices.size());
  out.count = static_cast<GLsizei>(at.size());
  // The mesh's reach round z and its height span, for the per-draw culling.
  Aabb local;
  for (const Vec3& v : mesh.vertices) local.add({static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z)});
  const float radius = std::max({std::fabs(local.low.x), std::fabs(local.high.x), std::fabs(local.low.y), std::fabs(local.high.y)});
  out.all = std::move(instances);
  out.radius_m = radius, out.low_m = local.low.z, out.high_m = local.high.z;
  return out;
}

int SceneryPass::drawCells(const Static& m, const Frustum& view, Vec3f eye, float max_distance_m, FrameStats& stats,
                           Skyline* skyline) {
  if (m.vao == 0) return 0;
  counts_.clear();
  firsts_.clear();
  for (const Cell& c : m.cells) {
    if (!view.intersects(c.box) || distanceToBox(eye, c.box) > max_distance_m) continue;
    firsts_.push_back(c.first);
    counts_.push_back(c.count);
    if (skyline != nullptr) {
      for (const Aabb& part : c.parts) skyline->addBox(part);
    }
    stats.triangles_drawn += static_cast<std::size_t>(c.count / 3);
  }
  if (counts_.empty()) return 0;
  glBindVertexArray(m.vao);
  glMultiDrawArrays(GL_TRIANGLES, firsts_.data(), counts_.data(), static_cast<GLsizei>(counts_.size()));
  ++stats.draw_calls;
  return 1;
}

void SceneryPass::drawProps(const Frustum& view, Vec3f eye, float max_distance_m, float density, FrameStats& stats,
                            Skyline* skyline) {
  for (const Prop* p : low_ ? std::array<const Prop*, 2>{&tree_low_, &bush_low_} : std::array<const Prop*, 2>{&tree_, &bush_}) {
    if (p->vao == 0) continue;
    // The first k of a shuffled list: an even thinning (scenery_layout.h); of those, the ones in
    // reach and in the view, each by the box round its scaled mesh.
    const auto k = static_cast<std::size_t>(std::lround(std::clamp(density, 0.0f, 1.0f) * static_cast<float>(p->count)));
    visible_.clear();
    const float reach2 = max_distance_m * max_distance_m;
    for (std::size_t i = 0; i < k; ++i) {
      const float* in = &p->all[5 * i];
      const float dx = in[0] - eye.x, dy = in[1] - eye.y;
      if (dx * dx + dy * dy > reach2) continue;
      const float r = p->radius_m * in[4];
      Aabb box;
      box.low = {in[0] - r, in[1] - r, in[2] + p->low_m * in[4]};
      box.high = {in[0] + r, in[1] + r, in[2] + p->high_m * in[4]};
      if (!view.intersects(box)) continue;
      visible_.insert(visible_.end(), in, in + 5);
      // Each tree's own box, not its cell's: a 100 m cell's box, 10 m tall round the eye, put
      // low's skyline at the top of the screen and the CPU's smoothing over all of it.
      if (skyline != nullptr) skyline->addBox(box);
    }
    const auto n = static_cast<GLsizei>(visible_.size() / 5);
    if (n == 0) continue;
    // Orphaned and refilled: the draw before this one keeps the storage it read.
    glBindBuffer(GL_ARRAY_BUFFER, p->instances);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(p->all.size() * sizeof(float)), nullptr, GL_STREAM_DRAW);
    glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(visible_.size() * sizeof(float)), visible_.data());
    glBindVertexArray(p->vao);
    glDrawElementsInstanced(GL_TRIANGLES, p->indices, GL_UNSIGNED_INT, nullptr, n);
    ++stats.draw_calls;
    stats.triangles_drawn += static_cast<std::size_t>(p->indices / 3) * static_cast<std::size_t>(n);
  }
}

void SceneryPass::drawCasters(Program& shadow, const Frustum& sun_box, const RenderSettings& s, bool props,
                              FrameStats& stats) {
  // Low (per-vertex light) leaves the dressing out of the sun's map: on llvmpipe its barriers
  // and posts doubled the shadow pass for shadows a few centimetres wide.
  if (s.lighting == Lighting::PerVertex) return;
  const Mat4 identity;
  glUniformMatrix4fv(shadow.uniform("u_model"), 1, GL_FALSE, identity.m.data());
  // The sun's box has no eye: every cell in it.
  drawCells(opaque_, sun_box, Vec3f{0, 0, 0}, 1e30f, stats);
  if (!props) return;
  if (shadow_instanced_.id() == 0) shadow_instanced_ = Program(programRecipe(ProgramId::ShadowInstanced));
  shadow_instanced_.use();
  low_ = false;
  copyUniforms(shadow, shadow_instanced_);
  drawProps(sun_box, Vec3f{0, 0, 0}, 1e30f, s.scenery_density, stats);
  shadow.use();
}

void SceneryPass::drawOpaque(Program& scene, Program& props_from, bool per_fragment, const Frustum& view, Vec3f eye,
                             const RenderSettings& s, Skyline* skyline, FrameStats& stats) {
  scene.use();
  const Mat4 identity;
  glUniformMatrix4fv(scene.uniform("u_model"), 1, GL_FALSE, identity.m.data());
  drawCells(opaque_, view, eye, s.scenery_distance_m, stats, skyline);
  // The start lights: pods [0, lit) on, the rest off.
  const int lit = std::clamp(lights_lit_, 0, kStartLights);
  if (lights_on_.vao != 0 && pod_triangles_ > 0) {
    const GLsizei per = 3 * pod_triangles_;
    if (lit > 0) {
      glBindVertexArray(lights_on_.vao);
      glDrawArrays(GL_TRIANGLES, 0, per * lit);
      ++stats.draw_calls;
    }
    if (lit < kStartLights) {
      glBindVertexArray(lights_off_.vao);
      glDrawArrays(GL_TRIANGLES, per * lit, per * (kStartLights - lit));
      ++stats.draw_calls;
    }
  }
  Program& props = per_fragment ? pbr_instanced_ : lit_instanced_;
  if (props.id() == 0) {
    props = Program(programRecipe(per_fragment ? ProgramId::PbrInstanced : ProgramId::LitPerVertexInstanced));
  }
  props.use();
  copyUniforms(props_from, props);
  low_ = !per_fragment;
  drawProps(view, eye, s.scenery_props_distance_m, s.scenery_density, stats, skyline);
  glBindVertexArray(0);
  scene.use();
}

void SceneryPass::drawTransparent(Program& scene, const Frustum& view, Vec3f eye, const RenderSettings& s,
                                  FrameStats& stats) {
  // Low draws the fences' wires and posts only: the translucent panel between them is blended
  // over a third of the screen beside the straight, which a software rasteriser pays per pixel.
  if (fence_.vao == 0 || s.lighting == Lighting::PerVertex) return;
  scene.use();
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glDepthMask(GL_FALSE);
  const Mat4 identity;
  glUniformMatrix4fv(scene.uniform("u_model"), 1, GL_FALSE, identity.m.data());
  glUniform1f(scene.uniform("u_alpha"), 0.3f);
  // The mesh is a thin wire: no farther than the road's own detail reaches.
  drawCells(fence_, view, eye, std::min(s.scenery_distance_m, 400.0f), stats);
  glUniform1f(scene.uniform("u_alpha"), 1.0f);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
  glBindVertexArray(0);
}

}  // namespace redline
