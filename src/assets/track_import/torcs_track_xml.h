#pragma once
// A TORCS track file (tracks/CATEGORY/NAME/NAME.xml), read as far as its road's shape: the main
// track's width and its list of segments, each number turned into SI with its line in the file.
//
// The format is TORCS's parameter file: nested <section name="..."> holding
// <attnum name="..." unit="..." val="..."/> and <attstr name="..." val="..."/>. The road is
// section "Main Track" (width, profil steps length) and, in it, "Track Segments" (track version 4
// and later) or "segments" (version 3): one section per segment, in driving order, of type
// "str" (lg), "lft" or "rgt" (radius, end radius, arc), with optional elevation (z start, z end,
// z start left/right, z end left/right, grade), banking (banking start/end) and profile (profil,
// profil steps, profil steps length, profil start/end tangent [left/right]).
//
// What a segment leaves out is kept absent here: which earlier value it inherits is TORCS's rule,
// applied by torcs_profile.h. A value that is present is checked here, so that an error names its
// line. TORCS files begin with a DOCTYPE declaring external entities (&default-surfaces; pulls
// in the shared surface definitions); no entity is resolved, since none holds the road's shape:
// the DOCTYPE and every entity reference other than XML's five are blanked before parsing (with
// spaces, so that offsets and lines stay those of the file).

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"

namespace redline {

/// A number from the file, in SI, with where it was.
struct TorcsNumber {
  double si = 0;
  int line = 0;
};

enum class TorcsSegmentType { Straight, Left, Right };

struct TorcsSegmentXml {
  std::string name;  ///< The section's name ("s12", "turn 1").
  std::string key;   ///< Its path, for messages: "Main Track/Track Segments/s12".
  int line = 0;
  TorcsSegmentType type = TorcsSegmentType::Straight;
  std::optional<TorcsNumber> lg_m;            ///< Length of a straight.
  std::optional<TorcsNumber> radius_m;        ///< Of the centreline, at the turn's start.
  std::optional<TorcsNumber> end_radius_m;    ///< At the turn's end (a spiral); else the radius.
  std::optional<TorcsNumber> arc_rad;         ///< How far the turn turns.
  std::optional<TorcsNumber> width_m;         ///< This segment's road width, where it has its own.
  std::optional<TorcsNumber> z_start_m, z_end_m;
  std::optional<TorcsNumber> z_start_left_m, z_start_right_m, z_end_left_m, z_end_right_m;
  std::optional<TorcsNumber> grade;           ///< Rise over length (0.02 is 2 %).
  std::optional<TorcsNumber> banking_start_rad, banking_end_rad;  ///< Left edge up.
  std::optional<bool> profile_linear;         ///< profil: "linear" (true) or "spline" (false).
  std::optional<TorcsNumber> profile_steps;
  std::optional<TorcsNumber> profile_steps_length_m;
  std::optional<TorcsNumber> tangent_start, tangent_end;  ///< Slope of both edges (rise/run).
  std::optional<TorcsNumber> tangent_start_left, tangent_start_right, tangent_end_left, tangent_end_right;
};

struct TorcsTrackXml {
  std::string file;
  std::string name;                ///< Header/name, else the file's stem.
  double width_m = 15;             ///< Main Track/width; TORCS's default when absent.
  int width_line = 0;
  double profile_steps_length_m = 0;  ///< Main Track/profil steps length; 0: none.
  std::string segments_key;        ///< "Main Track/Track Segments" (or ".../segments").
  int segments_line = 0;
  std::vector<TorcsSegmentXml> segments;
};

/// `text` is the contents of `file` (named in errors).
[[nodiscard]] Result<TorcsTrackXml> parseTorcsTrackXml(std::string_view text, const std::string& file);
[[nodiscard]] Result<TorcsTrackXml> loadTorcsTrackXml(const std::filesystem::path& path);

}  // namespace redline
