#include "assets/track_import/torcs_units.h"

#include <numbers>

namespace redline {
namespace {

struct UnitFactor {
  std::string_view unit;
  double to_si;
};

// GfParmUnit2SI's factors for the units a track's geometry is written in.
constexpr UnitFactor kLengths[] = {{"", 1.0},       {"m", 1.0},       {"km", 1000.0},  {"cm", 0.01},
                                   {"mm", 0.001},   {"ft", 0.304801}, {"feet", 0.304801},
                                   {"in", 0.0254},  {"inch", 0.0254}, {"inches", 0.0254}};
// An angle in "%" is TORCS's too (e-track-2's "banking end" of 4 %): GfParmUnit2SI makes it
// 0.04 rad, which for a cross slope is its angle, atan(0.04) = 0.03998 rad, to 0.05 %.
constexpr UnitFactor kAngles[] = {{"", 1.0}, {"rad", 1.0}, {"deg", std::numbers::pi / 180.0}, {"%", 0.01}, {"percent", 0.01}};
constexpr UnitFactor kFractions[] = {{"", 1.0}, {"%", 0.01}, {"percent", 0.01}};
constexpr UnitFactor kCounts[] = {{"", 1.0}};

template <std::size_t N>
std::optional<double> convert(const UnitFactor (&table)[N], double value, std::string_view unit) {
  for (const UnitFactor& f : table) {
    if (f.unit == unit) return value * f.to_si;
  }
  return std::nullopt;
}

}  // namespace

std::optional<double> torcsToSi(double value, std::string_view unit, TorcsQuantity quantity) {
  switch (quantity) {
    case TorcsQuantity::Length: return convert(kLengths, value, unit);
    case TorcsQuantity::Angle: return convert(kAngles, value, unit);
    case TorcsQuantity::Fraction: return convert(kFractions, value, unit);
    case TorcsQuantity::Count: return convert(kCounts, value, unit);
  }
  return std::nullopt;
}

const char* torcsUnitsOf(TorcsQuantity quantity) {
  switch (quantity) {
    case TorcsQuantity::Length: return "a unit of length (m, km, cm, mm, ft, in) or none (m)";
    case TorcsQuantity::Angle: return "a unit of angle (deg, rad, % as a slope) or none (rad)";
    case TorcsQuantity::Fraction: return "% or none (a fraction)";
    case TorcsQuantity::Count: return "no unit (a count)";
  }
  return "";
}

}  // namespace redline
