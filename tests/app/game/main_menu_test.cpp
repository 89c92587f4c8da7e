// The main menu's track and car lists: each shown by its file's name, not its id; the id is
// still what a session and the CLI's --track and --car are given.

#include "app/game/main_menu.h"

#include <gtest/gtest.h>

#include "assets/data_paths.h"

namespace redline {
namespace {

TEST(MainMenu, ListsEachShippedTrackByItsSpecsName) {
  EXPECT_EQ(trackMenuLabel("greeble_city"), "Greeble City");
  EXPECT_EQ(trackMenuLabel("proving_ground"), "Proving Ground");
  for (const std::string& id : shippedTracks()) {
    const std::string label = trackMenuLabel(id);
    EXPECT_FALSE(label.empty()) << id;
    EXPECT_NE(label, id) << "shown by its id";
  }
}

TEST(MainMenu, ATrackGivenByItsPathIsShownByItsNameToo) {
  // tests/data/tracks/short_loop.toml: name = "Short Loop".
  EXPECT_EQ(trackMenuLabel(std::string(REDLINE_TEST_DATA_DIR) + "/tracks/short_loop.toml"), "Short Loop");
}

TEST(MainMenu, ATrackWhoseSpecCannotBeReadIsShownByItsId) {
  EXPECT_EQ(trackMenuLabel("no_such_track_here"), "no_such_track_here");
}

TEST(MainMenu, ListsEachShippedCarByItsFilesName) {
  EXPECT_EQ(carMenuLabel("audi_r8"), "Audi R8 4.2 FSI quattro (2008)");
  for (const std::string& id : shippedCars()) {
    EXPECT_FALSE(carMenuLabel(id).empty()) << id;
    EXPECT_NE(carMenuLabel(id), id) << "shown by its id";
  }
  EXPECT_EQ(carMenuLabel("no_such_car_here"), "no_such_car_here");
}

}  // namespace
}  // namespace redline
