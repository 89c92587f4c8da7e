// The city keeps clear of a road whose width varies: of each point's own edge, not the start
// line's.

#include <gtest/gtest.h>

#include <cmath>

#include "assets/city_generator.h"

namespace redline {

TEST(CityClearanceWidth, NoBuildingStandsWithinTheClearanceOfTheWideParts) {
  // A ring of radius 400 m, 8 m wide at the start line and up to 60 m wide elsewhere.
  constexpr double kPi = 3.14159265358979323846;
  std::vector<Vec3> points;
  std::vector<double> half;
  for (int i = 0; i < kCenterlinePoints; ++i) {
    const double a = 2 * kPi * i / kCenterlinePoints;
    points.push_back({400 * std::cos(a), 400 * std::sin(a), 0});
    half.push_back(17 - 13 * std::cos(3 * a));
  }
  const Centerline line(points, half);
  CitySettings settings;
  const std::vector<Building> city = planCity(line, settings);
  ASSERT_GT(city.size(), 20u);
  for (const Building& b : city) {
    for (int i = 0; i < line.size(); ++i) {
      const CenterlinePoint& p = line[i];
      const double d = std::hypot(b.frame.x - p.position.x, b.frame.y - p.position.y);
      ASSERT_GE(d - p.half_width_m, settings.clearance_m)
          << "a building at (" << b.frame.x << ", " << b.frame.y << ") by point " << i << ", half width "
          << p.half_width_m;
    }
  }
}

}  // namespace redline
