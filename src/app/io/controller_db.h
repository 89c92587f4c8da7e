#pragma once
// data/gamecontrollerdb.txt: extra SDL GameController mappings, one a line, loaded at start-up
// with SDL_GameControllerAddMappingsFromFile. A missing or unreadable file, or lines SDL cannot
// read, are a warning; SDL's built-in mappings still apply. Needs SDL_INIT_GAMECONTROLLER.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace redline {

/// Lines of `text` SDL would take as mappings on this platform: not blank, not a '#' comment,
/// and with no "platform:" field or "platform:Linux".
int countMappingLines(std::string_view text);

/// Adds the file's mappings to SDL. Returns a warning (one line, naming the file) when the file
/// is missing or unreadable or SDL took fewer mappings than it holds; nullopt when all loaded.
std::optional<std::string> loadControllerMappings(const std::filesystem::path& path);

}  // namespace redline
