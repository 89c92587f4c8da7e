#include "app/settings/settings_file.h"

#include <cstdlib>
#include <optional>
#include <set>
#include <sstream>
#include <system_error>

#include <toml++/toml.h>

#include "assets/records/atomic_write.h"
#include "assets/records/driver_name.h"
#include "assets/toml_table_reader.h"
#include "assets/xdg_paths.h"

namespace redline {
namespace {

int lineOf(const toml::node& node) { return static_cast<int>(node.source().begin.line); }

// Reads the optional keys of one table into settings fields: a key that is absent keeps the
// field's default silently; a present key of the wrong type or out of range keeps the default
// and adds a warning naming file:line, the key and what was expected; an unknown key is
// warned about (a typo would otherwise be silently ignored).
class Reader {
 public:
  Reader(const toml::table* table, std::string prefix, const std::string& path, std::vector<std::string>& warnings)
      : table_(table), prefix_(std::move(prefix)), path_(path), warnings_(warnings) {}
  ~Reader() {
    if (table_ == nullptr) return;
    for (const auto& [key, node] : *table_) {
      if (used_.count(std::string(key.str())) == 0) {
        warnings_.push_back(path_ + ":" + std::to_string(lineOf(node)) + ": key '" + keyPath(key.str()) +
                            "': not a setting; ignored");
      }
    }
  }
  Reader(const Reader&) = delete;
  Reader& operator=(const Reader&) = delete;

  void number(std::string_view key, Bounds bounds, std::string_view unit, double& field) {
    const toml::node* node = find(key);
    if (node == nullptr) return;
    std::optional<double> v;
    if (node->is_floating_point()) v = node->as_floating_point()->get();
    if (node->is_integer()) v = static_cast<double>(node->as_integer()->get());
    if (v && bounds.contains(*v)) {
      field = *v;
    } else {
      bad(*node, key, bounds.describe(unit));
    }
  }
  void integer(std::string_view key, int lo, int hi, int& field) {
    const toml::node* node = find(key);
    if (node == nullptr) return;
    if (node->is_integer() && node->as_integer()->get() >= lo && node->as_integer()->get() <= hi) {
      field = static_cast<int>(node->as_integer()->get());
    } else {
      bad(*node, key, "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    }
  }
  void boolean(std::string_view key, bool& field) {
    const toml::node* node = find(key);
    if (node == nullptr) return;
    if (node->is_boolean()) {
      field = node->as_boolean()->get();
    } else {
      bad(*node, key, "true or false");
    }
  }
  /// A string, checked by `accept` (which returns false to refuse it).
  template <class Accept>
  void string(std::string_view key, const std::string& expected, Accept accept) {
    const toml::node* node = find(key);
    if (node == nullptr) return;
    if (!node->is_string() || !accept(node->as_string()->get())) bad(*node, key, expected);
  }
  /// A sub-table, or null (absent, or warned about when not a table).
  const toml::table* table(std::string_view key) {
    const toml::node* node = find(key);
    if (node == nullptr) return nullptr;
    if (!node->is_table()) {
      bad(*node, key, "a table");
      return nullptr;
    }
    return node->as_table();
  }
  /// Every key of the table, marked as read (for tables keyed by name, like the bindings).
  const toml::table* all() {
    if (table_ != nullptr) {
      for (const auto& [key, node] : *table_) used_.insert(std::string(key.str()));
    }
    return table_;
  }
  [[nodiscard]] std::string keyPath(std::string_view key) const {
    return prefix_.empty() ? std::string(key) : prefix_ + "." + std::string(key);
  }
  void bad(const toml::node& node, std::string_view key, const std::string& expected) {
    std::ostringstream got;
    if (node.is_floating_point()) {
      got.precision(10);  // 0.95, not toml++'s 0.94999999999999996.
      got << node.as_floating_point()->get();
    } else {
      node.visit([&got](const auto& value) { got << value; });
    }
    warn(lineOf(node), std::string(key), expected, got.str());
  }

 private:
  const toml::node* find(std::string_view key) {
    used_.insert(std::string(key));
    return table_ != nullptr ? table_->get(key) : nullptr;
  }
  void warn(int line, const std::string& key, const std::string& expected, const std::string& got) {
    std::string w = path_ + ":" + std::to_string(line) + ": key '" + keyPath(key) + "': expected " + expected;
    if (!got.empty()) w += ", got " + got;
    warnings_.push_back(w + "; using the default");
  }

  const toml::table* table_;
  std::string prefix_;
  const std::string& path_;
  std::vector<std::string>& warnings_;
  std::set<std::string> used_;
};

void readAxis(Reader& parent, std::string_view key, AxisSettings& axis, const std::string& path,
              std::vector<std::string>& warnings) {
  Reader r(parent.table(key), parent.keyPath(key), path, warnings);
  r.number("deadzone", Bounds::closed(0, 0.9), "fraction of travel", axis.deadzone);
  r.number("saturation", Bounds::openClosed(axis.deadzone, 1), "fraction of travel", axis.saturation);
  r.number("gamma", Bounds::closed(0.2, 5), "", axis.gamma);
  r.boolean("inverted", axis.inverted);
}

void readBindings(Reader& controls, ControlSettings& c, const std::string& path, std::vector<std::string>& warnings) {
  Reader r(controls.table("bindings"), controls.keyPath("bindings"), path, warnings);
  const toml::table* t = r.all();
  if (t == nullptr) return;
  for (const auto& [key, node] : *t) {
    const std::optional<Control> control = controlFromName(key.str());
    if (!control) {
      r.bad(node, key.str(), "a control (steer_left, throttle, gear_up, ...)");
      continue;
    }
    std::vector<Binding> sources;
    bool ok = node.is_array();
    if (ok) {
      for (const toml::node& item : *node.as_array()) {
        const std::optional<Binding> b = item.is_string() ? bindingFromText(item.as_string()->get()) : std::nullopt;
        if (!b) {
          ok = false;
          break;
        }
        sources.push_back(*b);
      }
    }
    if (!ok) {
      r.bad(node, key.str(), "an array of bindings like \"key:Left\", \"button:a\", \"axis:leftx-\"");
      continue;
    }
    for (ControlBindings& cb : c.bindings) {
      if (cb.control == *control) cb.sources = sources;
    }
  }
}

Settings readSettings(const toml::table& root, const std::string& path, std::vector<std::string>& warnings) {
  Settings s;
  Reader top(&root, "", path, warnings);
  {
    Reader d(top.table("display"), "display", path, warnings);
    d.integer("width", 320, 16384, s.display.width_px);
    d.integer("height", 200, 16384, s.display.height_px);
    d.boolean("fullscreen", s.display.fullscreen);
    d.boolean("vsync", s.display.vsync);
    d.integer("frame_cap_hz", 0, 1000, s.display.frame_cap_hz);
  }
  {
    Reader c(top.table("controls"), "controls", path, warnings);
    readAxis(c, "steer_axis", s.controls.steer_axis, path, warnings);
    readAxis(c, "throttle_axis", s.controls.throttle_axis, path, warnings);
    readAxis(c, "brake_axis", s.controls.brake_axis, path, warnings);
    readAxis(c, "clutch_axis", s.controls.clutch_axis, path, warnings);
    {
      Reader k(c.table("keyboard"), "controls.keyboard", path, warnings);
      const Bounds rate = Bounds::openClosed(0, 100);
      k.number("steer_rate_per_s", rate, "1/s", s.controls.keyboard.steer_rate_per_s);
      k.number("steer_return_per_s", rate, "1/s", s.controls.keyboard.steer_return_per_s);
      k.number("pedal_rate_per_s", rate, "1/s", s.controls.keyboard.pedal_rate_per_s);
      k.number("pedal_release_per_s", rate, "1/s", s.controls.keyboard.pedal_release_per_s);
    }
    readBindings(c, s.controls, path, warnings);
  }
  {
    Reader f(top.table("feedback"), "feedback", path, warnings);
    const Bounds unit = Bounds::closed(0, 1);
    f.number("gain", Bounds::closed(0, 2), "", s.feedback.gain);
    f.number("lateral", unit, "", s.feedback.lateral_strength);
    f.number("aligning", unit, "", s.feedback.aligning_strength);
    f.number("throttle", unit, "", s.feedback.throttle_strength);
    f.number("collision", unit, "", s.feedback.collision_strength);
    f.number("rumble", unit, "", s.feedback.rumble_strength);
    f.string("device", "\"auto\", \"wheel\", \"rumble\" or \"none\"", [&](const std::string& v) {
      const std::optional<FeedbackDevice> d = feedbackDeviceFromName(v);
      if (d) s.feedback_device = *d;
      return d.has_value();
    });
  }
  {
    Reader a(top.table("audio"), "audio", path, warnings);
    const Bounds unit = Bounds::closed(0, 1);
    a.number("master", unit, "", s.audio.master);
    a.number("engine", unit, "", s.audio.engine);
    a.number("tires", unit, "", s.audio.tires);
    a.number("wind", unit, "", s.audio.wind);
    a.number("effects", unit, "", s.audio.effects);
  }
  top.string("units", "\"kmh\" or \"mph\"", [&](const std::string& v) {
    if (v != "kmh" && v != "mph") return false;
    s.units = v == "mph" ? SpeedUnits::Mph : SpeedUnits::Kmh;
    return true;
  });
  top.string("driver_name", "1 to 32 printable characters, no space at either end", [&](const std::string& v) {
    if (!validDriverName(v)) return false;
    s.driver_name = v;
    return true;
  });
  return s;
}

// toml++ quotes strings with TOML escapes when it prints a value.
std::string quoted(const std::string& s) {
  std::ostringstream out;
  out << toml::value<std::string>(s);
  return out.str();
}

void writeAxis(std::ostringstream& o, const char* name, const AxisSettings& a) {
  o << "\n[controls." << name << "]\ndeadzone = " << a.deadzone << "\nsaturation = " << a.saturation
    << "\ngamma = " << a.gamma << "\ninverted = " << (a.inverted ? "true" : "false") << '\n';
}

// The first path of .bak, .bak.1, .bak.2, ... that does not exist, so an older backup is kept.
std::filesystem::path freeBackupPath(const std::filesystem::path& path) {
  std::error_code ec;
  std::filesystem::path bak = path.string() + ".bak";
  for (int i = 1; std::filesystem::exists(bak, ec); ++i) bak = path.string() + ".bak." + std::to_string(i);
  return bak;
}

}  // namespace

std::filesystem::path defaultSettingsPath() {
  const std::filesystem::path dir = xdgRedlineDir(XdgBase::Config);
  return dir.empty() ? dir : dir / "settings.toml";
}

LoadedSettings parseSettings(const std::string& text, const std::string& path) {
  LoadedSettings out;
  toml::table root;
  if (const std::optional<Error> e = parseToml(text, path, root)) {
    out.warnings.push_back(e->message() + "; using the default settings");
    return out;
  }
  out.settings = readSettings(root, path, out.warnings);
  return out;
}

LoadedSettings loadSettings(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return {};
  const Result<std::string> text = readWholeFile(path, "a settings file");
  if (!text) return {Settings{}, {text.error().message() + "; using the default settings"}};
  toml::table root;
  if (const std::optional<Error> e = parseToml(text.value(), path.string(), root)) {
    // Not TOML: keep the player's bytes beside it, and start from the defaults.
    const std::filesystem::path bak = freeBackupPath(path);
    std::filesystem::rename(path, bak, ec);
    const std::string where = ec ? "could not be moved aside (" + ec.message() + ")" : "moved to " + bak.string();
    return {Settings{}, {e->message() + "; the file was " + where + " and the default settings are used"}};
  }
  LoadedSettings out;
  out.settings = readSettings(root, path.string(), out.warnings);
  return out;
}

std::string settingsToml(const Settings& s) {
  std::ostringstream o;
  o.precision(17);  // Doubles round-trip exactly.
  o << "# Redline settings. Written by the game; edits are kept. See README, \"Controls\".\n";
  o << "units = \"" << (s.units == SpeedUnits::Mph ? "mph" : "kmh") << "\"\n";
  if (!s.driver_name.empty()) o << "driver_name = " << quoted(s.driver_name) << '\n';
  const DisplaySettings& d = s.display;
  o << "\n[display]\nwidth = " << d.width_px << "\nheight = " << d.height_px
    << "\nfullscreen = " << (d.fullscreen ? "true" : "false") << "\nvsync = " << (d.vsync ? "true" : "false")
    << "\nframe_cap_hz = " << d.frame_cap_hz << '\n';
  writeAxis(o, "steer_axis", s.controls.steer_axis);
  writeAxis(o, "throttle_axis", s.controls.throttle_axis);
  writeAxis(o, "brake_axis", s.controls.brake_axis);
  writeAxis(o, "clutch_axis", s.controls.clutch_axis);
  const KeyboardRampSettings& k = s.controls.keyboard;
  o << "\n[controls.keyboard]\nsteer_rate_per_s = " << k.steer_rate_per_s << "\nsteer_return_per_s = "
    << k.steer_return_per_s << "\npedal_rate_per_s = " << k.pedal_rate_per_s
    << "\npedal_release_per_s = " << k.pedal_release_per_s << '\n';
  o << "\n[controls.bindings]\n";
  for (const ControlBindings& cb : s.controls.bindings) {
    o << controlName(cb.control) << " = [";
    for (std::size_t i = 0; i < cb.sources.size(); ++i) o << (i ? ", " : "") << quoted(bindingText(cb.sources[i]));
    o << "]\n";
  }
  const FeedbackSettings& f = s.feedback;
  o << "\n[feedback]\ngain = " << f.gain << "\nlateral = " << f.lateral_strength << "\naligning = "
    << f.aligning_strength << "\nthrottle = " << f.throttle_strength << "\ncollision = " << f.collision_strength
    << "\nrumble = " << f.rumble_strength << "\ndevice = \"" << feedbackDeviceName(s.feedback_device) << "\"\n";
  const SoundSettings& a = s.audio;
  o << "\n[audio]\nmaster = " << a.master << "\nengine = " << a.engine << "\ntires = " << a.tires
    << "\nwind = " << a.wind << "\neffects = " << a.effects << '\n';
  return o.str();
}

Result<bool> saveSettings(const std::filesystem::path& path, const Settings& settings) {
  std::error_code ec;
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path(), ec);
  if (ec) return Error{path.string(), 0, "settings", "a writable settings folder", ec.message()};
  return writeFileAtomically(path, settingsToml(settings), "settings");
}

}  // namespace redline
