#include "render/passes/effects_pass.h"

#include <cmath>
#include <cstddef>

#include "render/gl/shader_library.h"

namespace redline {

namespace {

Vec3f toF(const Vec3& v) { return {static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z)}; }

// Tyre rubber laid on asphalt: near black, brown-grey in the light.
constexpr float kMark[3] = {0.05f, 0.045f, 0.04f};
// Tyre smoke: a light blue-grey (rubber's vapour scatters most of the light it gets).
constexpr float kSmoke[3] = {0.86f, 0.87f, 0.9f};
// The contact shadow's strength at the car's centre: how much of the sky's light the floor keeps
// off the road 10 to 15 cm below it (nearly all; the blob's falloff takes care of the edges).
constexpr float kContactAlpha = 0.6f;

}  // namespace

EffectsPass::EffectsPass() : program_(programRecipe(ProgramId::Effects)) {
  glGenVertexArrays(1, &vao_);
  glGenBuffers(1, &vbo_);
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex), nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, sizeof(Vertex), reinterpret_cast<const void*>(offsetof(Vertex, u)));
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 4, GL_FLOAT, GL_FALSE, sizeof(Vertex), reinterpret_cast<const void*>(offsetof(Vertex, r)));
  glBindVertexArray(0);
}

EffectsPass::~EffectsPass() {
  glDeleteBuffers(1, &vbo_);
  glDeleteVertexArrays(1, &vao_);
}

void EffectsPass::quad(Vec3f c, Vec3f hu, Vec3f hv, const float colour[4]) {
  const auto vertex = [&](float su, float sv) {
    const Vec3f p = c + hu * su + hv * sv;
    return Vertex{p.x, p.y, p.z, su, sv, colour[0], colour[1], colour[2], colour[3]};
  };
  for (const auto& [su, sv] : {std::pair{-1.f, -1.f}, {1.f, -1.f}, {1.f, 1.f}, {-1.f, -1.f}, {1.f, 1.f}, {-1.f, 1.f}}) {
    vertices_.push_back(vertex(su, sv));
  }
}

int EffectsPass::flush(const Mat4& view_projection, int shape, bool linear) {
  if (vertices_.empty()) return 0;
  program_.use();
  glUniformMatrix4fv(program_.uniform("u_view_projection"), 1, GL_FALSE, view_projection.m.data());
  glUniform1i(program_.uniform("u_shape"), shape);
  glUniform1f(program_.uniform("u_linear"), linear ? 1.0f : 0.0f);
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  // Orphaned and refilled each draw: the driver may still read last frame's.
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices_.size() * sizeof(Vertex)), vertices_.data(),
               GL_STREAM_DRAW);
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(vertices_.size()));
  vertices_.clear();
  glBindVertexArray(0);
  return 1;
}

int EffectsPass::flushOverScene(const Mat4& view_projection, int shape, bool linear, GLenum dst_factor) {
  if (vertices_.empty()) return 0;
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, dst_factor);
  glDepthMask(GL_FALSE);
  const int calls = flush(view_projection, shape, linear);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
  return calls;
}

int EffectsPass::drawGround(const EffectsState& fx, std::span<const ContactShadow> shadows,
                            const Mat4& view_projection, bool linear) {
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glDepthMask(GL_FALSE);
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(-2.0f, -8.0f);
  int calls = 0;
  const SkidRing& marks = fx.marks();
  const double life = fx.settings().mark_life_s;
  for (std::size_t i = 0; i < marks.size(); ++i) {
    const SkidSegment& s = marks.at(i);
    const float alpha = static_cast<float>(s.alpha(life));
    if (alpha <= 0) continue;
    const Vec3f a = toF(s.from), b = toF(s.to);
    const Vec3f along = b - a;
    const float len = std::sqrt(along.x * along.x + along.y * along.y);
    if (len <= 1e-4f) continue;
    // Across the tread, in the road's plane; a touch longer than the gap so segments overlap.
    const float hw = static_cast<float>(s.width_m) * 0.5f;
    const Vec3f across{-along.y / len * hw, along.x / len * hw, 0};
    const float colour[4] = {kMark[0], kMark[1], kMark[2], 0.85f * alpha};
    quad((a + b) * 0.5f + Vec3f{0, 0, 0.01f}, across, along * 0.5f, colour);
  }
  calls += flush(view_projection, 0, linear);
  for (const ContactShadow& c : shadows) {
    const Vec3f fwd{static_cast<float>(std::sin(c.heading_rad)), static_cast<float>(std::cos(c.heading_rad)), 0};
    const Vec3f right{fwd.y, -fwd.x, 0};
    const float colour[4] = {0, 0, 0, kContactAlpha};
    quad(c.centre + Vec3f{0, 0, 0.01f}, right * c.half_width_m, fwd * c.half_length_m, colour);
  }
  calls += flush(view_projection, 2, linear);
  glDisable(GL_POLYGON_OFFSET_FILL);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
  return calls;
}

int EffectsPass::drawSmoke(const EffectsState& fx, const Mat4& view, const Mat4& view_projection, bool linear) {
  // The camera's right and up in the world: the view matrix's first two rows.
  const Vec3f right{view.at(0, 0), view.at(0, 1), view.at(0, 2)};
  const Vec3f up{view.at(1, 0), view.at(1, 1), view.at(1, 2)};
  for (const SmokePuff& p : fx.smoke().puffs()) {
    const float alpha = static_cast<float>(p.alpha());
    if (alpha <= 0.004f) continue;
    const float colour[4] = {kSmoke[0], kSmoke[1], kSmoke[2], alpha};
    const float size = static_cast<float>(p.size_m);
    quad(toF(p.position), right * size, up * size, colour);
  }
  return flushOverScene(view_projection, 1, linear, GL_ONE_MINUS_SRC_ALPHA);
}

}  // namespace redline
