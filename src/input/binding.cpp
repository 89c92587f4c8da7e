#include "input/binding.h"

#include <algorithm>
#include <array>

namespace redline {
namespace {

constexpr std::array<std::string_view, static_cast<std::size_t>(Control::kCount)> kNames = {
    "steer_left", "steer_right", "throttle", "brake", "clutch", "handbrake", "gear_up",
    "gear_down", "reverse", "neutral", "camera", "reset_car", "pause", "forward"};

Binding key(std::string code) { return {SourceKind::Key, "keyboard", std::move(code), AxisDirection::Positive, false}; }
Binding button(std::string code) { return {SourceKind::Button, "", std::move(code), AxisDirection::Positive, false}; }
Binding axis(std::string code, AxisDirection d) { return {SourceKind::Axis, "", std::move(code), d, false}; }

}  // namespace

std::string_view controlName(Control control) { return kNames[static_cast<std::size_t>(control)]; }

std::optional<Control> controlFromName(std::string_view name) {
  for (std::size_t i = 0; i < kNames.size(); ++i) {
    if (kNames[i] == name) return static_cast<Control>(i);
  }
  return std::nullopt;
}

std::string bindingText(const Binding& b) {
  std::string text;
  switch (b.kind) {
    case SourceKind::Key: return "key:" + b.code;
    case SourceKind::Button: text = "button:" + b.code; break;
    case SourceKind::Axis:
      text = (b.whole_travel ? "pedal:" : "axis:") + b.code + (b.direction == AxisDirection::Negative ? "-" : "+");
      break;
  }
  if (!b.device.empty()) text += "@" + b.device;
  return text;
}

std::optional<Binding> bindingFromText(std::string_view text) {
  const std::size_t colon = text.find(':');
  if (colon == std::string_view::npos) return std::nullopt;
  const std::string_view kind = text.substr(0, colon);
  std::string_view rest = text.substr(colon + 1);
  if (kind == "key") return rest.empty() ? std::nullopt : std::optional<Binding>(key(std::string(rest)));
  std::string device;
  if (const std::size_t at = rest.find('@'); at != std::string_view::npos) {
    device = std::string(rest.substr(at + 1));
    rest = rest.substr(0, at);
    if (device.empty()) return std::nullopt;
  }
  if (rest.empty()) return std::nullopt;
  Binding b;
  if (kind == "button") {
    b = button(std::string(rest));
  } else if (kind == "axis" || kind == "pedal") {
    const char sign = rest.back();
    if ((sign != '+' && sign != '-') || rest.size() < 2) return std::nullopt;
    b = axis(std::string(rest.substr(0, rest.size() - 1)),
             sign == '-' ? AxisDirection::Negative : AxisDirection::Positive);
    b.whole_travel = kind == "pedal";
  } else {
    return std::nullopt;
  }
  b.device = device;
  return b;
}

void assignBinding(std::vector<ControlBindings>& bindings, Control control, const Binding& source) {
  bool present = false;
  for (ControlBindings& cb : bindings) {
    if (cb.control != control) {
      std::erase(cb.sources, source);
    } else if (std::find(cb.sources.begin(), cb.sources.end(), source) == cb.sources.end()) {
      cb.sources.push_back(source);
      present = true;
    } else {
      present = true;
    }
  }
  if (!present) bindings.push_back({control, {source}});
}

std::vector<ControlBindings> defaultBindings() {
  using D = AxisDirection;
  // Keys by SDL key name (SDL_GetKeyName), buttons and axes by SDL GameController names, so
  // the game client resolves them with SDL_GetKeyFromName / SDL_GameControllerGet*FromString.
  // The keys are the game window's own (README, "Playing"); Tab (tuning), F11 (fullscreen) and
  // V (vsync) are the window's and not rebindable.
  return {
      {Control::SteerLeft, {key("Left"), key("A"), axis("leftx", D::Negative)}},
      {Control::SteerRight, {key("Right"), key("D"), axis("leftx", D::Positive)}},
      {Control::Throttle, {key("Up"), key("W"), axis("righttrigger", D::Positive)}},
      {Control::Brake, {key("Down"), key("S"), axis("lefttrigger", D::Positive)}},
      {Control::Clutch, {key("Left Shift"), button("leftstick")}},
      {Control::Handbrake, {key("Space"), button("b")}},
      {Control::GearUp, {key("E"), key("X"), button("rightshoulder")}},
      {Control::GearDown, {key("Q"), key("Z"), button("leftshoulder")}},
      {Control::Reverse, {key("R"), button("x")}},
      {Control::Forward, {key("F"), button("dpup")}},
      {Control::Neutral, {key("N"), button("dpdown")}},
      {Control::Camera, {key("C"), button("y")}},
      {Control::ResetCar, {key("Backspace"), button("back")}},
      {Control::Pause, {key("Escape"), button("start")}},
  };
}

}  // namespace redline
