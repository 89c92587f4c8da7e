#include "assets/track_import/torcs_track_xml.h"

#include <cmath>
#include <cstdlib>
#include <numbers>
#include <utility>

#include <pugixml.hpp>

#include "assets/io/regular_file.h"
#include "assets/track_import/torcs_units.h"
#include "assets/track_import/xml_text.h"

namespace redline {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

/// What a number may be, in SI, and how to say so: "a length > 0 (m)".
struct Allowed {
  TorcsQuantity quantity;
  double lo;
  double hi;
  bool lo_open;
  const char* text;
  bool hi_open = false;
};

// The ranges are what a road can be, not TORCS's (which takes anything): a 50 km straight or a
// 100 km radius is no circuit's, a 100 % grade is 45°, and no banked oval leans 45°.
// Open at 100 m as a spec's road_width_m is (assets/track_spec.cpp).
constexpr Allowed kWidth{TorcsQuantity::Length, 0, 100, true, "a width in (0, 100) m", true};
constexpr Allowed kStepLength{TorcsQuantity::Length, 0, 10000, false, "0 (no steps) or a length in [0.1, 10000] m"};
// Shorter profile steps than this would only multiply the pieces a segment is built of.
constexpr double kMinStepLengthM = 0.1;
constexpr Allowed kLength{TorcsQuantity::Length, 0, 50000, true, "a length in (0, 50000] m"};
constexpr Allowed kRadius{TorcsQuantity::Length, 0, 100000, true, "a radius in (0, 100000] m"};
constexpr Allowed kArc{TorcsQuantity::Angle, 0, 2 * std::numbers::pi, true, "an angle in (0, 360] deg"};
constexpr Allowed kHeight{TorcsQuantity::Length, -10000, 10000, false, "a height in [-10000, 10000] m"};
constexpr Allowed kGrade{TorcsQuantity::Fraction, -1, 1, false, "a grade in [-100, 100] %"};
constexpr Allowed kBanking{TorcsQuantity::Angle, -45 * kDeg, 45 * kDeg, false, "a banking in [-45, 45] deg"};
constexpr Allowed kTangent{TorcsQuantity::Fraction, -10, 10, false, "a slope in [-1000, 1000] %"};
constexpr Allowed kSteps{TorcsQuantity::Count, 1, 10000, false, "a whole number of steps in [1, 10000]"};

/// Reads one section's attributes; the first problem is kept in `error`, later reads do nothing.
class SectionReader {
 public:
  SectionReader(pugi::xml_node node, std::string key, const std::string& file, const LineIndex& lines,
                std::optional<Error>& error)
      : node_(node), key_(std::move(key)), file_(file), lines_(lines), error_(error) {}

  [[nodiscard]] int line() const { return lineOf(node_); }
  [[nodiscard]] const std::string& key() const { return key_; }

  /// The element <attnum|attstr name="name" .../> among the section's own children, if any.
  [[nodiscard]] pugi::xml_node find(const char* name) const {
    for (pugi::xml_node child : node_.children()) {
      const std::string_view tag = child.name();
      if ((tag == "attnum" || tag == "attstr") && std::string_view(child.attribute("name").value()) == name) {
        return child;
      }
    }
    return {};
  }

  std::optional<TorcsNumber> number(const char* name, const Allowed& allowed) {
    const pugi::xml_node att = find(name);
    if (error_ || !att) return std::nullopt;
    const std::string text = trimmed(att.attribute("val").value());
    const std::string unit = trimmed(att.attribute("unit").value());
    if (std::string_view(att.name()) != "attnum") {
      fail(att, name, "a number (<attnum>), not a string (<attstr>)", text);
      return std::nullopt;
    }
    char* end = nullptr;
    const double value = text.empty() ? 0.0 : std::strtod(text.c_str(), &end);
    if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(value)) {
      fail(att, name, std::string("a number: ") + allowed.text, "'" + text + "'");
      return std::nullopt;
    }
    const std::optional<double> si = torcsToSi(value, unit, allowed.quantity);
    if (!si) {
      fail(att, name, torcsUnitsOf(allowed.quantity), "unit '" + unit + "'");
      return std::nullopt;
    }
    const bool above = allowed.lo_open ? *si > allowed.lo : *si >= allowed.lo;
    const bool below = allowed.hi_open ? *si < allowed.hi : *si <= allowed.hi;
    if (!above || !below) {
      fail(att, name, allowed.text, text + (unit.empty() ? "" : " " + unit));
      return std::nullopt;
    }
    if (&allowed == &kStepLength && *si > 0 && *si < kMinStepLengthM) {
      fail(att, name, allowed.text, text + (unit.empty() ? "" : " " + unit));
      return std::nullopt;
    }
    if (allowed.quantity == TorcsQuantity::Count && *si != std::floor(*si)) {
      fail(att, name, allowed.text, text);
      return std::nullopt;
    }
    return TorcsNumber{*si, lineOf(att)};
  }

  std::optional<std::string> string(const char* name) {
    const pugi::xml_node att = find(name);
    if (error_ || !att) return std::nullopt;
    return trimmed(att.attribute("val").value());
  }

  /// `at` is the attribute's element, or null for one that is missing (then the section's line).
  void fail(pugi::xml_node at, const char* name, std::string expected, std::string got = {}) {
    if (!error_) error_ = Error{file_, lineOf(at ? at : node_), key_ + "/" + name, std::move(expected), std::move(got)};
  }

 private:
  [[nodiscard]] int lineOf(pugi::xml_node n) const { return lines_.lineOf(n.offset_debug()); }

  static std::string trimmed(std::string_view s) {
    const auto first = s.find_first_not_of(" \t\r\n");
    if (first == std::string_view::npos) return {};
    const auto last = s.find_last_not_of(" \t\r\n");
    return std::string(s.substr(first, last - first + 1));
  }

  pugi::xml_node node_;
  std::string key_;
  const std::string& file_;
  const LineIndex& lines_;
  std::optional<Error>& error_;
};

pugi::xml_node childSection(pugi::xml_node parent, std::string_view name) {
  for (pugi::xml_node child : parent.children("section")) {
    if (std::string_view(child.attribute("name").value()) == name) return child;
  }
  return {};
}

TorcsSegmentXml readSegment(SectionReader& r, const std::string& name) {
  TorcsSegmentXml s;
  s.name = name;
  s.key = r.key();
  s.line = r.line();
  const std::optional<std::string> type = r.string("type");
  if (!type) {
    r.fail(pugi::xml_node(), "type", "a segment type (<attstr name=\"type\" val=\"str|lft|rgt\"/>)", "none");
  } else if (*type == "str") {
    s.type = TorcsSegmentType::Straight;
  } else if (*type == "lft") {
    s.type = TorcsSegmentType::Left;
  } else if (*type == "rgt") {
    s.type = TorcsSegmentType::Right;
  } else {
    r.fail(r.find("type"), "type", "str, lft or rgt", "'" + *type + "'");
  }
  if (s.type == TorcsSegmentType::Straight) {
    s.lg_m = r.number("lg", kLength);
    if (!s.lg_m) r.fail(pugi::xml_node(), "lg", "a straight's length (lg)", "none");
  } else {
    s.radius_m = r.number("radius", kRadius);
    if (!s.radius_m) r.fail(pugi::xml_node(), "radius", "a turn's radius", "none");
    s.end_radius_m = r.number("end radius", kRadius);
    s.arc_rad = r.number("arc", kArc);
    if (!s.arc_rad) r.fail(pugi::xml_node(), "arc", "a turn's arc", "none");
  }
  s.width_m = r.number("width", kWidth);
  s.z_start_m = r.number("z start", kHeight);
  s.z_end_m = r.number("z end", kHeight);
  s.z_start_left_m = r.number("z start left", kHeight);
  s.z_start_right_m = r.number("z start right", kHeight);
  s.z_end_left_m = r.number("z end left", kHeight);
  s.z_end_right_m = r.number("z end right", kHeight);
  s.grade = r.number("grade", kGrade);
  s.banking_start_rad = r.number("banking start", kBanking);
  s.banking_end_rad = r.number("banking end", kBanking);
  if (const std::optional<std::string> profil = r.string("profil")) {
    if (*profil == "linear") {
      s.profile_linear = true;
    } else if (*profil == "spline") {
      s.profile_linear = false;
    } else {
      r.fail(r.find("profil"), "profil", "linear or spline", "'" + *profil + "'");
    }
  }
  s.profile_steps = r.number("profil steps", kSteps);
  s.profile_steps_length_m = r.number("profil steps length", kStepLength);
  s.tangent_start = r.number("profil start tangent", kTangent);
  s.tangent_end = r.number("profil end tangent", kTangent);
  s.tangent_start_left = r.number("profil start tangent left", kTangent);
  s.tangent_start_right = r.number("profil start tangent right", kTangent);
  s.tangent_end_left = r.number("profil end tangent left", kTangent);
  s.tangent_end_right = r.number("profil end tangent right", kTangent);
  return s;
}

}  // namespace

Result<TorcsTrackXml> parseTorcsTrackXml(std::string_view text, const std::string& file) {
  const std::string cleaned = blankDoctypeAndEntities(text);
  const LineIndex lines(cleaned);
  pugi::xml_document doc;
  const pugi::xml_parse_result parsed = doc.load_buffer(cleaned.data(), cleaned.size(), pugi::parse_default,
                                                        pugi::encoding_utf8);
  if (!parsed) {
    return Error{file, lines.lineOf(parsed.offset), "", "well-formed XML (a TORCS track file)", parsed.description()};
  }
  const pugi::xml_node params = doc.child("params");
  if (!params) return Error{file, 1, "", "a TORCS parameter file (<params> at the top)", "no <params>"};

  std::optional<Error> error;
  TorcsTrackXml track;
  track.file = file;
  track.name = std::filesystem::path(file).stem().string();
  if (const pugi::xml_node header = childSection(params, "Header")) {
    SectionReader h(header, "Header", file, lines, error);
    if (const std::optional<std::string> name = h.string("name"); name && !name->empty()) track.name = *name;
  }

  const pugi::xml_node main = childSection(params, "Main Track");
  if (!main) return Error{file, lines.lineOf(params.offset_debug()), "Main Track", "a section \"Main Track\"", "none"};
  SectionReader m(main, "Main Track", file, lines, error);
  if (const std::optional<TorcsNumber> width = m.number("width", kWidth)) {
    track.width_m = width->si;
    track.width_line = width->line;
  }
  if (const std::optional<TorcsNumber> step = m.number("profil steps length", kStepLength)) {
    track.profile_steps_length_m = step->si;
  }

  // Version 4 and later name the list "Track Segments"; version 3 named it "segments".
  pugi::xml_node list = childSection(main, "Track Segments");
  track.segments_key = "Main Track/Track Segments";
  if (!list) {
    list = childSection(main, "segments");
    if (list) track.segments_key = "Main Track/segments";
  }
  if (!list) {
    return Error{file, m.line(), "Main Track/Track Segments", "the list of the road's segments", "none"};
  }
  track.segments_line = lines.lineOf(list.offset_debug());
  for (pugi::xml_node seg : list.children("section")) {
    const std::string name = seg.attribute("name").value();
    SectionReader r(seg, track.segments_key + "/" + name, file, lines, error);
    track.segments.push_back(readSegment(r, name));
    if (error) break;
  }
  if (error) return *error;
  if (track.segments.empty()) {
    return Error{file, track.segments_line, track.segments_key, "at least one segment", "none"};
  }
  return track;
}

Result<TorcsTrackXml> loadTorcsTrackXml(const std::filesystem::path& path) {
  const Result<std::string> text = readWholeFile(path, "a TORCS track file (tracks/CATEGORY/NAME/NAME.xml)");
  if (!text) return text.error();
  return parseTorcsTrackXml(text.value(), path.string());
}

}  // namespace redline
