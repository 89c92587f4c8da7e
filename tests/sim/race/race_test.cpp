#include "sim/race/race.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

#include "assets/track_builder.h"
#include "assets/track_spec.h"
#include "test_car.h"

namespace redline {
namespace {

const Track& defaultTrack() {
  static const Track track =
      buildTrack(loadTrackSpec(std::string(REDLINE_DATA_DIR) + "/tracks/greeble_city.toml").value())
          .value();
  return track;
}

const Track& shippedTrack(const std::string& name) {
  static std::map<std::string, Track> tracks;
  auto it = tracks.find(name);
  if (it == tracks.end()) {
    const std::string path = std::string(REDLINE_DATA_DIR) + "/tracks/" + name + ".toml";
    it = tracks.emplace(name, buildTrack(loadTrackSpec(path).value()).value()).first;
  }
  return it->second;
}

struct TrackAndModel {
  std::string track;
  VehicleModel model;
};

void PrintTo(const TrackAndModel& p, std::ostream* os) {
  *os << p.track << (p.model == VehicleModel::Sim ? " sim" : " classic");
}

class EveryShippedTrackAndModel : public ::testing::TestWithParam<TrackAndModel> {};

}  // namespace

// Issue 3: "completes laps on every shipped track ... with no wall contact, for any car and
// model". The start is the hard part for the classic model: off a grid slot 3 m from the line,
// its rigid tires turn a swerve onto the line straight into the wall.
TEST_P(EveryShippedTrackAndModel, TheAiLapsWithoutTouchingAWall) {
  RaceOptions options;
  options.model = GetParam().model;
  const RaceResult r = runRace(shippedTrack(GetParam().track), test::shippedR8(), options);
  ASSERT_EQ(r.cars.size(), 1u);
  EXPECT_TRUE(r.cars[0].finished);
  EXPECT_EQ(r.cars[0].wall_hits, 0);
  EXPECT_EQ(r.cars[0].resets, 0);
  EXPECT_EQ(r.cars[0].wrong_way_events, 0);
}

INSTANTIATE_TEST_SUITE_P(
    Race, EveryShippedTrackAndModel,
    ::testing::Values(TrackAndModel{"greeble_city", VehicleModel::Sim},
                      TrackAndModel{"greeble_city", VehicleModel::Classic},
                      TrackAndModel{"hill_circuit", VehicleModel::Sim},
                      TrackAndModel{"hill_circuit", VehicleModel::Classic},
                      TrackAndModel{"proving_ground", VehicleModel::Sim},
                      TrackAndModel{"proving_ground", VehicleModel::Classic}),
    [](const ::testing::TestParamInfo<TrackAndModel>& p) {
      const std::string track = p.param.track == "greeble_city"  ? "GreebleCity"
                                : p.param.track == "hill_circuit" ? "HillCircuit"
                                                                  : "ProvingGround";
      return track + (p.param.model == VehicleModel::Sim ? "Sim" : "Classic");
    });

// The proving ground's grid lies where its last turn's banking eases out: a slot beside the
// centre is above or below it, and a car set down at the centre's height starts inside the road.
TEST(Race, GridSlotsSitOnABankedRoad) {
  const Track& track = shippedTrack("proving_ground");
  double most_off_centre_m = 0;
  for (int slot = 0; slot < 24; ++slot) {
    const Pose pose = track.gridPose(slot);
    const CenterlinePoint& p = track.centerline[track.centerline.nearest(pose.ground)];
    const double left = track.centerline.lateralOffset(track.centerline.nearest(pose.ground), pose.ground);
    EXPECT_NEAR(pose.ground.z, p.surfaceZ(left), 0.02) << "slot " << slot;
    most_off_centre_m = std::max(most_off_centre_m, std::fabs(pose.ground.z - p.position.z));
  }
  EXPECT_GT(most_off_centre_m, 0.1) << "the grid is not on a banked stretch: the test shows nothing";
}

TEST(Race, TheAiLapsTheDefaultTrackCleanlyAndConsistently) {
  RaceOptions options;
  options.laps = 3;
  const RaceResult r = runRace(defaultTrack(), test::shippedR8(), options);
  ASSERT_EQ(r.cars.size(), 1u);
  const CarRaceResult& c = r.cars[0];
  ASSERT_TRUE(c.finished);
  ASSERT_EQ(c.laps.size(), 3u);
  // The flying laps within 0.5 % of each other (issue 18's figure). Lap 1 starts off the
  // rolling start's 108 km/h cap, where the later laps cross the line at the pace of the last
  // bend (150 km/h for the AI at its limit): within 2 %.
  double lo = 1e9, hi = 0;
  for (std::size_t i = 1; i < c.laps.size(); ++i) {
    lo = std::min(lo, c.laps[i].time_s);
    hi = std::max(hi, c.laps[i].time_s);
  }
  EXPECT_LT(hi / lo, 1.005);
  EXPECT_LT(c.laps[0].time_s / lo, 1.02);
  EXPECT_EQ(c.wall_hits, 0);
  EXPECT_EQ(c.wrong_way_events, 0);
  EXPECT_EQ(c.resets, 0);
  // Competitive: an average above 110 km/h round a 3.6 km lap with a 42 m hairpin.
  EXPECT_LT(*c.best_lap_s, defaultTrack().centerline.length() / (110 / 3.6));
}

TEST(Race, TheSameRaceGivesTheSameState) {
  RaceOptions options;
  options.cars = 2;
  EXPECT_EQ(runRace(defaultTrack(), test::shippedR8(), options).state_hash,
            runRace(defaultTrack(), test::shippedR8(), options).state_hash);
}

// Issue 3: "with several cars it avoids the others". Six cars off a two-column grid merge
// onto one line, follow, and finish without touching one another or a wall, on either model.
class APackOnTheDefaultTrack : public ::testing::TestWithParam<VehicleModel> {};

TEST_P(APackOnTheDefaultTrack, FinishesWithoutContact) {
  RaceOptions options;
  options.cars = 6;
  options.model = GetParam();
  const RaceResult r = runRace(defaultTrack(), test::shippedR8(), options);
  ASSERT_EQ(r.cars.size(), 6u);
  for (std::size_t i = 0; i < r.cars.size(); ++i) {
    const CarRaceResult& c = r.cars[i];
    EXPECT_TRUE(c.finished) << "car " << i;
    EXPECT_EQ(c.car_contacts, 0) << "car " << i;
    EXPECT_EQ(c.wall_hits, 0) << "car " << i;
    EXPECT_EQ(c.resets, 0) << "car " << i;
  }
}

INSTANTIATE_TEST_SUITE_P(BothModels, APackOnTheDefaultTrack,
                         ::testing::Values(VehicleModel::Sim, VehicleModel::Classic),
                         [](const ::testing::TestParamInfo<VehicleModel>& i) {
                           return std::string(i.param == VehicleModel::Sim ? "Sim" : "Classic");
                         });

}  // namespace redline
