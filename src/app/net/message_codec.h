#pragma once
// The LAN race's messages to bytes and back (race_messages.h). decodeMessage() takes bytes from
// anyone on the network: it checks every size, range, count and name and refuses the message
// whole, with an Error naming the field and what was expected.

#include <cstdint>
#include <span>
#include <vector>

#include "app/net/race_messages.h"
#include "core/error.h"

namespace redline::net {

std::vector<std::uint8_t> encodeMessage(const Message& message);

/// A race message (types 0x01-0x3F). A leaderboard type (0x40-0x4F) is refused here: the
/// server hands those to its leaderboard hook before decoding.
/// `input` as the server will have it: through the codec's quantisation (steer to 1/32767,
/// pedals to 1/65535). The window client predicts its car from this, not from its own floats.
DriverInput asSent(const DriverInput& input);

Result<Message> decodeMessage(std::span<const std::uint8_t> bytes);

/// A stock car name: 1..kMaxCarBytes of [a-z0-9_-].
bool validCarName(const std::string& name);

}  // namespace redline::net
