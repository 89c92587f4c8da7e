#pragma once
// Every key of settings.toml, once: its table, its name, its type and bounds, and the Settings
// field it holds. settings_file.cpp reads and writes through this one list, so a key cannot be
// read under one name and written under another, written and never read, or bounded on reading
// and not on writing.

#include <functional>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "app/settings/settings.h"
#include "assets/toml_table_reader.h"

namespace redline {

/// A number in bounds that may depend on a key read before it (an axis's saturation lies above
/// its deadzone).
struct NumberKey {
  std::function<Bounds(const Settings&)> bounds;
  std::string unit;  ///< For the warning: "a number in [0, 0.9] (fraction of travel)".
  std::function<double&(Settings&)> field;
  /// One value taken besides the bounds (display.render_scale's 0, "the preset's"); the unit's
  /// text says what it means.
  std::optional<double> also = std::nullopt;
};

struct IntegerKey {
  int min = 0, max = 0;
  std::function<int&(Settings&)> field;
};

struct BooleanKey {
  std::function<bool&(Settings&)> field;
};

/// A string its own functions parse and print: an enum's names, the driver's name.
struct TextKey {
  std::string expected;                                       ///< For the warning.
  std::function<bool(const std::string&, Settings&)> parse;   ///< False: refused, default kept.
  std::function<std::string(const Settings&)> print;
  bool omitted_when_empty = false;                            ///< Not written while empty.
};

/// A bindings table: one key per control (named by controlName), each an array of binding
/// texts ("key:Left", "axis:leftx-@GUID"): [controls.bindings], and split screen's keyboard
/// halves [split.player1] and [split.player2] (input/split_controls.h).
struct BindingsKey {
  std::vector<ControlBindings>& (*field)(Settings&) = [](Settings& s) -> std::vector<ControlBindings>& {
    return s.controls.bindings;
  };
};

struct SettingKey {
  std::string table;  ///< "" (the top level), "display", "controls.steer_axis", ...
  std::string name;   ///< Empty for BindingsKey, whose keys are the controls' names.
  std::variant<NumberKey, IntegerKey, BooleanKey, TextKey, BindingsKey> type;
};

/// In the order they are written (the top-level keys first, as TOML needs) and read (a key
/// before those whose bounds depend on it).
const std::vector<SettingKey>& settingKeys();

}  // namespace redline
