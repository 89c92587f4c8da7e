#include "assets/polygon_triangulation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <vector>

namespace redline {
namespace {

double coveredArea(const std::vector<Point2>& p, const std::vector<std::array<std::uint32_t, 3>>& tris) {
  double sum = 0;
  for (const auto& t : tris) {
    const double a = 0.5 * orient(p[t[0]], p[t[1]], p[t[2]]);
    EXPECT_GT(a, 0) << "every triangle counter-clockwise, with area";
    sum += a;
  }
  return sum;
}

TEST(PolygonTriangulation, AConvexSquareIsTwoTriangles) {
  const std::vector<Point2> square{{0, 0}, {4, 0}, {4, 4}, {0, 4}};
  const auto t = triangulatePolygon(square);
  ASSERT_TRUE(t);
  EXPECT_EQ(t->size(), 2u);
  EXPECT_DOUBLE_EQ(coveredArea(square, *t), 16);
}

TEST(PolygonTriangulation, AConcaveUIsCoveredExactlyWithNTwoTriangles) {
  // A U: 8 corners, two of them reflex.
  const std::vector<Point2> u{{0, 0}, {6, 0}, {6, 5}, {4, 5}, {4, 2}, {2, 2}, {2, 5}, {0, 5}};
  const auto t = triangulatePolygon(u);
  ASSERT_TRUE(t);
  EXPECT_EQ(t->size(), u.size() - 2);
  EXPECT_NEAR(coveredArea(u, *t), polygonArea(u), 1e-12);
  // No triangle reaches into the notch between the arms.
  for (const auto& tri : *t) {
    const Point2 c{(u[tri[0]].x + u[tri[1]].x + u[tri[2]].x) / 3, (u[tri[0]].y + u[tri[1]].y + u[tri[2]].y) / 3};
    EXPECT_FALSE(c.x > 2 && c.x < 4 && c.y > 2) << c.x << ", " << c.y;
  }
}

// A corner on a straight side is where a neighbouring piece's corner is: dropping it would leave
// a T-junction there.
TEST(PolygonTriangulation, ACornerOnAStraightSideIsKept) {
  const std::vector<Point2> p{{0, 0}, {1, 0}, {2, 0}, {3, 0}, {3, 3}, {0, 3}};
  const auto t = triangulatePolygon(p);
  ASSERT_TRUE(t);
  std::set<std::uint32_t> used;
  for (const auto& tri : *t) used.insert(tri.begin(), tri.end());
  EXPECT_EQ(used.size(), p.size());
  EXPECT_NEAR(coveredArea(p, *t), 9, 1e-12);
  // And no triangle's side runs over one: every side of every triangle is a polygon side or a
  // diagonal that passes through no corner.
  for (const auto& tri : *t) {
    for (int k = 0; k < 3; ++k) {
      const Point2 a = p[tri[k]], b = p[tri[(k + 1) % 3]];
      for (std::uint32_t v = 0; v < p.size(); ++v) {
        if (v == tri[k] || v == tri[(k + 1) % 3]) continue;
        const Point2 c = p[v];
        const bool between = std::min(a.x, b.x) <= c.x && c.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= c.y &&
                             c.y <= std::max(a.y, b.y);
        EXPECT_FALSE(std::fabs(orient(a, b, c)) < 1e-12 && between) << "corner " << v << " on a triangle's side";
      }
    }
  }
}

TEST(PolygonTriangulation, ManyCornersRoundACircleWithABiteOutAreCovered) {
  std::vector<Point2> p;
  for (int i = 0; i < 90; ++i) {
    const double a = 2 * 3.14159265358979323846 * i / 90;
    const double r = (i > 20 && i < 35) ? 3 : 10;  // A notch: reflex corners.
    p.push_back({r * std::cos(a), r * std::sin(a)});
  }
  const auto t = triangulatePolygon(p);
  ASSERT_TRUE(t);
  EXPECT_EQ(t->size(), p.size() - 2);
  EXPECT_NEAR(coveredArea(p, *t), polygonArea(p), 1e-9);
}

TEST(PolygonTriangulation, ClockwiseCrossedOrFlatPolygonsAreRefused) {
  EXPECT_FALSE(triangulatePolygon(std::vector<Point2>{{0, 0}, {0, 4}, {4, 4}, {4, 0}}));  // Clockwise.
  EXPECT_FALSE(triangulatePolygon(std::vector<Point2>{{0, 0}, {4, 4}, {4, 0}, {0, 4}}));  // A bow tie.
  EXPECT_FALSE(triangulatePolygon(std::vector<Point2>{{0, 0}, {1, 0}, {2, 0}}));          // No area.
  EXPECT_FALSE(triangulatePolygon(std::vector<Point2>{{0, 0}, {4, 0}, {4, 0}, {0, 4}}));  // A repeated corner.
  EXPECT_FALSE(isSimplePolygon(std::vector<Point2>{{0, 0}, {4, 0}, {4, 4}, {2, 0}, {0, 4}}));  // Touches itself.
  EXPECT_TRUE(isSimplePolygon(std::vector<Point2>{{0, 0}, {4, 0}, {4, 4}, {2, 1}, {0, 4}}));
}

}  // namespace
}  // namespace redline
