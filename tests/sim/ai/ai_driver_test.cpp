#include "sim/ai/ai_driver.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/units.h"
#include "sim/ai/speed_profile.h"
#include "test_car.h"

namespace redline {
namespace {

// A circle so large it is nearly straight, anticlockwise from (R, 0): at point 0 the road runs
// along +y (heading 0) and "left" is towards the centre, −x.
constexpr double kRadiusM = 1000;
constexpr double kHalfWidthM = 6;

Centerline bigCircle() {
  std::vector<Vec3> p;
  for (int i = 0; i < 1000; ++i) {
    const double a = 2 * units::kPi * i / 1000.0;
    p.push_back({kRadiusM * std::cos(a), kRadiusM * std::sin(a), 0});
  }
  return Centerline(p, kHalfWidthM);
}

class AiDriverTest : public ::testing::Test {
 protected:
  AiDriverTest() : centerline_(bigCircle()), line_(computeRacingLine(centerline_, 2.4)) {
    fillSpeedProfile(line_, carLimits(test::shippedR8(), VehicleModel::Sim, 0.88));
  }

  /// The car at point 0, `left_m` left of the centre, heading along the road at `speed_mps`.
  VehicleState carAt(double left_m, double speed_mps) const {
    VehicleState s;
    s.position = {kRadiusM - left_m, 0, 0.5};
    s.velocity = {0, speed_mps, 0};
    s.forward_speed_mps = speed_mps;
    return s;
  }

  /// Drives `seconds` with the world frozen, so that rate-limited moves have happened.
  DriverInput driveFor(double seconds, const VehicleState& s, const std::vector<TrafficCar>& traffic) {
    AiDriver driver(centerline_, line_, test::shippedR8());
    DriverInput in;
    for (int i = 0; i < static_cast<int>(seconds * 240); ++i) in = driver.drive(s, 0, 0.0, traffic, 1.0 / 240);
    return in;
  }
  DriverInput driveFor1s(const VehicleState& s, const std::vector<TrafficCar>& traffic) {
    return driveFor(1.0, s, traffic);
  }

  Centerline centerline_;
  RacingLine line_;
};

TEST(RacingLine, StaysInsideTheRoadLessTheMargin) {
  const Centerline c = bigCircle();
  const RacingLine line = computeRacingLine(c, 2.4);
  ASSERT_EQ(line.offset_m.size(), 1000u);
  for (double o : line.offset_m) EXPECT_LE(std::fabs(o), kHalfWidthM - 2.4 + 1e-9);
}

TEST_F(AiDriverTest, SteersBackTowardsItsLine) {
  const double on_line = line_.offset_m[0];
  // Steering is positive to the right; left of the line it steers right, and the other way.
  EXPECT_GT(driveFor1s(carAt(on_line + 2, 40), {}).steer, 0.0f);
  EXPECT_LT(driveFor1s(carAt(on_line - 2, 40), {}).steer, 0.0f);
}

TEST_F(AiDriverTest, KeepsItsDistanceBehindASlowerCar) {
  const double lane = line_.offset_m[0];
  const DriverInput free = driveFor1s(carAt(lane, 40), {});
  const DriverInput behind = driveFor1s(carAt(lane, 40), {{15.0, lane, 25.0}});
  EXPECT_GT(free.throttle, 0.0f);
  EXPECT_EQ(behind.throttle, 0.0f);
  EXPECT_GT(behind.brake, 0.0f);
}

TEST_F(AiDriverTest, PullsOutToPassOnlyIntoFreeRoad) {
  const double lane = line_.offset_m[0];
  const VehicleState me = carAt(lane, 40);
  const TrafficCar slow{30.0, lane, 30.0};
  const double alone = driveFor(2.0, me, {}).steer;
  const double passing = driveFor(2.0, me, {slow}).steer;
  EXPECT_GT(std::fabs(passing - alone), 0.01) << "no move to pass";
  // The same, with the road it would pull out into already held by a car beside it.
  const double side = passing > alone ? -1.0 : 1.0;  // Steering right moves to negative lateral.
  const double beside = lane + side * 3.2;
  const TrafficCar holder{32.0, beside, 30.0};
  const double blocked = driveFor(2.0, me, {slow, holder}).steer;
  EXPECT_NEAR(blocked, alone, 1e-6) << "pulled out into another car";
}

TEST_F(AiDriverTest, WaitsASecondBehindACarBeforePassingIt) {
  // A car braking for a corner is slower than the line for a moment, and is no reason to pass.
  const double lane = line_.offset_m[0];
  const VehicleState me = carAt(lane, 40);
  const TrafficCar slow{30.0, lane, 30.0};
  EXPECT_NEAR(driveFor(0.8, me, {slow}).steer, driveFor(0.8, me, {}).steer, 1e-6) << "pulled out at once";
  EXPECT_GT(std::fabs(driveFor(2.0, me, {slow}).steer - driveFor(2.0, me, {}).steer), 0.01) << "never pulled out";
}

// Issue 3: "with several cars it avoids the others". Off the grid, the car on the far side
// from the line must not steer into the car that is on it.
TEST_F(AiDriverTest, NeverSteersIntoACarBesideIt) {
  const double lane = line_.offset_m[0];
  // 2.8 m right of my line (a body width and the side room), a car level with me on it.
  const VehicleState me = carAt(lane - 2.8, 40);
  const TrafficCar on_my_line{0.0, lane, 40.0};
  const double holding = driveFor1s(carAt(lane, 40), {}).steer;  // Steady on a line: no correction.
  const double alone = driveFor1s(me, {}).steer;
  const double beside = driveFor1s(me, {on_my_line}).steer;
  EXPECT_LT(alone, holding - 0.02) << "alone it would steer left, onto its line";
  EXPECT_NEAR(beside, holding, 0.005) << "steered towards the car beside it";
}

TEST_F(AiDriverTest, KeptOffItsLineByACarLevelWithItYields) {
  const double lane = line_.offset_m[0];
  const VehicleState me = carAt(lane - 3, 40);
  const DriverInput alone = driveFor1s(me, {});
  const DriverInput beside = driveFor1s(me, {{0.0, lane, 40.0}});
  EXPECT_GT(alone.throttle, 0.0f);
  EXPECT_LT(beside.throttle, alone.throttle) << "did not drop back";
}

TEST_F(AiDriverTest, OfTwoCarsLevelOnlyTheOneOffTheLineYields) {
  // The same pair seen from the car on the line: it keeps its pace.
  const double lane = line_.offset_m[0];
  const VehicleState on_line = carAt(lane, 40);
  const DriverInput alone = driveFor1s(on_line, {});
  const DriverInput beside = driveFor1s(on_line, {{0.0, lane - 3, 40.0}});
  EXPECT_EQ(beside.throttle, alone.throttle);
  EXPECT_EQ(beside.brake, alone.brake);
}

TEST_F(AiDriverTest, DoesNotPullOutToPassACarAsFastAsTheLine) {
  const double lane = line_.offset_m[0];
  const VehicleState me = carAt(lane, 40);
  const double at_line_speed = line_.speed_mps[8];  // Where the car ahead is, 30 m on.
  const double alone = driveFor(2.0, me, {}).steer;
  const double behind = driveFor(2.0, me, {{30.0, lane, at_line_speed}}).steer;
  EXPECT_NEAR(behind, alone, 1e-6) << "pulled out behind a car it cannot pass";
}

TEST(AiDriverInABend, DoesNotPullOutToPassInATightBend) {
  // A 60 m circle: a bend all the way round, with a much slower car just ahead.
  std::vector<Vec3> p;
  for (int i = 0; i < 1000; ++i) {
    const double a = 2 * units::kPi * i / 1000.0;
    p.push_back({60 * std::cos(a), 60 * std::sin(a), 0});
  }
  const Centerline c(p, kHalfWidthM);
  RacingLine line = computeRacingLine(c, 2.4);
  fillSpeedProfile(line, carLimits(test::shippedR8(), VehicleModel::Sim, 0.88));
  VehicleState s;
  s.position = {60 - line.offset_m[0], 0, 0.5};
  s.velocity = {0, 15, 0};
  s.forward_speed_mps = 15;
  auto steerAfter2s = [&](const std::vector<TrafficCar>& traffic) {
    AiDriver driver(c, line, test::shippedR8());
    DriverInput in;
    for (int i = 0; i < 480; ++i) in = driver.drive(s, 0, 0.0, traffic, 1.0 / 240);
    return in.steer;
  };
  const TrafficCar slow{15.0, line.offset_m[0], 5.0};
  EXPECT_NEAR(steerAfter2s({slow}), steerAfter2s({}), 1e-6) << "pulled out to pass in the bend";
}

}  // namespace
}  // namespace redline
