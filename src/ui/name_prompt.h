#pragma once
// The driver-name prompt the game opens at the start when no name is known (no --name, none in
// settings.toml): the lap records are stored under it. Needs a current ImGui frame.

#include <optional>
#include <string>

namespace redline {

class NamePrompt {
 public:
  /// Draws the prompt; returns the name the first frame a valid one is entered.
  std::optional<std::string> draw();

 private:
  char buffer_[64] = {};
  std::string error_;
};

}  // namespace redline
