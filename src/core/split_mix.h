#pragma once
// SplitMix64 (Steele, Lea and Flood 2014): a tiny, fully specified generator, so that a seed gives
// the same numbers on every platform (the standard library's distributions are not portable).
// For procedural content (the city), never for the simulation, which is deterministic without one.

#include <cstdint>

namespace redline {

class SplitMix {
 public:
  explicit SplitMix(std::uint64_t seed) : state_(seed) {}

  std::uint64_t next() {
    state_ += 0x9e3779b97f4a7c15ULL;
    std::uint64_t z = state_;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  /// Uniform in [lo, hi): the top 53 bits as a double's mantissa.
  double uniform(double lo, double hi) {
    return lo + (hi - lo) * static_cast<double>(next() >> 11) / static_cast<double>(1ULL << 53);
  }

 private:
  std::uint64_t state_;
};

}  // namespace redline
