#pragma once
// The XDG base directories (freedesktop.org's Base Directory Specification), looked up in one
// place for every file the game keeps: settings.toml under the config home, the lap records,
// ghosts and replays under the data home.

#include <filesystem>

namespace redline {

enum class XdgBase {
  Config,  ///< $XDG_CONFIG_HOME, else $HOME/.config.
  Data,    ///< $XDG_DATA_HOME, else $HOME/.local/share.
};

/// The base directory's Redline folder: <base>/redline. The spec: "If an implementation
/// encounters a relative path in any of these variables it should consider the path invalid
/// and ignore it", so a relative (or empty) XDG_* value falls back to $HOME as if unset. Empty
/// when neither gives an answer ($HOME unset or empty).
std::filesystem::path xdgRedlineDir(XdgBase base);

}  // namespace redline
