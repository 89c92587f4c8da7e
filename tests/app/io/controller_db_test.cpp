// data/gamecontrollerdb.txt through SDL: the shipped file loads without a warning, and a
// missing or malformed one is a one-line warning naming the file, never a crash. Skipped,
// saying why, where SDL cannot start its controller subsystem.
#include "app/io/controller_db.h"

#include <SDL.h>

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "app/run_redline.h"

namespace redline {
namespace {

class ControllerDbTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (SDL_Init(SDL_INIT_GAMECONTROLLER) != 0) GTEST_SKIP() << "no SDL controller subsystem: " << SDL_GetError();
  }
  void TearDown() override { SDL_Quit(); }
};

TEST_F(ControllerDbTest, TheShippedFileLoadsWithoutAWarning) {
  const std::filesystem::path shipped = std::filesystem::path(REDLINE_DATA_DIR) / "gamecontrollerdb.txt";
  ASSERT_TRUE(std::filesystem::exists(shipped));
  EXPECT_EQ(loadControllerMappings(shipped), std::nullopt);
}

TEST_F(ControllerDbTest, AMissingOrMalformedFileIsAWarningNamingIt) {
  const std::filesystem::path dir = test::scratch("controller_db");
  const std::optional<std::string> missing = loadControllerMappings(dir / "none.txt");
  ASSERT_TRUE(missing);
  EXPECT_NE(missing->find("none.txt"), std::string::npos);
  const std::filesystem::path junk = dir / "junk.txt";
  std::ofstream(junk) << "# header\nthis is not a mapping\n\x01\x02\x03,\xff\n";
  const std::optional<std::string> bad = loadControllerMappings(junk);
  ASSERT_TRUE(bad);
  EXPECT_NE(bad->find("junk.txt"), std::string::npos);
  EXPECT_EQ(bad->find('\n'), std::string::npos);
}

}  // namespace
}  // namespace redline
