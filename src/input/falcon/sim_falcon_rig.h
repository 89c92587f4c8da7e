#pragma once
// The simulated Falcon as a player's device (`--feedback falcon-sim`, `[feedback] device =
// "falcon-sim"`): a SimFalcon with its firmware in, the port onto it, the driver, and a hand
// that homes it (homingHandPath) and then holds the grip at rest at the centre, so the force
// the game sends is felt as the grip giving against the hand.
//   Headless (drive): run(dt) runs the device cycles that fall in dt of the device's time,
//   1 kHz exactly, on the caller's thread: the same every run.
//   Real time (play): start() runs the driver's own 1 kHz thread, and the hand follows its path
//   packet by packet in the device's time (SimFalcon::holdHandOnHomingPath), not by the wall
//   clock: a starved thread homes later in wall time but after the same device cycles. (A hand
//   moved by the wall clock once a frame swept out and back before a starved thread's few
//   packets had moved the grip, and the Falcon never homed.)

#include "input/falcon/falcon_driver.h"
#include "input/falcon/sim_falcon.h"

namespace redline::falcon {

class SimFalconRig {
 public:
  explicit SimFalconRig(FalconDriverSettings driver = {});
  [[nodiscard]] FalconDriver& driver() { return driver_; }
  [[nodiscard]] SimFalcon& falcon() { return sim_; }
  void run(double dt_s);
  void start();
  /// The motors' force on the grip now, in Haptic3Device's frame (z forward), N.
  [[nodiscard]] Vec3 motorForce() const;

 private:
  static SimFalconSettings loaded();
  SimFalcon sim_;
  FalconDriver driver_;
  double t_s_ = 0;
  long cycles_ = 0;
};

}  // namespace redline::falcon
