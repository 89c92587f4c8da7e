// RaceField's rule for a car going the wrong way (stuck_watch.h): the AI's car is put back on the
// road facing the lap's way, a person's is left to turn round. Driven backwards in reverse at
// up to 21 m/s on the short loop: never slow, so only the wrong-way rule can put it back.
#include <gtest/gtest.h>

#include "sim/ai/difficulty.h"
#include "sim/race/race_field.h"
#include "test_car.h"
#include "test_track.h"

namespace redline {
namespace {

struct Reversed {
  int resets = 0;
  double first_reset_s = -1;
  double along_road_after = 0;  ///< The car's heading against the road's, cos, just after it.
};

// One car, `person`'s or the AI's, in reverse at 0.7 throttle from the grid for 12 s.
Reversed reverseFromTheGrid(bool person) {
  const Track& track = test::shortLoop();
  FieldOptions options;
  options.cars = 1;
  options.rolling_start = false;
  options.ai = aiSettingsFor(Difficulty::Pro);
  options.driven_by_person = {person};
  RaceField field(track, test::shippedR8(), options);
  Reversed out;
  for (int t = 1; t <= 240 * 12; ++t) {
    field.observe();
    DriverInput in;
    in.gear = t < 240 ? GearRequest::Reverse : GearRequest::None;
    in.throttle = t < 240 ? 0.0f : 0.7f;
    field.step({in});
    if (field.result(0).resets > out.resets && out.first_reset_s < 0) {
      out.first_reset_s = t / 240.0;
      const Vec3 f = forwardAxis(field.state(0));
      const Vec3& road = track.centerline[field.progress(0).index()].tangent;
      out.along_road_after = f.x * road.x + f.y * road.y;
    }
    out.resets = field.result(0).resets;
  }
  return out;
}

}  // namespace

TEST(WrongWayReset, TheAisCarGoingTheWrongWayIsPutBackFacingTheLapsWay) {
  const Reversed r = reverseFromTheGrid(false);
  ASSERT_GE(r.resets, 1);
  // Wrong Way is raised after 1 s backwards over 2 m/s (track_progress.h), about 2 s from the
  // grid in reverse; the rule's 4 s after that.
  EXPECT_GT(r.first_reset_s, 1 + StuckWatch::kStuckAfterS);
  EXPECT_LT(r.first_reset_s, 4 + StuckWatch::kStuckAfterS);
  EXPECT_GT(r.along_road_after, 0.9);
}

TEST(WrongWayReset, APersonsCarGoingTheWrongWayIsLeftToTurnRound) {
  EXPECT_EQ(reverseFromTheGrid(true).resets, 0);
}

}  // namespace redline
