#pragma once
// The units a TORCS parameter file writes on a number (<attnum unit="ft" val="..."/>), turned into
// SI as TORCS's own reader does (libs/tgf GfParmUnit2SI): a number without a unit is already SI
// (metres, radians, a plain fraction), "deg" is π/180 rad, "%" is 0.01, "ft" is TORCS's 0.304801 m
// (not the international 0.3048: the track was built, and checked to close, with TORCS's).
// Unlike TORCS, which takes a unit it does not know as SI, a unit that is not one of the
// number's kind is refused: "arc" in "m" or "lg" in "deg" is a mistake in the file.

#include <optional>
#include <string_view>

namespace redline {

/// What a number measures, which decides the units it may carry.
enum class TorcsQuantity {
  Length,    ///< m, km, cm, mm, ft (feet), in (inch, inches); no unit is m.
  Angle,     ///< deg, rad, % (TORCS's 0.01 rad per %, a slope's angle); no unit is rad.
  Fraction,  ///< % (percent); no unit is a plain fraction (a grade of 0.02 is 2 %).
  Count,     ///< no unit at all (profil steps).
};

/// `value` in `unit` as SI, or nothing when `unit` is not one of `quantity`'s.
[[nodiscard]] std::optional<double> torcsToSi(double value, std::string_view unit, TorcsQuantity quantity);

/// The units `quantity` accepts, for messages: "a unit of length (m, km, cm, mm, ft, in)".
[[nodiscard]] const char* torcsUnitsOf(TorcsQuantity quantity);

}  // namespace redline
