#pragma once
// The flags every command takes (shared/CLI.md, "Common flags").

#include <cstdint>
#include <string>

namespace redline {

struct CommonOptions {
  std::string car = "audi_r8";  ///< --car NAME|PATH
  std::string track;            ///< --track NAME|PATH (tracks arrive with the track issue)
  std::string model = "sim";    ///< --model
  std::uint64_t seed = 0;       ///< --seed
  bool json = false;            ///< --json
};

/// Exit codes of shared/CLI.md.
inline constexpr int kExitOk = 0;
inline constexpr int kExitRuntime = 1;
inline constexpr int kExitBadInput = 2;

}  // namespace redline
