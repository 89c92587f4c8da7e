// Fuzzes the player's settings reader (app/settings/settings_file.h) on TOML held in memory.
// Reading never fails: every problem is a warning, and what is kept must be a valid setting.
#include <cstddef>
#include <cstdint>
#include <string>

#include "app/settings/settings_file.h"
#include "fuzz_support.h"

using namespace redline;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const LoadedSettings loaded = parseSettings(std::string(fuzz::asText(data, size)), "fuzz/settings.toml");
  for (const std::string& w : loaded.warnings) fuzz::checkOneLine(w);
  // What was kept is what the game writes back; written and read again it must give no warning
  // and the same file, or the game would warn about (or drift from) its own settings.
  const std::string written = settingsToml(loaded.settings);
  const LoadedSettings again = parseSettings(written, "fuzz/written.toml");
  if (!again.warnings.empty()) fuzz::fail("the settings written read back without warnings", again.warnings.front());
  fuzz::check(settingsToml(again.settings) == written, "the settings round-trip");
  return 0;
}
