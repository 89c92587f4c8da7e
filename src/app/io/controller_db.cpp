#include "app/io/controller_db.h"

#include <SDL.h>

#include "assets/io/regular_file.h"

namespace redline {

int countMappingLines(std::string_view text) {
  int count = 0;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(start, end - start);
    start = end + 1;
    while (!line.empty() && (line.front() == ' ' || line.front() == '\t')) line.remove_prefix(1);
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.remove_suffix(1);
    if (line.empty() || line.front() == '#') continue;
    const std::size_t platform = line.find("platform:");
    if (platform != std::string_view::npos && line.substr(platform + 9, 5) != "Linux") continue;
    ++count;
  }
  return count;
}

std::optional<std::string> loadControllerMappings(const std::filesystem::path& path) {
  // Read once, as a regular file (SDL's own file reader would block on a FIFO), and handed to
  // SDL from memory.
  const Result<std::string> text = readWholeFile(path, "controller mappings (gamecontrollerdb.txt)");
  if (!text) return text.error().message() + "; using SDL's built-in mappings only";
  const int expected = countMappingLines(text.value());
  SDL_RWops* rw = SDL_RWFromConstMem(text.value().data(), static_cast<int>(text.value().size()));
  const int added = rw != nullptr ? SDL_GameControllerAddMappingsFromRW(rw, 1) : -1;
  if (added < 0) return path.string() + ": controller mappings not read (" + SDL_GetError() + ")";
  if (added < expected) {
    return path.string() + ": SDL took " + std::to_string(added) + " of its " + std::to_string(expected) +
           " mappings; the others were not valid mapping lines";
  }
  return std::nullopt;
}

}  // namespace redline
