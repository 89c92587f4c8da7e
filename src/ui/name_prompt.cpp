#include "ui/name_prompt.h"

#include <imgui.h>

#include "assets/records/driver_name.h"

namespace redline {

std::optional<std::string> NamePrompt::draw() {
  const ImVec2 screen = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos({screen.x / 2, screen.y / 2}, ImGuiCond_Always, {0.5f, 0.5f});
  ImGui::Begin("Driver", nullptr, ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoCollapse);
  ImGui::TextUnformatted("Your name for the lap records:");
  if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
  const bool entered = ImGui::InputText("##name", buffer_, sizeof buffer_, ImGuiInputTextFlags_EnterReturnsTrue);
  const bool clicked = ImGui::Button("Drive (Enter)", {200, 0});
  if (!error_.empty()) ImGui::TextColored({1.0f, 0.4f, 0.3f, 1.0f}, "%s", error_.c_str());
  ImGui::End();
  if (!entered && !clicked) return std::nullopt;
  const Result<std::string> name = validDriverName(buffer_);
  if (!name) {
    error_ = "Expected " + name.error().expected;
    return std::nullopt;
  }
  return name.value();
}

}  // namespace redline
