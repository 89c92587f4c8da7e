// `redline play --players N` (issue 20 item 1, split screen) offscreen: two players' cars driven
// by the autopilot through the split-screen window's own loop beside two AI cars, every car
// classified, each player's place in the JSON's "players" and each one's laps in the records
// under their own name; bad --players and --names exit 2 with one line. On the short test loop
// (about 30 s a lap), so the race stays within a minute or two on a loaded two-core machine.

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <set>

#include "app/run_redline.h"

namespace redline {
namespace {

using test::CommandRun;

CommandRun play(const std::string& suite, const std::string& args) {
  const std::filesystem::path dir = test::scratch(suite);
  std::filesystem::create_directories(dir);
  return test::runRedline(dir, args,
                          "SDL_VIDEODRIVER=offscreen ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 XDG_CONFIG_HOME=" +
                              (dir / "config").string() + " XDG_DATA_HOME=" + (dir / "data").string());
}

bool noWindow(const CommandRun& r) { return r.err.find("cannot open the game window") != std::string::npos; }

const std::string kShortLoop = std::string(REDLINE_TEST_DATA_DIR) + "/tracks/short_loop.toml";

TEST(PlaySplit, TwoPlayersAndTwoAiCarsRaceToTheFlagAndAllAreClassified) {
  const std::filesystem::path db = test::scratch("play_split") / "records.db";
  std::filesystem::remove(db);
  const CommandRun r = play("play_split", "play --players 2 --mode race --opponents 2 --laps 1 --autopilot --json --fps-cap 0 "
                                          "--names Ann,Bob --db " + db.string() + " --track " + kShortLoop);
  if (noWindow(r)) GTEST_SKIP() << r.err;
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["mode"], "race");
  EXPECT_EQ(j["split_players"], 2);
  const nlohmann::json& race = j["race"];
  EXPECT_TRUE(race["finished"].get<bool>());
  EXPECT_EQ(race["phase"], "done");
  EXPECT_EQ(race["cars"], 4);
  ASSERT_EQ(race["classification"].size(), 4u);
  std::set<int> positions;
  std::set<std::string> names;
  for (const nlohmann::json& c : race["classification"]) {
    EXPECT_TRUE(c["classified"].get<bool>()) << c.dump();
    EXPECT_EQ(c["status"], "finished") << c.dump();
    positions.insert(c["position"].get<int>());
    names.insert(c["name"].get<std::string>());
  }
  EXPECT_EQ(positions, (std::set<int>{1, 2, 3, 4}));
  EXPECT_EQ(names.count("Ann"), 1u);
  EXPECT_EQ(names.count("Bob"), 1u);

  // Each player: their own car, place, name and viewport (top and bottom halves of the window).
  ASSERT_EQ(j["players"].size(), 2u);
  std::set<int> cars;
  for (std::size_t k = 0; k < 2; ++k) {
    const nlohmann::json& p = j["players"][k];
    EXPECT_EQ(p["name"], k == 0 ? "Ann" : "Bob");
    EXPECT_TRUE(p["classified"].get<bool>());
    EXPECT_EQ(p["status"], "finished");
    const int car = p["car"].get<int>();
    cars.insert(car);
    const nlohmann::json& row = race["classification"][static_cast<std::size_t>(p["position"].get<int>() - 1)];
    EXPECT_EQ(row["car"], car);
    EXPECT_EQ(row["name"], p["name"]);
    EXPECT_GE(p["laps_stored"].get<int>(), 1) << p.dump();
    const nlohmann::json& v = p["viewport_px"];
    EXPECT_EQ(v[0], 0);
    EXPECT_EQ(v[1].get<int>(), k == 0 ? 0 : j["height"].get<int>() / 2);
    EXPECT_EQ(v[2], j["width"]);
  }
  EXPECT_EQ(cars.size(), 2u);
  // The players' cars are the last two on the grid, behind the AI.
  EXPECT_EQ(*cars.begin(), 2);

  // Each player's lap is in the records under their own name.
  const CommandRun board = play("play_split", "leaderboard --db " + db.string() + " --track " + kShortLoop + " --json");
  ASSERT_EQ(board.code, 0) << board.err;
  EXPECT_NE(board.out.find("\"Ann\""), std::string::npos) << board.out;
  EXPECT_NE(board.out.find("\"Bob\""), std::string::npos) << board.out;
}

TEST(PlaySplit, BadPlayerCountsAndNamesExitTwoWithOneLine) {
  for (const char* players : {"0", "5", "-1"}) {
    const CommandRun r = play("play_split_bad", std::string("play --players ") + players + " --frames 1");
    EXPECT_EQ(r.code, 2) << players << ": " << r.err;
    EXPECT_NE(r.err.find("--players"), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
  const CommandRun word = play("play_split_bad", "play --players two --frames 1");
  EXPECT_EQ(word.code, 2) << word.err;
  const CommandRun twice = play("play_split_bad", "play --players 2 --names Ann,Ann --frames 1");
  EXPECT_EQ(twice.code, 2) << twice.err;
  EXPECT_NE(twice.err.find("--names"), std::string::npos) << twice.err;
}

}  // namespace
}  // namespace redline
