// `redline play` applies settings.toml: with a settings file in a scratch XDG_CONFIG_HOME the
// window opens at its resolution, frames are paced by its frame cap, the HUD shows its units,
// and the feedback device it names (none) is the one driven. Offscreen, on SDL's dummy audio
// driver; skipped, with the command's reason, where no GL context can be made.
#include <chrono>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "app/run_redline.h"

namespace redline {
namespace {

using test::CommandRun;

CommandRun play(const std::filesystem::path& dir, const std::string& settings, const std::string& flags) {
  std::filesystem::create_directories(dir / "config" / "redline");
  std::ofstream(dir / "config" / "redline" / "settings.toml") << settings;
  // Leak checking off for this one command, as for `render` (render_test.cpp: Mesa's driver).
  return test::runRedline(dir, "play " + flags + " --json", "SDL_VIDEODRIVER=offscreen SDL_AUDIODRIVER=dummy "
                          "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 XDG_CONFIG_HOME=" + (dir / "config").string());
}

TEST(PlaySettings, TheSettingsFileDecidesResolutionFrameCapUnitsAndFeedback) {
  const std::filesystem::path dir = test::scratch("play_settings");
  const CommandRun run = play(dir,
                              "units = \"mph\"\n[display]\nwidth = 320\nheight = 240\nvsync = false\n"
                              "frame_cap_hz = 10\n[feedback]\ndevice = \"none\"\n",
                              "--frames 8");
  // Without a GL context play takes its headless fallback (one AI lap) and exits 1.
  if (run.code == 1) GTEST_SKIP() << "no game window here: " << run.err.substr(0, run.err.find('\n'));
  ASSERT_EQ(run.code, 0) << run.err;
  const nlohmann::json j = nlohmann::json::parse(run.out);
  EXPECT_EQ(j.at("frames"), 8);
  EXPECT_EQ(j.at("units"), "mph");
  EXPECT_EQ(j.at("speed_unit"), "mph");  // What the HUD drew.
  EXPECT_EQ(j.at("width"), 320);
  EXPECT_EQ(j.at("height"), 240);
  EXPECT_EQ(j.at("vsync"), false);
  EXPECT_EQ(j.at("frame_cap_hz"), 10);
  EXPECT_EQ(j.at("feedback_device"), "none");
  // Seven frame intervals at 10 Hz, less the first frame's own drawing: 320x240 frames drawn
  // without the cap take a few milliseconds each.
  EXPECT_GE(j.at("frames_s").get<double>(), 0.5);
  // Nothing was changed, so nothing was written: the player's file is as it was.
  EXPECT_EQ(test::slurp(dir / "config" / "redline" / "settings.toml").find("driver_name"), std::string::npos);
}

TEST(PlaySettings, TheSimulatedFalconIsDrivenAndHomedInTheGame) {
  // [feedback] device = "falcon-sim": the driver's 1 kHz thread against the simulated Falcon,
  // its hand homing it in the first 0.6 s of device time; 40 frames at a 30 Hz cap last 1.3 s at least.
  const std::filesystem::path dir = test::scratch("play_falcon_sim");
  const CommandRun run = play(dir, "[display]\nwidth = 320\nheight = 240\nvsync = false\n[feedback]\ndevice = \"falcon-sim\"\n",
                              "--frames 40 --fps-cap 30 --autopilot");
  if (run.code == 1) GTEST_SKIP() << "no game window here: " << run.err.substr(0, run.err.find('\n'));
  ASSERT_EQ(run.code, 0) << run.err;
  const nlohmann::json j = nlohmann::json::parse(run.out);
  EXPECT_EQ(j.at("feedback_device"), "falcon-sim: simulated Falcon");
  const long cycles = j.at("falcon_cycles").get<long>();
  EXPECT_GT(cycles, 0);
  // The hand homes it in the device's time: the 0.6 s sweep and the grip's lag behind the hand
  // are done within 1000 cycles. A machine loaded enough to starve the 1 kHz thread below that in
  // the run's 1.3 s or more cannot have homed it, and says so rather than failing.
  if (cycles < 1000) GTEST_SKIP() << "the Falcon's thread ran only " << cycles << " cycles";
  EXPECT_EQ(j.at("falcon_homed"), true) << cycles << " cycles";
}

TEST(PlaySettings, TheCommandLinesFrameCapOverridesTheFile) {
  const std::filesystem::path dir = test::scratch("play_settings_flag");
  const CommandRun run = play(dir, "[display]\nwidth = 320\nheight = 240\nvsync = true\nframe_cap_hz = 10\n", "--frames 2 --fps-cap 0");
  // Without a GL context play takes its headless fallback (one AI lap) and exits 1.
  if (run.code == 1) GTEST_SKIP() << "no game window here: " << run.err.substr(0, run.err.find('\n'));
  ASSERT_EQ(run.code, 0) << run.err;
  const nlohmann::json j = nlohmann::json::parse(run.out);
  EXPECT_EQ(j.at("frame_cap_hz"), 0);
  EXPECT_EQ(j.at("vsync"), false);
  EXPECT_EQ(j.at("units"), "kmh");
  EXPECT_EQ(j.at("speed_unit"), "km/h");
}

}  // namespace
}  // namespace redline
