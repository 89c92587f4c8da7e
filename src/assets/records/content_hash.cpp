#include "assets/records/content_hash.h"

namespace redline {

std::uint64_t contentHash(std::string_view bytes) {
  // FNV-1a 64-bit offset basis and prime (Fowler, Noll, Vo), as core/state_hash uses.
  std::uint64_t hash = 0xcbf29ce484222325ULL;
  for (const char c : bytes) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 0x100000001b3ULL;
  }
  return hash;
}

}  // namespace redline
