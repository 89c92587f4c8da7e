#include "app/game/replay_viewer.h"

#include <algorithm>
#include <cmath>

namespace redline {

std::optional<Error> ReplayViewer::unviewable(const Replay& replay, const std::string& path) {
  // The decoder already holds the player's car to the field; a Replay made in memory may not.
  if (replay.player < 0 || replay.player >= replay.cars) {
    return Error{path, 0, "player", "a car of the field (0 to " + std::to_string(replay.cars - 1) + ")",
                 std::to_string(replay.player)};
  }
  return std::nullopt;
}

ReplayViewer::ReplayViewer(const ReplayScene& scene) : scene_(&scene) { restart(); }

void ReplayViewer::restart() {
  // The field `redline replay` re-simulates (replay_scene.h), seen from the player's car.
  const FieldOptions field = fieldOptionsFor(replayRaceOptions(scene_->replay, scene_->model));
  session_ = std::make_unique<GameSession>(scene_->track, scene_->car, field, static_cast<std::size_t>(scene_->replay.player));
  accumulator_ = 0;
}

void ReplayViewer::stepTo(std::int64_t tick) {
  tick = std::clamp<std::int64_t>(tick, 0, scene_->replay.ticks());
  const auto cars = static_cast<std::size_t>(scene_->replay.cars);
  while (session_->ticks() < tick) {
    const auto first = scene_->replay.inputs.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(session_->ticks()) * cars);
    tick_inputs_.assign(first, first + static_cast<std::ptrdiff_t>(cars));
    session_->tick(tick_inputs_);
  }
  // At the end of a replay whose player quit on its last tick, the player is out as in the game.
  if (tick == scene_->replay.ticks()) session_->retireDue();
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
