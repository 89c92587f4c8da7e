#pragma once
// One car of the server's field as a snapshot carries it (race_messages.h's CarSnapshot): its
// pose, velocities, engine and gear, its standing in race control. The race server sends these;
// the tests build the server's view of a car with the same function.

#include <cstddef>

#include "app/net/race_messages.h"

namespace redline {
class RaceField;
}

namespace redline::net {

CarSnapshot carSnapshotOf(const RaceField& field, std::size_t car, bool ai);

}  // namespace redline::net
