#pragma once
// The time of day (issue 17 item 4): where the sun stands, and what follows from it on the low
// preset, whose sky is a flat clear and whose light is summed per vertex. The per-fragment
// presets' sky, sun colour and ambient already follow the sun's elevation (data/shaders/
// sky_common.glsl), so for them the direction is all. Chosen in Settings (display.time_of_day),
// `play`/`render --time-of-day`.

#include <optional>
#include <string_view>

#include "render/mat4.h"

namespace redline {

enum class TimeOfDay { Morning, Noon, Evening };

/// "morning", "noon", "evening".
const char* timeOfDayName(TimeOfDay t);
/// nullopt for any other name.
std::optional<TimeOfDay> parseTimeOfDay(std::string_view name);

/// Towards the sun (unit; +y north, +x east, +z up).
Vec3f sunDirection(TimeOfDay t);
/// The low preset's sky clear and haze (display colours).
Vec3f lowSkyColour(TimeOfDay t);
/// The low preset's sunlight colour, a multiplier on its direct light (display colours): whiter
/// high, redder low, where its light crosses more air.
Vec3f lowSunColour(TimeOfDay t);

}  // namespace redline
