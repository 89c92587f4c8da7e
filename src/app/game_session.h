#pragma once
// One car on a track as the game client drives it: the simulation, the car's place on the lap
// and the last two snapshots the renderer interpolates between. The player's input or the AI
// driver steers it, one fixed tick at a time; tuning changes go through Simulation::queueSettings
// and reach the car at the next tick.

#include <memory>

#include "sim/ai/ai_driver.h"
#include "sim/ai/racing_line.h"
#include "sim/simulation.h"
#include "sim/track/track.h"
#include "sim/track/track_progress.h"
#include "ui/hud.h"

namespace redline {

class GameSession {
 public:
  /// `rolling`: start at the racing line's pace (the screenshots and benchmarks); otherwise a
  /// standing start on the grid.
  GameSession(const Track& track, const CarSettings& car, VehicleModel model, bool rolling);

  /// One tick; the AI drives when `player` is null.
  void tick(const DriverInput* player);
  /// The car's settings from the next tick on (the tuning panel's path).
  void applySettings(const CarSettings& settings);
  [[nodiscard]] const CarSettings& settings() const { return settings_; }
  /// Back on the road at the nearest centerline point, at rest, facing the way of the lap.
  void resetCar();

  [[nodiscard]] const VehicleState& previous() const { return previous_; }
  [[nodiscard]] const VehicleState& current() const { return sim_.vehicle(0).state(); }
  [[nodiscard]] double timeS() const { return sim_.clock().seconds(); }
  [[nodiscard]] double tickS() const { return sim_.clock().dt(); }
  [[nodiscard]] HudData hud(double fps) const;
  /// The chassis touched a wall at the last tick (feedback jolts, collision sounds).
  [[nodiscard]] bool inContact() const { return in_contact_; }

 private:
  const Track* track_;
  CarSettings settings_;
  Simulation sim_;
  RacingLine line_;
  std::unique_ptr<TrackProgress> progress_;
  std::unique_ptr<AiDriver> ai_;
  VehicleState previous_;
  const btRigidBody* walls_ = nullptr;
  bool in_contact_ = false;
};

}  // namespace redline
