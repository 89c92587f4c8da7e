#pragma once
// What a control is bound to: a key, a controller button, or one direction of a controller
// axis. Devices are named by kind and by the SDL GUID string (stable across plugs), so a
// binding survives a restart; the defaults below are the ones README's "Controls" lists.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace redline {

enum class Control : std::uint8_t {
  SteerLeft, SteerRight, Throttle, Brake, Clutch, Handbrake, GearUp, GearDown, Reverse,
  Neutral, Camera, ResetCar, Pause, Forward, kCount
};

enum class SourceKind : std::uint8_t { Key, Button, Axis };

/// Axis direction: an axis bound to SteerLeft moves negative, to Throttle usually positive.
enum class AxisDirection : std::int8_t { Negative = -1, Positive = 1 };

struct Binding {
  SourceKind kind = SourceKind::Key;
  std::string device;   ///< "keyboard", or a controller's GUID ("" = any controller).
  std::string code;     ///< Key name ("Left", "W"), button ("a", "rightshoulder") or axis ("leftx").
  AxisDirection direction = AxisDirection::Positive;  ///< Axes only.
  /// Axes only: the axis's whole travel counts (−1..1 read as 0..1 in `direction`), for a pedal
  /// that rests at one end of a raw axis; otherwise only the half from 0 in `direction`.
  bool whole_travel = false;
  friend bool operator==(const Binding&, const Binding&) = default;
};

struct ControlBindings {
  Control control = Control::SteerLeft;
  std::vector<Binding> sources;  ///< Any of them drives the control.
};

/// The settings-file name of a control ("steer_left") and back.
std::string_view controlName(Control control);
std::optional<Control> controlFromName(std::string_view name);

/// "key:Left", "button:a", "axis:lefttrigger+", "axis:leftx-", "pedal:axis2-" (whole travel)
/// and back (device: "keyboard" for keys, "" for buttons and axes of any controller; a GUID
/// may follow after '@').
std::string bindingText(const Binding& binding);
std::optional<Binding> bindingFromText(std::string_view text);

/// Adds `source` to `control`'s bindings (once) and takes it from every other control, so one
/// key or axis never drives two controls (the rebind screen's rule).
void assignBinding(std::vector<ControlBindings>& bindings, Control control, const Binding& source);

/// Keyboard and gamepad defaults for every control (README, "Playing"): the game window's keys.
std::vector<ControlBindings> defaultBindings();

}  // namespace redline
