#include "assets/toml_table_reader.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <toml++/toml.h>

namespace redline {

namespace {

// The first line holding a byte above 0x7F outside a string or a comment, or 0 when there is none.
// TOML 1.0 allows non-ASCII text only in strings and comments (bare keys are A-Z, a-z, 0-9, '-'
// and '_'), and toml++ 3.3.0 reaches __builtin_unreachable on some such bytes elsewhere (`peak_μ =
// 1.0`: its upstream issue 190), so they are refused before it parses.
int lineOfNonAsciiOutsideStrings(std::string_view text) {
  int line = 1;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') {
      ++line;
    } else if (c == '#') {
      while (i + 1 < text.size() && text[i + 1] != '\n') ++i;
    } else if (c == '"' || c == '\'') {
      const bool multi = text.substr(i, 3) == std::string(3, c);
      const std::string_view close = multi ? std::string_view(c == '"' ? "\"\"\"" : "\'\'\'") : text.substr(i, 1);
      i += multi ? 3 : 1;
      for (; i < text.size(); ++i) {
        if (text[i] == '\n') {
          if (!multi) {  // A one-line string left open: toml++ reports it; the newline is counted above.
            --i;
            break;
          }
          ++line;
        } else if (c == '"' && text[i] == '\\') {
          if (i + 1 < text.size() && text[i + 1] == '\n') ++line;
          ++i;  // The escaped character, a quote included.
        } else if (text.substr(i, close.size()) == close) {
          i += close.size() - 1;
          break;
        }
      }
    } else if (static_cast<unsigned char>(c) >= 0x80) {
      return line;
    }
  }
  return 0;
}

}  // namespace

std::optional<Error> parseToml(std::string_view text, const std::string& path, toml::table& root) {
  if (const int line = lineOfNonAsciiOutsideStrings(text); line > 0) {
    return Error{path, line, "", "valid TOML (a character outside ASCII belongs in a quoted string or a comment)", ""};
  }
  try {
    root = toml::parse(text, path);
  } catch (const toml::parse_error& e) {
    return Error{path, static_cast<int>(e.source().begin.line), "",
                 "valid TOML (" + std::string(e.description()) + ")", ""};
  }
  return std::nullopt;
}
namespace {

std::string formatNumber(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

std::string describeNode(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::string: return "a string \"" + std::string(*node.value<std::string_view>()) + "\"";
    case toml::node_type::integer: return std::to_string(*node.value<std::int64_t>());
    case toml::node_type::floating_point: return formatNumber(*node.value<double>());
    case toml::node_type::boolean: return *node.value<bool>() ? "true" : "false";
    case toml::node_type::array: return "an array";
    case toml::node_type::table: return "a table";
    default: return "a date or time";
  }
}

std::optional<double> asNumber(const toml::node& node) {
  if (node.is_floating_point()) return node.as_floating_point()->get();
  if (node.is_integer()) return static_cast<double>(node.as_integer()->get());
  return std::nullopt;
}

int lineOfNode(const toml::node& node) { return static_cast<int>(node.source().begin.line); }

// Edit distance, for telling a misspelt key from a missing one.
std::size_t editDistance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

}  // namespace

bool Bounds::contains(double v) const {
  if (!std::isfinite(v)) return false;
  const bool above = lo_open ? v > lo : v >= lo;
  const bool below_hi = hi_open ? v < hi : v <= hi;
  return above && below_hi;
}

std::string Bounds::describe(std::string_view unit) const {
  std::string text;
  const bool has_lo = std::isfinite(lo);
  const bool has_hi = std::isfinite(hi);
  if (has_lo && has_hi) {
    text = "a number in " + std::string(lo_open ? "(" : "[") + formatNumber(lo) + ", " +
           formatNumber(hi) + (hi_open ? ")" : "]");
  } else if (has_lo) {
    text = "a number " + std::string(lo_open ? "> " : ">= ") + formatNumber(lo);
  } else if (has_hi) {
    text = "a number " + std::string(hi_open ? "< " : "<= ") + formatNumber(hi);
  } else {
    text = "a number";
  }
  if (!unit.empty()) text += " (" + std::string(unit) + ")";
  return text;
}

void ConfigFile::fail(int line, std::string key, std::string expected, std::string got) {
  if (error) return;  // The first problem is the one the user sees.
  error = Error{path, line, std::move(key), std::move(expected), std::move(got)};
}

TomlTableReader::TomlTableReader(ConfigFile& file, const toml::table* table, std::string prefix,
                                 int line)
    : file_(file), table_(table), prefix_(std::move(prefix)), line_(line) {}

std::string TomlTableReader::path(std::string_view key) const {
  return prefix_.empty() ? std::string(key) : prefix_ + "." + std::string(key);
}

int TomlTableReader::lineOf(std::string_view key) const {
  if (table_ != nullptr) {
    if (const toml::node* node = table_->get(key)) return lineOfNode(*node);
  }
  return line_;
}

bool TomlTableReader::has(std::string_view key) const {
  return table_ != nullptr && table_->contains(key);
}

const toml::node* TomlTableReader::get(std::string_view key, std::string_view expected) {
  used_.emplace(key);
  if (table_ == nullptr || file_.error) return nullptr;
  const toml::node* node = table_->get(key);
  if (node == nullptr) {
    // A key of the table that nobody asked for and is one or two letters off is a misspelling:
    // name it, at its line, rather than the table's.
    for (const auto& [other, other_node] : *table_) {
      if (used_.count(other.str()) == 0 && editDistance(other.str(), key) <= 2) {
        file_.fail(lineOfNode(other_node), path(key), std::string(expected),
                   "'" + std::string(other.str()) + "' (misspelt?)");
        return nullptr;
      }
    }
    file_.fail(line_, path(key), std::string(expected), "nothing (the key is missing)");
  }
  return node;
}

double TomlTableReader::number(std::string_view key, Bounds bounds, std::string_view unit) {
  const std::string expected = bounds.describe(unit);
  const toml::node* node = get(key, expected);
  if (node == nullptr) return 0.0;
  const std::optional<double> value = asNumber(*node);
  if (!value || !bounds.contains(*value)) {
    file_.fail(lineOfNode(*node), path(key), expected, describeNode(*node));
    return 0.0;
  }
  return *value;
}

std::vector<double> TomlTableReader::numbers(std::string_view key, std::size_t min_count,
                                             Bounds bounds, std::string_view unit) {
  const std::string each = bounds.describe(unit);
  const std::string expected =
      "an array of at least " + std::to_string(min_count) + " numbers, each " + each;
  const toml::node* node = get(key, expected);
  if (node == nullptr) return {};
  const toml::array* array = node->as_array();
  if (array == nullptr || array->size() < min_count) {
    file_.fail(lineOfNode(*node), path(key), expected,
               array ? std::to_string(array->size()) + " elements" : describeNode(*node));
    return {};
  }
  std::vector<double> out;
  for (std::size_t i = 0; i < array->size(); ++i) {
    const toml::node& element = *array->get(i);
    const std::optional<double> value = asNumber(element);
    if (!value || !bounds.contains(*value)) {
      file_.fail(lineOfNode(element), path(key) + "[" + std::to_string(i) + "]", each,
                 describeNode(element));
      return {};
    }
    out.push_back(*value);
  }
  return out;
}

std::string TomlTableReader::string(std::string_view key, const std::vector<std::string>& choices) {
  std::string expected = "one of";
  for (std::size_t i = 0; i < choices.size(); ++i) {
    expected += (i ? ", \"" : " \"") + choices[i] + "\"";
  }
  const toml::node* node = get(key, expected);
  if (node == nullptr) return {};
  const std::optional<std::string_view> value = node->value<std::string_view>();
  if (!value || (!choices.empty() && std::find(choices.begin(), choices.end(), *value) == choices.end())) {
    file_.fail(lineOfNode(*node), path(key), expected, describeNode(*node));
    return {};
  }
  return std::string(*value);
}

std::vector<Vec3> TomlTableReader::points(std::string_view key, std::size_t min_count, Bounds bounds) {
  const std::string expected = "an array of at least " + std::to_string(min_count) +
                               " points, each [x, y] or [x, y, z] in metres";
  const toml::node* node = get(key, expected);
  if (node == nullptr) return {};
  const toml::array* array = node->as_array();
  if (array == nullptr || array->size() < min_count) {
    file_.fail(lineOfNode(*node), path(key), expected,
               array ? std::to_string(array->size()) + " points" : describeNode(*node));
    return {};
  }
  std::vector<Vec3> out;
  for (std::size_t i = 0; i < array->size(); ++i) {
    const toml::array* p = array->get(i)->as_array();
    const std::string where = path(key) + "[" + std::to_string(i) + "]";
    if (p == nullptr || p->size() < 2 || p->size() > 3) {
      file_.fail(lineOfNode(*array->get(i)), where, "a point [x, y] or [x, y, z]",
                 describeNode(*array->get(i)));
      return {};
    }
    double c[3] = {0, 0, 0};
    for (std::size_t k = 0; k < p->size(); ++k) {
      const std::optional<double> v = asNumber(*p->get(k));
      if (!v || !std::isfinite(*v) || !bounds.contains(*v)) {
        file_.fail(lineOfNode(*p->get(k)), where, "coordinates, each " + bounds.describe("m"), describeNode(*p->get(k)));
        return {};
      }
      c[k] = *v;
    }
    out.push_back({c[0], c[1], c[2]});
  }
  return out;
}

bool TomlTableReader::boolean(std::string_view key) {
  const toml::node* node = get(key, "true or false");
  if (node == nullptr) return false;
  const std::optional<bool> value = node->value_exact<bool>();
  if (!value) {
    file_.fail(lineOfNode(*node), path(key), "true or false", describeNode(*node));
    return false;
  }
  return *value;
}

int TomlTableReader::integer(std::string_view key, int lo, int hi) {
  const std::string expected = "a whole number in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  const toml::node* node = get(key, expected);
  if (node == nullptr) return lo;
  const std::optional<std::int64_t> value = node->value_exact<std::int64_t>();
  if (!value || *value < lo || *value > hi) {
    file_.fail(lineOfNode(*node), path(key), expected, describeNode(*node));
    return lo;
  }
  return static_cast<int>(*value);
}

TomlTableReader TomlTableReader::table(std::string_view key) {
  const std::string expected = "a table [" + path(key) + "]";
  const toml::node* node = get(key, expected);
  if (node == nullptr) return {file_, nullptr, path(key), line_};
  const toml::table* sub = node->as_table();
  if (sub == nullptr) {
    file_.fail(lineOfNode(*node), path(key), expected, describeNode(*node));
    return {file_, nullptr, path(key), line_};
  }
  return {file_, sub, path(key), lineOfNode(*node)};
}

void TomlTableReader::finish() {
  if (table_ == nullptr || file_.error) return;
  const toml::node* first = nullptr;
  std::string first_key;
  for (const auto& [key, node] : *table_) {
    if (used_.count(key.str()) != 0) continue;
    if (first == nullptr || lineOfNode(node) < lineOfNode(*first)) {
      first = &node;
      first_key = std::string(key.str());
    }
  }
  if (first == nullptr) return;
  std::string known;
  for (const std::string& k : used_) known += (known.empty() ? "" : ", ") + k;
  const std::string where = prefix_.empty() ? "the top level" : "[" + prefix_ + "]";
  file_.fail(lineOfNode(*first), path(first_key), "a known key of " + where + " (" + known + ")",
             "'" + first_key + "'");
}

void TomlTableReader::fail(std::string_view key, std::string expected, std::string got) {
  file_.fail(lineOf(key), path(key), std::move(expected), std::move(got));
}

}  // namespace redline
