#pragma once
// Several devices may drive at once (a wheel with a pad's buttons for gears, the keyboard as a
// fallback). Their inputs become one DriverInput: for each analog control the device pushing
// it furthest wins (largest |value|; the first on a tie), so an idle device at rest never
// cancels an active one the way a sum of a left and a right could; buttons are OR-ed and the
// first gear request in device order is taken.

#include <span>

#include "sim/driver_input.h"

namespace redline {

DriverInput combineInputs(std::span<const DriverInput> devices);

}  // namespace redline
