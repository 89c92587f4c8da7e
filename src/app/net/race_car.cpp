#include "app/net/race_car.h"

namespace redline::net {

CarSettings raceCarFor(const CarSettings& car, bool person, const AiDriverSettings& ai) {
  CarSettings own = car;
  own.gearbox.shift_map = true;  // The server races the sim model only.
  if (!person && ai.chooses_gear) own.gearbox.mode = ShiftMode::Manual;
  return own;
}

}  // namespace redline::net
