#pragma once
// A profiler's view of a race tick, for `redline bench --race`. The sim never reads a clock: it
// only says which part of the tick it is in, and whoever implements this (the app) may time it.
// Unset (a null pointer), the race pays one untaken branch per phase change.

namespace redline {

/// Where a race tick's time goes; the split of shared/CLI.md's `bench --race`.
enum class TickPhase {
  Setup,     ///< Before the first tick: the world, the racing line, the grid.
  Ai,        ///< The AI drivers, and the traffic each one sees.
  Track,     ///< Track progress and the race's bookkeeping: laps, contacts, resets.
  Vehicles,  ///< The cars' own models, their wheel rays included.
  Bullet,    ///< Bullet's step of the world: collision detection, the solver, integration.
  Done,      ///< After the last tick.
};

class TickPhaseTimer {
 public:
  virtual ~TickPhaseTimer() = default;
  /// From now on, until the next call, the race is in `phase`.
  virtual void enter(TickPhase phase) = 0;
};

}  // namespace redline
