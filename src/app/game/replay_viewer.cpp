#include "app/game/replay_viewer.h"

#include <algorithm>
#include <cmath>

namespace redline {

std::optional<Error> ReplayViewer::unviewable(const Replay& replay, const std::string& path) {
  if (replay.cars != 1) {
    return Error{path, 0, "cars",
                 "a replay of one car (the viewer drives the first car alone, and the others' "
                 "contacts would be missing)",
                 std::to_string(replay.cars) + " cars"};
  }
  return std::nullopt;
}

ReplayViewer::ReplayViewer(const ReplayScene& scene) : scene_(&scene) { restart(); }

void ReplayViewer::restart() {
  const std::vector<bool>& person = scene_->replay.driven_by_person;
  session_ = std::make_unique<GameSession>(scene_->track, scene_->car, scene_->model, scene_->replay.rolling_start,
                                           !person.empty() && person[0]);
  accumulator_ = 0;
}

void ReplayViewer::stepTo(std::int64_t tick) {
  tick = std::clamp<std::int64_t>(tick, 0, scene_->replay.ticks());
  while (session_->ticks() < tick) {
    session_->tick(&scene_->replay.inputs[static_cast<std::size_t>(session_->ticks())]);
  }
}

double ReplayViewer::durationS() const {
  return static_cast<double>(scene_->replay.ticks()) * session_->tickS();
}

void ReplayViewer::setSpeed(double speed) { speed_ = std::clamp(speed, kMinSpeed, kMaxSpeed); }

void ReplayViewer::advance(double wall_s) {
  if (paused_ || atEnd()) {
    if (atEnd()) accumulator_ = 0;
    return;
  }
  accumulator_ += std::max(0.0, wall_s) * speed_;
  const double dt = session_->tickS();
  const auto whole = static_cast<std::int64_t>(std::floor(accumulator_ / dt));
  accumulator_ -= static_cast<double>(whole) * dt;
  stepTo(session_->ticks() + whole);
  if (atEnd()) accumulator_ = 0;
}

void ReplayViewer::seekS(double time_s) {
  const double dt = session_->tickS();
  const auto target = std::clamp<std::int64_t>(std::llround(std::max(0.0, time_s) / dt), 0, scene_->replay.ticks());
  if (target < session_->ticks()) {
    resimulated_ += static_cast<long>(target);
    restart();
  }
  accumulator_ = 0;
  stepTo(target);
}

}  // namespace redline
