// Renderer::drawGhosts, apart from renderer.cpp: the ghost cars' transparent pass.

#include "render/ghost_car.h"

#include "render/renderer.h"

namespace redline {

namespace {
Vec3f toFloat(const Vec3& v) { return {static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z)}; }
}  // namespace

void Renderer::drawGhosts(std::span<const GhostPose> ghosts, const VehicleState& player, GLint model_location,
                          FrameStats& stats) {
  if (ghosts.empty()) return;
  // The wheels' centres in the player's body frame: p_local = Rᵀ (p_world − c), Rᵀ being the
  // rotation of the conjugate quaternion.
  const std::array<double, 4>& q = player.orientation;
  const Mat4 to_body = rigid({-q[0], -q[1], -q[2], q[3]}, {0, 0, 0});
  std::array<Vec3f, 4> wheel_local{};
  for (std::size_t w = 0; w < 4; ++w) {
    wheel_local[w] = transformPoint(to_body, toFloat(player.wheels[w].visual_centre) - toFloat(player.position));
  }
  const GLint alpha_location = active_->uniform("u_alpha");
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glDepthFunc(GL_LEQUAL);
  for (const GhostPose& g : ghosts) {
    const Mat4 body = rigid(g.orientation, toFloat(g.position));
    auto drawAll = [&] {
      glUniformMatrix4fv(model_location, 1, GL_FALSE, body.m.data());
      glBindVertexArray(body_.back().vao);
      glDrawElements(GL_TRIANGLES, body_.back().count, GL_UNSIGNED_INT, nullptr);
      glBindVertexArray(wheel_.back().vao);
      for (std::size_t w = 0; w < 4; ++w) {
        const bool left = w % 2 == 0;
        const auto width = static_cast<float>(w < 2 ? car_.front_wheel.tire_width_m : car_.rear_wheel.tire_width_m);
        const auto r = static_cast<float>(player.wheels[w].visual_radius_m);
        const Mat4 model = body * translation(wheel_local[w]) * scaling({left ? -width : width, r, r});
        glUniformMatrix4fv(model_location, 1, GL_FALSE, model.m.data());
        glDrawElements(GL_TRIANGLES, wheel_.back().count, GL_UNSIGNED_INT, nullptr);
      }
    };
    // Depth first, colour second: only the ghost's nearest surface blends over the scene, so the
    // far side of its body does not show through the near side.
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    drawAll();
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_FALSE);
    glUniform1f(alpha_location, g.alpha);
    drawAll();
    glDepthMask(GL_TRUE);
    const std::size_t triangles = static_cast<std::size_t>(body_.back().count / 3) + 4 * static_cast<std::size_t>(wheel_.back().count / 3);
    stats.triangles_drawn += 2 * triangles;
    stats.draw_calls += 2 * 5;
    ++stats.ghosts_drawn;
  }
  glDepthFunc(GL_LESS);
  glDisable(GL_BLEND);
  glUniform1f(alpha_location, 1.0f);
}

}  // namespace redline
