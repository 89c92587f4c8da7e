#pragma once
// What a wheel rolls on: the surfaces a track's triangles may be tagged with (run-off beside the
// road), and how each changes a tire's grip and rolling resistance relative to dry asphalt.

#include <cstdint>
#include <optional>
#include <string_view>

namespace redline {

/// A triangle's surface. Asphalt is 0, so an untagged mesh (and every shipped track) is asphalt.
enum class Surface : std::uint8_t { Asphalt = 0, Grass = 1, Gravel = 2 };

/// How a surface changes a tire, relative to the dry asphalt the tire's own settings are for.
struct SurfaceSettings {
  const char* name;
  /// The tire's peak friction on this surface over its peak on dry asphalt (-). A ratio, so that
  /// the tire's own load sensitivity and friction ellipse carry over unchanged.
  double grip_factor;
  /// Rolling resistance / load that this surface adds to the tire's own on asphalt (-): the
  /// surface's coefficient for a car tire less asphalt's in the same table.
  double added_rolling_resistance;
};

/// The table (surface.cpp says where each figure comes from).
[[nodiscard]] const SurfaceSettings& surfaceSettings(Surface surface);

/// "asphalt", "grass", "gravel"; nothing for any other name.
[[nodiscard]] std::optional<Surface> surfaceNamed(std::string_view name);

}  // namespace redline
