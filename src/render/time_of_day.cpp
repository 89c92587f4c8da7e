#include "render/time_of_day.h"

#include <cmath>
#include <numbers>

namespace redline {

namespace {

// Azimuth clockwise from north and elevation (degrees) to a unit vector.
Vec3f fromAngles(double azimuth_deg, double elevation_deg) {
  const double a = azimuth_deg * std::numbers::pi / 180, e = elevation_deg * std::numbers::pi / 180;
  return {static_cast<float>(std::cos(e) * std::sin(a)), static_cast<float>(std::cos(e) * std::cos(a)),
          static_cast<float>(std::sin(e))};
}

}  // namespace

const char* timeOfDayName(TimeOfDay t) {
  switch (t) {
    case TimeOfDay::Morning: return "morning";
    case TimeOfDay::Noon: return "noon";
    case TimeOfDay::Evening: return "evening";
  }
  return "noon";
}

std::optional<TimeOfDay> parseTimeOfDay(std::string_view name) {
  for (TimeOfDay t : {TimeOfDay::Morning, TimeOfDay::Noon, TimeOfDay::Evening}) {
    if (name == timeOfDayName(t)) return t;
  }
  return std::nullopt;
}

Vec3f sunDirection(TimeOfDay t) {
  switch (t) {
    // Mid-morning at mid latitudes: low in the east-south-east.
    case TimeOfDay::Morning: return fromAngles(105, 18);
    // The renderer's sun before there was a time of day, normalize(0.35, −0.45, 0.82): 55° up in
    // the south-east, so shadows fall short and to one side.
    case TimeOfDay::Noon: return normalize(Vec3f{0.35f, -0.45f, 0.82f});
    // An hour before sunset: 9° up in the west-south-west, long shadows, a warm light.
    case TimeOfDay::Evening: return fromAngles(250, 9);
  }
  return normalize(Vec3f{0.35f, -0.45f, 0.82f});
}

Vec3f lowSkyColour(TimeOfDay t) {
  switch (t) {
    case TimeOfDay::Morning: return {0.70f, 0.78f, 0.88f};
    case TimeOfDay::Noon: return {0.62f, 0.75f, 0.90f};
    case TimeOfDay::Evening: return {0.86f, 0.68f, 0.55f};
  }
  return {0.62f, 0.75f, 0.90f};
}

Vec3f lowSunColour(TimeOfDay t) {
  switch (t) {
    case TimeOfDay::Morning: return {1.05f, 0.97f, 0.85f};
    case TimeOfDay::Noon: return {1.0f, 1.0f, 1.0f};
    case TimeOfDay::Evening: return {1.15f, 0.78f, 0.50f};
  }
  return {1.0f, 1.0f, 1.0f};
}

}  // namespace redline
