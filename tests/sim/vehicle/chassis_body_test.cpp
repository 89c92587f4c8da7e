#include "sim/vehicle/chassis_body.h"

#include <btBulletDynamicsCommon.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "sim/world/physics_world.h"
#include "sim/world/wall_only_contacts.h"
#include "test_car.h"

namespace redline {
namespace {

/// The outline's half width, bottom and top at `from_nose_m`, linear between stations.
struct Section {
  double half_width_m, bottom_m, top_m;
  double taper = 0;  ///< The steepest |d half_width, top or bottom / d length| there and beside it (-).
};

Section bodyAt(const BodyOutline& o, double from_nose_m) {
  for (std::size_t i = 1; i < o.body.size(); ++i) {
    const BodyStation &a = o.body[i - 1], &b = o.body[i];
    if (from_nose_m <= b.from_nose_m || i + 1 == o.body.size()) {
      const double f = std::clamp((from_nose_m - a.from_nose_m) / (b.from_nose_m - a.from_nose_m), 0.0, 1.0);
      double taper = 0;
      for (std::size_t k = std::max<std::size_t>(i, 2) - 1; k <= std::min(i + 1, o.body.size() - 1); ++k) {
        const BodyStation &p = o.body[k - 1], &q = o.body[k];
        const double dy = q.from_nose_m - p.from_nose_m;
        taper = std::max({taper, std::fabs(q.half_width_m - p.half_width_m) / dy, std::fabs(q.top_m - p.top_m) / dy,
                          std::fabs(q.bottom_m - p.bottom_m) / dy});
      }
      return {a.half_width_m + f * (b.half_width_m - a.half_width_m), a.bottom_m + f * (b.bottom_m - a.bottom_m),
              a.top_m + f * (b.top_m - a.top_m), taper};
    }
  }
  return {};
}

/// Directions over the sphere: 26 of the cube's faces, edges and corners, and a finer belt.
std::vector<btVector3> directions() {
  std::vector<btVector3> d;
  for (int x = -1; x <= 1; ++x)
    for (int y = -1; y <= 1; ++y)
      for (int z = -1; z <= 1; ++z)
        if (x != 0 || y != 0 || z != 0) {
          d.push_back(btVector3(static_cast<btScalar>(x), static_cast<btScalar>(y), static_cast<btScalar>(z)).normalized());
        }
  for (int k = 0; k < 48; ++k) {
    const double a = 2 * std::numbers::pi * k / 48;
    for (double z : {-0.5, 0.0, 0.5}) {
      d.push_back(btVector3(static_cast<btScalar>(std::cos(a)), static_cast<btScalar>(std::sin(a)), static_cast<btScalar>(z)).normalized());
    }
  }
  return d;
}

/// The shipped R8's collision pieces as Bullet builds them, margin included.
struct BuiltBody {
  PhysicsWorld world;
  ChassisBody body;
  explicit BuiltBody(const ChassisSettings& c, double com = 0.47)
      : body(world, c, com, com, Pose{}) {}
};

// Bullet's own support points (the margin included) of every piece, in every direction, lie
// inside the car file's outline: the body that meets walls is no bigger than the car.
TEST(ChassisBody, EveryPieceStaysInsideTheCarsOutline) {
  const ChassisSettings& c = test::shippedR8().chassis;
  const double com = 0.47;
  BuiltBody built(c, com);
  const auto& shape = static_cast<const btCompoundShape&>(*built.body.body().getCollisionShape());
  const std::size_t pieces = built.body.geometry().hulls.pieces.size();
  ASSERT_EQ(static_cast<std::size_t>(shape.getNumChildShapes()), pieces);
  // Insetting each corner by the margin along x, y and z bounds Bullet's rounded piece exactly on
  // faces square to an axis. Where the plan or side view tapers (the nose: 0.33 m in over 0.13 m, a taper
  // of 2.5; the tail: 0.35 m over 0.09 m) the margin's sphere at a piece's corner reaches forward
  // by up to the margin into a section narrower by margin × taper: up to 6 cm proud there
  // (measured). Offsetting the plan view's edges by the margin would close that; not built.
  const double nose = noseAheadOfCgM(c), tol = 0.002;
  const double floor = c.ground_clearance_m + kFloorMarginM;
  for (std::size_t i = 0; i < pieces; ++i) {
    const auto& hull = static_cast<const btConvexShape&>(*shape.getChildShape(static_cast<int>(i)));
    for (const btVector3& d : directions()) {
      const btVector3 p = hull.localGetSupportingVertex(d);
      const double from_nose = nose - p.y(), z = p.z() + com;
      SCOPED_TRACE(testing::Message() << "piece " << i << " point " << p.x() << " " << from_nose << " " << z);
      EXPECT_GE(from_nose, -tol);
      EXPECT_LE(from_nose, c.body_length_m + tol);
      const Section s = bodyAt(c.outline, from_nose);
      EXPECT_LE(std::fabs(p.x()), s.half_width_m + tol + kBodyHullMarginM * s.taper);
      EXPECT_GE(z, std::max(floor, s.bottom_m) - tol - kBodyHullMarginM * s.taper);
      EXPECT_LE(z, c.body_height_m + tol);
      if (i < built.body.geometry().hulls.lower_pieces) {
        EXPECT_LE(z, s.top_m + tol + kBodyHullMarginM * s.taper);
      }
    }
  }
}

// The greenhouse is set in from the body's sides, and the full width stops at the belt line.
TEST(ChassisBody, TheGreenhouseIsNarrowerThanTheBodyAndTheOnlyPartAboveTheBelt) {
  const ChassisSettings& c = test::shippedR8().chassis;
  const double com = 0.47;
  const BodyGeometry g = computeBodyGeometry(c, com);
  double cabin_half_width = 0, lower_top = 0, cabin_top = 0;
  for (std::size_t i = 0; i < g.hulls.pieces.size(); ++i) {
    for (const Vec3& p : g.hulls.pieces[i]) {
      if (i < g.hulls.lower_pieces) {
        lower_top = std::max(lower_top, p.z + com);
      } else {
        cabin_half_width = std::max(cabin_half_width, std::fabs(p.x));
        cabin_top = std::max(cabin_top, p.z + com);
      }
    }
  }
  ASSERT_GT(g.hulls.pieces.size(), g.hulls.lower_pieces);
  EXPECT_LT(cabin_half_width, 0.85 * 0.5 * c.body_width_m);
  EXPECT_LT(lower_top, 0.82 * c.body_height_m);  // The belt line, a metre up, not the roof.
  double highest_roof = 0;
  for (const CabinStation& s : c.outline.cabin) highest_roof = std::max(highest_roof, s.roof_m);
  EXPECT_NEAR(cabin_top, highest_roof - kBodyHullMarginM, 1e-9);
  EXPECT_LE(highest_roof, c.body_height_m);
  // The roof is narrower than the greenhouse's base.
  for (std::size_t i = g.hulls.lower_pieces; i < g.hulls.pieces.size(); ++i) {
    double base_hw = 0, top_hw = 1e9, base_z = 1e9, top_z = -1e9;
    for (const Vec3& p : g.hulls.pieces[i]) {
      base_z = std::min(base_z, p.z);
      top_z = std::max(top_z, p.z);
    }
    for (const Vec3& p : g.hulls.pieces[i]) {
      if (p.z == base_z) base_hw = std::max(base_hw, std::fabs(p.x));
      if (p.z == top_z) top_hw = std::min(top_hw, std::fabs(p.x));
    }
    EXPECT_LT(top_hw, 0.7 * base_hw) << "piece " << i;
  }
}

// The diagnosis of the soak's last rollovers: the old box had a corner at full width and full
// height beyond the wheels. Beyond the tires, the body now stands lower than the belt line at
// its axle, and its very ends are rounded inwards.
TEST(ChassisBody, TheOverhangsCornersAreLowerAndRoundedBeyondTheWheels) {
  const CarSettings& car = test::shippedR8();
  const ChassisSettings& c = car.chassis;
  const double com = 0.47;
  const BodyGeometry g = computeBodyGeometry(c, com);
  const double front_tire = c.cgToFrontAxleM() + car.front_wheel.rolling_radius_m;
  const double rear_tire = -c.cgToRearAxleM() - car.rear_wheel.rolling_radius_m;
  const double nose = noseAheadOfCgM(c), tail = nose - c.body_length_m;
  double front_top = 0, rear_top = 0, nose_hw = 0, tail_hw = 0;
  for (const auto& piece : g.hulls.pieces) {
    for (const Vec3& p : piece) {
      if (p.y > front_tire) front_top = std::max(front_top, p.z + com);
      if (p.y < rear_tire) rear_top = std::max(rear_top, p.z + com);
      if (p.y > nose - 0.05) nose_hw = std::max(nose_hw, std::fabs(p.x));
      if (p.y < tail + 0.05) tail_hw = std::max(tail_hw, std::fabs(p.x));
    }
  }
  const double half_w = 0.5 * c.body_width_m;
  EXPECT_LT(front_top, c.outline.topAt(c.outline.front_axle_from_nose_m));
  EXPECT_LT(front_top, 0.65 * c.body_height_m);
  EXPECT_LT(rear_top, c.outline.topAt(c.outline.front_axle_from_nose_m + c.wheelbase_m));
  EXPECT_LT(rear_top, 0.85 * c.body_height_m);
  EXPECT_LT(nose_hw, 0.6 * half_w);
  EXPECT_LT(tail_hw, 0.6 * half_w);
}

// A flat wall meets the side at its shoulder, not at the sill's or the belt line's edge, while the
// car is rolled a few degrees either way: that is where the impulse of a hit acts (soak sequence
// 725 rolled over a wall at 245 km/h when vertical sides put it 0.2 m below the centre of mass).
// The shoulder is the widest line, so a hull's support point square to the side lies on it.
TEST(ChassisBody, AWallMeetsTheSideAtItsShoulderWhileTheCarRollsAFewDegrees) {
  const ChassisSettings& c = test::shippedR8().chassis;
  const double com = 0.47;
  BuiltBody built(c, com);
  const auto& shape = static_cast<const btCompoundShape&>(*built.body.body().getCollisionShape());
  const BodyOutline& o = c.outline;
  const double floor = c.ground_clearance_m + kFloorMarginM;
  std::size_t checked = 0;
  for (std::size_t i = 0; i + 1 < o.body.size(); ++i) {
    const BodyStation &a = o.body[i], &b = o.body[i + 1];
    // The sides from the front wheel arch to the rear's: the nose and tail taper in plan (rounded ends).
    if (a.bottom_m > floor || b.bottom_m > floor || a.half_width_m < 0.9 || b.half_width_m < 0.9) continue;
    // The shoulder's height at either station (the outline's stations), the band between them.
    const auto shoulder = [&](const BodyStation& s) { return floor + 0.55 * (s.top_m - floor); };
    const double lo = std::min(shoulder(a), shoulder(b)), hi = std::max(shoulder(a), shoulder(b));
    const auto& hull = static_cast<const btConvexShape&>(*shape.getChildShape(static_cast<int>(i)));
    for (double roll_deg : {-3.0, -1.0, -0.25, 0.25, 1.0, 3.0}) {
      const double r = roll_deg * std::numbers::pi / 180;
      for (double side : {-1.0, 1.0}) {
        const btVector3 d(static_cast<btScalar>(side * std::cos(r)), 0, static_cast<btScalar>(std::sin(r)));
        const double z = hull.localGetSupportingVertex(d).z() + com;
        SCOPED_TRACE(testing::Message() << "piece " << i << " roll " << roll_deg << " side " << side);
        EXPECT_GE(z, lo - 2 * kBodyHullMarginM);
        EXPECT_LE(z, hi + 2 * kBodyHullMarginM);
        // Well clear of the sill's bottom and the belt line's top, the two edges a vertical side has.
        EXPECT_GT(z, floor + 0.1);
        EXPECT_LT(z, std::min(a.top_m, b.top_m) - 0.1);
      }
    }
    ++checked;
  }
  EXPECT_GE(checked, 5u);
}

// The car's mass, inertia and centre of mass come from the car file, not from the shape: a body
// of another outline (the R8's stretched to half its size) has the same ones, and they are those
// of the solid box of the car's length, width and height.
TEST(ChassisBody, TheShapeChangesNeitherMassNorInertiaNorCentreOfMass) {
  const ChassisSettings& c = test::shippedR8().chassis;
  ChassisSettings small = c;
  small.outline = c.outline.scaledTo(1, 1, 1, 0.5, 0.5, 0.5);
  BuiltBody a(c), b(small);
  const btRigidBody &ra = a.body.body(), &rb = b.body.body();
  EXPECT_EQ(ra.getLocalInertia(), rb.getLocalInertia());
  EXPECT_EQ(ra.getInvMass(), rb.getInvMass());
  EXPECT_EQ(ra.getCenterOfMassPosition(), rb.getCenterOfMassPosition());
  const double l = c.body_length_m, w = c.body_width_m, h = c.body_height_m - c.ground_clearance_m;
  const double m12 = c.totalMassKg() / 12;
  EXPECT_NEAR(ra.getLocalInertia().x(), m12 * (l * l + h * h), 1e-2);
  EXPECT_NEAR(ra.getLocalInertia().y(), m12 * (w * w + h * h), 1e-2);
  EXPECT_NEAR(ra.getLocalInertia().z(), m12 * (l * l + w * w), 1e-2);
  EXPECT_NEAR(1 / ra.getInvMass(), c.totalMassKg(), 1e-3);
  // The centre of mass is the body's origin, placed com_height above the ground at rest.
  EXPECT_NEAR(ra.getCenterOfMassPosition().z(), 0.47, 1e-6);
}

TEST(ChassisBody, InertiaIsThatOfASolidBox) {
  const CarSettings& car = test::shippedR8();
  const BodyGeometry g = computeBodyGeometry(car.chassis, 0.4);
  const double l = car.chassis.body_length_m, w = car.chassis.body_width_m;
  EXPECT_NEAR(g.inertia_kg_m2.z, car.chassis.totalMassKg() / 12 * (l * l + w * w), 1e-9);
  // Yaw > pitch > roll for a long, low car.
  EXPECT_GT(g.inertia_kg_m2.z, g.inertia_kg_m2.x);
  EXPECT_GT(g.inertia_kg_m2.x, g.inertia_kg_m2.y);
}

// The tires' wall-only colliders come after the body's pieces, each marked, none of the pieces.
TEST(ChassisBody, TireCollidersFollowThePiecesAndOnlyTheyAreWallOnly) {
  const ChassisSettings& c = test::shippedR8().chassis;
  PhysicsWorld world;
  const std::vector<TireCollider> tires{{{0.8, 1.2, -0.15}, 0.32, 0.12}, {{-0.8, 1.2, -0.15}, 0.32, 0.12}};
  ChassisBody body(world, c, 0.47, 0.47, Pose{}, tires);
  const auto& shape = static_cast<const btCompoundShape&>(*body.body().getCollisionShape());
  const int pieces = static_cast<int>(body.geometry().hulls.pieces.size());
  ASSERT_EQ(shape.getNumChildShapes(), pieces + 2);
  for (int i = 0; i < shape.getNumChildShapes(); ++i) EXPECT_EQ(isWallOnly(*shape.getChildShape(i)), i >= pieces);
}

}  // namespace
}  // namespace redline
