#include "assets/track_import/imported_spec_writer.h"

#include <cstdio>

namespace redline {
namespace {

/// A TOML basic string: quotes, backslashes and control characters escaped.
std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (u < 0x20 || u == 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", u);
      out += buf;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", v);
  return buf;
}

}  // namespace

std::string importedSpecToml(const ImportedSpec& spec) {
  std::string out;
  for (const std::string& c : spec.comments) {
    out += "# ";
    // A comment is one line: a newline in it would end the comment and start TOML.
    for (const char ch : c) out += (ch == '\n' || ch == '\r') ? ' ' : ch;
    out += '\n';
  }
  out += "\n[track]\n";
  out += "name = " + quoted(spec.name) + "\n";
  out += "road_width_m = " + number(spec.road_width_m) + "   # Nominal; the CSV has the width at every point.\n";
  out += "wall_height_m = " + number(spec.wall_height_m) + "\n";
  out += "sectors = " + std::to_string(spec.sectors) + "\n";
  out += "centerline_tumftm = " + quoted(spec.centerline_file) + "\n";
  return out;
}

}  // namespace redline
