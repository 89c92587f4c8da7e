#include "app/settings/settings_file.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <optional>
#include <set>
#include <sstream>
#include <system_error>
#include <type_traits>
#include <variant>

#include <toml++/toml.h>

#include "app/settings/settings_keys.h"
#include "assets/io/regular_file.h"
#include "assets/records/atomic_write.h"
#include "assets/toml_table_reader.h"
#include "assets/xdg_paths.h"
#include "core/utf8.h"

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
        // Through printableOneLine: a key may hold a newline or bytes that are not UTF-8.
        warnings_.push_back(printableOneLine(path_, 4096) + ":" + std::to_string(lineOf(node)) + ": key '" +
                            printableOneLine(keyPath(key.str()), 4096) + "': not a setting; ignored");
      }
    }
  }
  Reader(const Reader&) = delete;
  Reader& operator=(const Reader&) = delete;

  void number(std::string_view key, Bounds bounds, std::string_view unit, double& field,
              std::optional<double> also = std::nullopt) {
    const toml::node* node = find(key);
    if (node == nullptr) return;
    std::optional<double> v;
    if (node->is_floating_point()) v = node->as_floating_point()->get();
    if (node->is_integer()) v = static_cast<double>(node->as_integer()->get());
    if (v && (bounds.contains(*v) || (also && *v == *also))) {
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
    // Error::message makes it one line: a value echoed back (an array of forty numbers, a long
    // string) is printed the way toml++ formats it, over many lines.
    warnings_.push_back(Error{path_, line, keyPath(key), expected, got}.message() + "; using the default");
  }

  const toml::table* table_;
  std::string prefix_;
  const std::string& path_;
  std::vector<std::string>& warnings_;
  std::set<std::string> used_;
};

// [controls.bindings]: every key is a control's name; each is read on its own, so one bad
// binding keeps only its control's default.
void readBindings(Reader& r, std::vector<ControlBindings>& bindings) {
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
    for (ControlBindings& cb : bindings) {
      if (cb.control == *control) cb.sources = sources;
    }
  }
}

void readKey(Reader& r, const SettingKey& key, Settings& s) {
  const std::string_view name = key.name;
  std::visit(
      [&](const auto& type) {
        using Type = std::decay_t<decltype(type)>;
        if constexpr (std::is_same_v<Type, NumberKey>) {
          r.number(name, type.bounds(s), type.unit, type.field(s), type.also);
        } else if constexpr (std::is_same_v<Type, IntegerKey>) {
          r.integer(name, type.min, type.max, type.field(s));
        } else if constexpr (std::is_same_v<Type, BooleanKey>) {
          r.boolean(name, type.field(s));
        } else if constexpr (std::is_same_v<Type, TextKey>) {
          r.string(name, type.expected, [&](const std::string& v) { return type.parse(v, s); });
        } else {
          readBindings(r, type.field(s));
        }
      },
      key.type);
}

// The table's tables nest: "controls.steer_axis" is [controls]'s "steer_axis". The tables
// directly inside `table` ("controls" for "" and "controls.keyboard"), each once, in the order
// settingKeys() first names them.
std::vector<std::string> childTables(const std::string& table) {
  std::vector<std::string> children;
  const std::string prefix = table.empty() ? "" : table + ".";
  for (const SettingKey& key : settingKeys()) {
    if (key.table.size() <= prefix.size() || key.table.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string rest = key.table.substr(prefix.size());
    const std::string child = rest.substr(0, rest.find('.'));
    if (std::find(children.begin(), children.end(), child) == children.end()) children.push_back(child);
  }
  return children;
}

// Reads `table`'s keys, then its tables, each under its own Reader (which warns about the keys
// in it that are not settings).
void readTable(Reader& r, const std::string& table, Settings& s, const std::string& path,
               std::vector<std::string>& warnings) {
  for (const SettingKey& key : settingKeys()) {
    if (key.table == table) readKey(r, key, s);
  }
  for (const std::string& child : childTables(table)) {
    Reader sub(r.table(child), r.keyPath(child), path, warnings);
    readTable(sub, table.empty() ? child : table + "." + child, s, path, warnings);
  }
}

Settings readSettings(const toml::table& root, const std::string& path, std::vector<std::string>& warnings) {
  Settings s;
  Reader top(&root, "", path, warnings);
  readTable(top, "", s, path, warnings);
  return s;
}

// toml++ quotes strings with TOML escapes when it prints a value.
std::string quoted(const std::string& s) {
  std::ostringstream out;
  out << toml::value<std::string>(s);
  return out.str();
}

// The shortest text that reads back as the same double (0.03, not 0.029999999999999999), as
// a TOML float: "1.0", not the integer "1".
std::string floatText(double v) {
  char text[32];
  const std::to_chars_result r = std::to_chars(text, text + sizeof text, v);
  std::string out(text, r.ptr);
  if (out.find_first_of(".e") == std::string::npos && std::isfinite(v)) out += ".0";
  return out;
}

void writeKey(std::ostringstream& o, const SettingKey& key, const Settings& s) {
  // The table's accessors serve the reader too, so they take a Settings they may change; the
  // writer only reads through them.
  Settings& fields = const_cast<Settings&>(s);
  std::visit(
      [&](const auto& type) {
        using Type = std::decay_t<decltype(type)>;
        if constexpr (std::is_same_v<Type, NumberKey>) {
          o << key.name << " = " << floatText(type.field(fields)) << '\n';
        } else if constexpr (std::is_same_v<Type, IntegerKey>) {
          o << key.name << " = " << type.field(fields) << '\n';
        } else if constexpr (std::is_same_v<Type, BooleanKey>) {
          o << key.name << " = " << (type.field(fields) ? "true" : "false") << '\n';
        } else if constexpr (std::is_same_v<Type, TextKey>) {
          const std::string text = type.print(s);
          if (!text.empty() || !type.omitted_when_empty) o << key.name << " = " << quoted(text) << '\n';
        } else {
          for (const ControlBindings& cb : type.field(fields)) {
            o << controlName(cb.control) << " = [";
            for (std::size_t i = 0; i < cb.sources.size(); ++i) o << (i ? ", " : "") << quoted(bindingText(cb.sources[i]));
            o << "]\n";
          }
        }
      },
      key.type);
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
  o << "# Redline settings. Written by the game; edits are kept. See README, \"Controls\".\n";
  std::string table;  // The top level's keys come first in settingKeys(), before any [table].
  for (const SettingKey& key : settingKeys()) {
    if (key.table != table) {
      table = key.table;
      o << "\n[" << table << "]\n";
    }
    writeKey(o, key, s);
  }
  return o.str();
}

Result<bool> saveSettings(const std::filesystem::path& path, const Settings& settings) {
  std::error_code ec;
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path(), ec);
  if (ec) return Error{path.string(), 0, "settings", "a writable settings folder", ec.message()};
  return writeFileAtomically(path, settingsToml(settings), "settings");
}

void keepKeysSavedElsewhere(Settings& settings, const Settings& on_disk) {
  settings.driver_name = on_disk.driver_name;
  settings.controls_help_seen = on_disk.controls_help_seen;
}

}  // namespace redline
