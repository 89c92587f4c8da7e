#pragma once
// Typed, range-checked reading of one TOML table, for config files that users write by hand.
// Every problem becomes an Error naming the file, the line, the dotted key and what was
// expected; the first one is kept and later reads become no-ops, so a loader can read all its
// fields in a row and check once at the end. Keys the loader never asked for are reported as
// unknown by finish(), so a typo is an error instead of a silently ignored setting.

#include <limits>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"
#include "core/vec3.h"

namespace toml {
inline namespace v3 {
class table;
class node;
}  // namespace v3
}  // namespace toml

namespace redline {

/// An allowed interval for a number, and how to say it in a message.
struct Bounds {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool hi_open = false;

  static Bounds positive() { return {0, std::numeric_limits<double>::infinity(), true, false}; }
  static Bounds nonNegative() { return {0, std::numeric_limits<double>::infinity(), false, false}; }
  static Bounds closed(double lo, double hi) { return {lo, hi, false, false}; }
  static Bounds openClosed(double lo, double hi) { return {lo, hi, true, false}; }
  static Bounds open(double lo, double hi) { return {lo, hi, true, true}; }
  static Bounds below(double hi) { return {-std::numeric_limits<double>::infinity(), hi, false, true}; }

  [[nodiscard]] bool contains(double v) const;
  /// "a number > 0 (kg)", "a number in [0, 1]".
  [[nodiscard]] std::string describe(std::string_view unit) const;
};

/// Shared by all readers of one file: its name and the first error found.
struct ConfigFile {
  std::string path;
  std::optional<Error> error;
  void fail(int line, std::string key, std::string expected, std::string got = {});
};

/// Parses `text` (the contents of `path`) into `root`; a syntax error comes back naming the file
/// and line, with "valid TOML" and the parser's own words as what was expected.
[[nodiscard]] std::optional<Error> parseToml(std::string_view text, const std::string& path,
                                             toml::table& root);

class TomlTableReader {
 public:
  /// `table` may be null (a missing table was already reported); `prefix` is its dotted path.
  TomlTableReader(ConfigFile& file, const toml::table* table, std::string prefix, int line);

  double number(std::string_view key, Bounds bounds, std::string_view unit);
  std::vector<double> numbers(std::string_view key, std::size_t min_count, Bounds bounds,
                              std::string_view unit);
  std::string string(std::string_view key, const std::vector<std::string>& choices);
  bool boolean(std::string_view key);
  /// An array of points, each [x, y] or [x, y, z] (m), every coordinate within `bounds`.
  std::vector<Vec3> points(std::string_view key, std::size_t min_count, Bounds bounds);
  int integer(std::string_view key, int lo, int hi);
  /// The sub-table `key`; reports it missing (or of the wrong type) and returns a null reader.
  TomlTableReader table(std::string_view key);
  [[nodiscard]] bool has(std::string_view key) const;

  /// Reports the first key (by line) that no read asked for.
  void finish();

  /// Reports a cross-field problem at `key`'s line (or the table's line if it is absent).
  void fail(std::string_view key, std::string expected, std::string got = {});
  [[nodiscard]] int lineOf(std::string_view key) const;
  [[nodiscard]] std::string path(std::string_view key) const;

 private:
  const toml::node* get(std::string_view key, std::string_view expected);

  ConfigFile& file_;
  const toml::table* table_;
  std::string prefix_;
  int line_;
  std::set<std::string, std::less<>> used_;
};

}  // namespace redline
