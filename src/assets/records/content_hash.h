#pragma once
// A 64-bit FNV-1a hash of a file's bytes: what identifies a car setup on the leaderboard and a
// track spec in a replay. Byte for byte, so an edited comment counts as a different setup; that
// errs on the side of never calling a modified car stock.

#include <cstdint>
#include <string_view>

namespace redline {

std::uint64_t contentHash(std::string_view bytes);

}  // namespace redline
