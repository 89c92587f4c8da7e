#include "assets/tumftm_csv.h"

#include <cmath>
#include <cstdlib>

#include "assets/io/regular_file.h"
#include "assets/world_bounds.h"

namespace redline {
namespace {

enum class Column { X, Y, WRight, WLeft, Z, Banking };

struct ColumnInfo {
  Column column;
  const char* name;
};

constexpr ColumnInfo kRequired[] = {
    {Column::X, "x_m"}, {Column::Y, "y_m"}, {Column::WRight, "w_tr_right_m"}, {Column::WLeft, "w_tr_left_m"}};
constexpr ColumnInfo kOptional[] = {{Column::Z, "z_m"}, {Column::Banking, "banking_deg"}};
constexpr const char* kFormat = "x_m,y_m,w_tr_right_m,w_tr_left_m[,z_m,banking_deg]";

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> cells;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    cells.push_back(trim(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start)));
    if (comma == std::string_view::npos) return cells;
    start = comma + 1;
  }
}

// The header's names in order, or an Error at line `line` naming what is wrong with them.
Result<std::vector<ColumnInfo>> headerColumns(std::string_view header, const std::string& file, int line) {
  const std::vector<std::string_view> names = split(header);
  std::vector<ColumnInfo> columns;
  for (std::size_t k = 0; k < std::size(kRequired); ++k) {
    if (k >= names.size() || names[k] != kRequired[k].name) {
      return Error{file, line, kRequired[k].name, std::string("a header '# ") + kFormat + "' with column " +
                                                     std::to_string(k + 1) + " " + kRequired[k].name,
                   k < names.size() ? "'" + std::string(names[k]) + "'" : "no such column"};
    }
    columns.push_back(kRequired[k]);
  }
  for (std::size_t k = std::size(kRequired); k < names.size(); ++k) {
    bool known = false;
    for (const ColumnInfo& c : kOptional) {
      if (names[k] != c.name) continue;
      for (const ColumnInfo& seen : columns) {
        if (seen.column == c.column) return Error{file, line, c.name, "each column once", "a second " + std::string(c.name)};
      }
      columns.push_back(c);
      known = true;
    }
    if (!known) {
      return Error{file, line, std::string(names[k]), std::string("the columns ") + kFormat,
                   "'" + std::string(names[k]) + "'"};
    }
  }
  return columns;
}

struct Limit {
  double lo;
  double hi;
  std::string text;
};

Limit limitOf(Column c) {
  switch (c) {
    case Column::WRight:
    case Column::WLeft:
      return {kMinTumftmWidthM, kMaxTumftmWidthM, "a width in [2, 60] m"};
    case Column::Banking:
      return {-30, 30, "a banking in [-30, 30] degrees"};
    default:
      return {-kWorldHalfExtentM, kWorldHalfExtentM, std::string("a coordinate ") + kWorldBoundsText};
  }
}

}  // namespace

Result<TumftmCsv> parseTumftmCsv(std::string_view text, const std::string& file) {
  TumftmCsv csv;
  std::vector<ColumnInfo> columns(std::begin(kRequired), std::end(kRequired));
  bool header_seen = false;
  bool data_seen = false;
  int number = 0;
  std::size_t at = 0;
  while (at < text.size()) {
    const std::size_t end = text.find('\n', at);
    const std::string_view line = trim(text.substr(at, end == std::string_view::npos ? std::string_view::npos : end - at));
    at = end == std::string_view::npos ? text.size() : end + 1;
    ++number;
    if (line.empty()) continue;
    if (line.front() == '#') {
      // The first comment before any row is the header (the database's files have one); later
      // ones are comments.
      if (header_seen || data_seen) continue;
      header_seen = true;
      Result<std::vector<ColumnInfo>> named = headerColumns(trim(line.substr(1)), file, number);
      if (!named) return named.error();
      columns = named.value();
      continue;
    }
    data_seen = true;
    const std::vector<std::string_view> cells = split(line);
    if (cells.size() > columns.size()) {
      return Error{file, number, "", std::to_string(columns.size()) + " columns (" + kFormat + ")",
                   std::to_string(cells.size())};
    }
    TumftmCsvRow row;
    for (std::size_t k = 0; k < columns.size(); ++k) {
      const ColumnInfo& c = columns[k];
      if (k >= cells.size()) return Error{file, number, c.name, "a number in every column", "no value"};
      const std::string cell(cells[k]);
      char* stop = nullptr;
      const double v = cell.empty() ? NAN : std::strtod(cell.c_str(), &stop);
      if (cell.empty() || stop != cell.c_str() + cell.size() || !std::isfinite(v)) {
        return Error{file, number, c.name, "a finite number", "'" + cell + "'"};
      }
      const Limit limit = limitOf(c.column);
      if (v < limit.lo || v > limit.hi) return Error{file, number, c.name, limit.text, "'" + cell + "'"};
      switch (c.column) {
        case Column::X: row.x_m = v; break;
        case Column::Y: row.y_m = v; break;
        case Column::WRight: row.w_right_m = v; break;
        case Column::WLeft: row.w_left_m = v; break;
        case Column::Z: row.z_m = v; csv.has_z = true; break;
        case Column::Banking: row.banking_deg = v; csv.has_banking = true; break;
      }
    }
    if (csv.rows.size() == kMaxTumftmRows) {
      return Error{file, number, "", "at most " + std::to_string(kMaxTumftmRows) + " rows", "more"};
    }
    csv.rows.push_back(row);
  }
  if (csv.rows.size() < kMinTumftmRows) {
    return Error{file, number, "", "at least " + std::to_string(kMinTumftmRows) + " rows of " + kFormat,
                 std::to_string(csv.rows.size())};
  }
  double lap_m = 0;
  for (std::size_t i = 0; i < csv.rows.size(); ++i) {
    const TumftmCsvRow& a = csv.rows[i];
    const TumftmCsvRow& b = csv.rows[(i + 1) % csv.rows.size()];
    lap_m += std::hypot(b.x_m - a.x_m, b.y_m - a.y_m);
  }
  if (lap_m > kMaxTumftmLapM) {
    return Error{file, 0, "", "a lap of at most " + std::to_string(static_cast<int>(kMaxTumftmLapM / 1000)) + " km",
                 std::to_string(static_cast<long long>(lap_m / 1000)) + " km"};
  }
  return csv;
}

Result<TumftmCsv> readTumftmCsv(const std::filesystem::path& file) {
  const Result<std::string> text = readWholeFile(file, std::string("a TUMFTM track CSV (") + kFormat + ")");
  if (!text) return text.error();
  return parseTumftmCsv(text.value(), file.string());
}

}  // namespace redline
