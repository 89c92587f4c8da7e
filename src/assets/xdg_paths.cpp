#include "assets/xdg_paths.h"

#include <cstdlib>

namespace redline {

std::filesystem::path xdgRedlineDir(XdgBase base) {
  const char* variable = base == XdgBase::Config ? "XDG_CONFIG_HOME" : "XDG_DATA_HOME";
  if (const char* xdg = std::getenv(variable); xdg != nullptr && std::filesystem::path(xdg).is_absolute()) {
    return std::filesystem::path(xdg) / "redline";
  }
  if (const char* home = std::getenv("HOME"); home != nullptr && *home != '\0') {
    const std::filesystem::path fallback = base == XdgBase::Config ? ".config" : ".local/share";
    return std::filesystem::path(home) / fallback / "redline";
  }
  return {};
}

}  // namespace redline
