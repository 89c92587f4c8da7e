// The renderer's car: the level of detail, the body, wheels, calipers and lamps (drawCar), the
// cockpit's wheel and needles, and the sorted glass. Renderer's members, apart from renderer.cpp
// for their size; the frame's passes stay there.
#include "render/renderer.h"

#include <algorithm>
#include <cmath>

#include "assets/car_mesh.h"
#include "render/car_lights.h"
#include "render/renderer_materials.h"

namespace redline {

using namespace render_detail;

void Renderer::setMaterial(float roughness, float f0) {
  if (active_ == nullptr) return;
  glUniform1f(active_->uniform("u_roughness"), roughness);
  glUniform1f(active_->uniform("u_f0"), f0);
}

int Renderer::carLevel(const VehicleState& car) const {
  const Vec3f d = toF(car.position) - car_eye_;
  return carDetailLevel(car_quality_, std::sqrt(dot(d, d)));
}

void Renderer::drawCar(const VehicleState& car, CameraMode mode, GLint model_location, FrameStats& stats) {
  if (mode == CameraMode::Bumper) return;  // The bumper camera sits in front of the car.
  // The shadow pass (no scene program bound) draws the coarsest level (car_lights.h's
  // carShadowLevel): a map sees only the outline from the sun.
  const bool shadow_pass = active_ == nullptr;
  const auto level = static_cast<std::size_t>(shadow_pass ? carShadowLevel() : carLevel(car));
  const std::size_t triangles_before = stats.triangles_drawn;
  const Mat4 body = rigid(car.orientation, toF(car.position));
  const bool coat = clear_coat_ && active_ != nullptr;
  const Material paint = coat ? kPaintUnderCoat : kPaint;
  setMaterial(paint.roughness, paint.f0);
  if (active_ != nullptr) {
    const CarLightLevels lights = carLightLevels(car);
    glUniform3f(active_->uniform("u_lights"), lights.head, lights.tail, lights.reverse);
    if (coat) glUniform1f(active_->uniform("u_clearcoat"), 1.0f);
  }
  glUniformMatrix4fv(model_location, 1, GL_FALSE, body.m.data());
  glBindVertexArray(body_[level].vao);
  // In the shadow pass outside the car, the closed shell of body and glass (car_body_mesh_test:
  // each edge once each way, wound outwards) with only its faces towards the sun: every ray from
  // the sun into the car enters through one of those, so the outline is the whole car's, with
  // one face to fill per texel where the body's two sides were two (low's car square has 7.8 mm
  // texels). The glass casts as the body does (the map has no partial light). Not from
  // inside: there the dash, within the shell, takes the roof's and the pillars' shadows as before.
  const bool sun_faces_only = shadow_pass && mode != CameraMode::Inside;
  if (sun_faces_only) glEnable(GL_CULL_FACE);
  glDrawElements(GL_TRIANGLES, body_[level].count, GL_UNSIGNED_INT, nullptr);
  if (sun_faces_only) {
    glBindVertexArray(glass_[level].vao);
    glDrawElements(GL_TRIANGLES, glass_[level].count, GL_UNSIGNED_INT, nullptr);
    stats.triangles_drawn += static_cast<std::size_t>(glass_[level].count / 3);
    ++stats.draw_calls;
    glDisable(GL_CULL_FACE);
  }
  stats.triangles_drawn += static_cast<std::size_t>(body_[level].count / 3);
  ++stats.draw_calls;
  if (active_ != nullptr) {
    glUniform3f(active_->uniform("u_lights"), 0, 0, 0);
    if (coat) glUniform1f(active_->uniform("u_clearcoat"), 0.0f);
  }
  if (mode == CameraMode::Inside) {
    glBindVertexArray(dash_.vao);
    glDrawElements(GL_TRIANGLES, dash_.count, GL_UNSIGNED_INT, nullptr);
    stats.triangles_drawn += static_cast<std::size_t>(dash_.count / 3);
    ++stats.draw_calls;
    drawCockpitParts(car, body, model_location, stats);
    setMaterial(kSceneMaterial.roughness, kSceneMaterial.f0);
    if (shadow_pass) stats.car_triangles_shadow += stats.triangles_drawn - triangles_before;
    return;  // From the driver's seat the wheels are out of sight.
  }
  setMaterial(kTyre.roughness, kTyre.f0);
  for (const bool calipers : {false, true}) {
    // The calipers: not in the shadow pass (inside the wheels, they cast nothing that shows) nor
    // at the coarsest level (low, and far cars), where the spokes' few gaps hide them.
    if (calipers && (active_ == nullptr || level + 1 == kCarLevels)) continue;
    const Mesh& mesh = calipers ? caliper_[level] : wheel_[level];
    glBindVertexArray(mesh.vao);
    for (std::size_t w = 0; w < 4; ++w) {
      const WheelState& ws = car.wheels[w];
      const bool left = w % 2 == 0;  // FL, FR, RL, RR: the rim face looks outwards.
      const double front_width = car_.front_wheel.tire_width_m, rear_width = car_.rear_wheel.tire_width_m;
      const auto width = static_cast<float>(w < 2 ? front_width : rear_width);
      const auto r = static_cast<float>(ws.visual_radius_m);
      // Steer positive to the right is a turn clockwise seen from above (−z); the wheel rolls
      // forward (+y) with its top moving forward: a negative turn about the car's x axis. The
      // caliper steers with the wheel but does not turn with it.
      const Mat4 model = rigid(car.orientation, toF(ws.visual_centre)) *
                         rotationZ(static_cast<float>(-ws.steer_rad)) *
                         rotationX(calipers ? 0.0f : static_cast<float>(-ws.spin_rad)) *
                         scaling({left ? -width : width, r, r});
      glUniformMatrix4fv(model_location, 1, GL_FALSE, model.m.data());
      glDrawElements(GL_TRIANGLES, mesh.count, GL_UNSIGNED_INT, nullptr);
      stats.triangles_drawn += static_cast<std::size_t>(mesh.count / 3);
      ++stats.draw_calls;
    }
  }
  setMaterial(kSceneMaterial.roughness, kSceneMaterial.f0);
  if (shadow_pass) stats.car_triangles_shadow += stats.triangles_drawn - triangles_before;
}

void Renderer::drawCockpitParts(const VehicleState& car, const Mat4& body, GLint model_location, FrameStats& stats) {
  // Each part is made in its own plane (+z towards the driver) and stood up in the car: turning
  // about x by 90° − lean takes its +y (its top) to (0, sin lean, cos lean), leaning forward.
  const CockpitLayout& l = cockpit_;
  const auto place = [&](const Vec3& at, double lean_rad, double out_m, double turn_rad) {
    const Vec3f towards_driver{0, static_cast<float>(-std::cos(lean_rad)), static_cast<float>(std::sin(lean_rad))};
    // Clockwise as the driver sees it (from +z) is a negative turn about z.
    return body * translation(toF(at) + towards_driver * static_cast<float>(out_m)) *
           rotationX(static_cast<float>(0.5 * std::numbers::pi - lean_rad)) * rotationZ(static_cast<float>(-turn_rad));
  };
  const auto draw = [&](const Mesh& mesh, const Mat4& m) {
    glUniformMatrix4fv(model_location, 1, GL_FALSE, m.m.data());
    glBindVertexArray(mesh.vao);
    glDrawElements(GL_TRIANGLES, mesh.count, GL_UNSIGNED_INT, nullptr);
    stats.triangles_drawn += static_cast<std::size_t>(mesh.count / 3);
    ++stats.draw_calls;
  };
  draw(steering_wheel_, place(l.wheel_hub_m, l.wheel_lean_rad, 0, steeringWheelAngleRad(car)));
  draw(needle_, place(l.rev_dial_m, l.dial_lean_rad, 0.006, revNeedleRad(car.engine_rpm)));
  draw(needle_, place(l.speed_dial_m, l.dial_lean_rad, 0.006, speedNeedleRad(car.forward_speed_mps * 3.6)));
  glUniformMatrix4fv(model_location, 1, GL_FALSE, body.m.data());
}

void Renderer::drawGlass(const VehicleState& car, Vec3f eye, GLint model_location, FrameStats& stats) {
  // Back to front by each triangle's centroid distance from the eye, so that overlapping panes
  // (windshield over the far side window) blend in the right order.
  const Mat4 body = rigid(car.orientation, toF(car.position));
  const auto level = static_cast<std::size_t>(carLevel(car));
  const TriangleMesh& g = car_meshes_.levels[level].glass;
  const Mesh& glass = glass_[level];
  std::vector<std::pair<float, std::size_t>>& order = glass_sort_;
  order.clear();
  for (std::size_t t = 0; t < g.triangles.size(); ++t) {
    Vec3f c{};
    for (std::uint32_t v : g.triangles[t]) c = c + toF(g.vertices[v]);
    const Vec3f d = transformPoint(body, c * (1.0f / 3.0f)) - eye;
    order.emplace_back(dot(d, d), t);
  }
  std::sort(order.begin(), order.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  glass_order_.clear();
  for (const auto& [d, t] : order) {
    for (std::uint32_t k = 0; k < 3; ++k) glass_order_.push_back(static_cast<std::uint32_t>(3 * t) + k);
  }
  glBindVertexArray(glass.vao);
  glBufferSubData(GL_ELEMENT_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(glass_order_.size() * sizeof(std::uint32_t)),
                  glass_order_.data());
  glUniformMatrix4fv(model_location, 1, GL_FALSE, body.m.data());
  setMaterial(kGlass.roughness, kGlass.f0);
  glDrawElements(GL_TRIANGLES, glass.count, GL_UNSIGNED_INT, nullptr);
  setMaterial(kSceneMaterial.roughness, kSceneMaterial.f0);
  stats.triangles_drawn += static_cast<std::size_t>(glass.count / 3);
  ++stats.draw_calls;
}

}  // namespace redline
