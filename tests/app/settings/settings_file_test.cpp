#include "app/settings/settings_file.h"
#include "app/settings/settings_keys.h"
#include "scratch_dir.h"

#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <type_traits>
#include <variant>

#include <gtest/gtest.h>

namespace redline {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  return test::scratchDir("settings/" + name, true);
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void write(const fs::path& p, const std::string& bytes) { std::ofstream(p, std::ios::binary) << bytes; }

TEST(SettingsFile, AMissingFileGivesTheDefaultsWithoutAWarning) {
  const LoadedSettings l = loadSettings(scratch("missing") / "settings.toml");
  EXPECT_TRUE(l.warnings.empty());
  EXPECT_EQ(l.settings.display.width_px, 1280);
  EXPECT_EQ(l.settings.controls.bindings.size(), defaultBindings().size());
}

TEST(SettingsFile, TheFalconsKeysRoundTrip) {
  Settings s;
  s.feedback_device = FeedbackDevice::Falcon;
  s.falcon_firmware = "/home/me/novint/test_firmware.bin";
  s.falcon.x_gain = 0.75;
  s.falcon.z_gain = 1.5;
  s.falcon.max_force_N = 6.5;
  s.falcon.invert_x = true;
  s.falcon.centre_x_m = 0.004;
  s.falcon.centre_z_m = -0.0025;
  s.falcon.deadzone_m = 0.005;
  const fs::path path = scratch("falcon") / "settings.toml";
  ASSERT_TRUE(saveSettings(path, s));
  const LoadedSettings l = loadSettings(path);
  EXPECT_TRUE(l.warnings.empty()) << l.warnings.front();
  EXPECT_EQ(settingsToml(l.settings), settingsToml(s));
  EXPECT_EQ(l.settings.feedback_device, FeedbackDevice::Falcon);
  EXPECT_EQ(l.settings.falcon_firmware, s.falcon_firmware);
  EXPECT_DOUBLE_EQ(l.settings.falcon.x_gain, 0.75);
  EXPECT_DOUBLE_EQ(l.settings.falcon.z_gain, 1.5);
  EXPECT_DOUBLE_EQ(l.settings.falcon.max_force_N, 6.5);
  EXPECT_TRUE(l.settings.falcon.invert_x);
  EXPECT_FALSE(l.settings.falcon.invert_z);
  EXPECT_DOUBLE_EQ(l.settings.falcon.centre_x_m, 0.004);
  EXPECT_DOUBLE_EQ(l.settings.falcon.centre_z_m, -0.0025);
  EXPECT_DOUBLE_EQ(l.settings.falcon.deadzone_m, 0.005);
  EXPECT_NE(settingsToml(s).find("[feedback.falcon]"), std::string::npos);
}

TEST(SettingsFile, EverySettingRoundTrips) {
  Settings s;
  s.display = {2560, 1440, true, false, 144};
  s.controls.steer_axis = {0.07, 0.93, 1.7, true};
  s.controls.brake_axis.gamma = 2.2;
  s.controls.keyboard.steer_rate_per_s = 3.3;
  s.controls.bindings[0].sources = {*bindingFromText("key:J"), *bindingFromText("axis:leftx-@0300abcd")};
  s.feedback.gain = 1.4;
  s.feedback.aligning_strength = 0.45;
  s.feedback.rumble_strength = 0.0;
  s.audio = {0.5, 0.25, 0.125, 1.0};
  s.audio.effects = 0.375;
  s.feedback_device = FeedbackDevice::Rumble;
  s.units = SpeedUnits::Mph;
  s.driver_name = "Zoë \"Z\" O'Neil";
  const fs::path path = scratch("roundtrip") / "sub" / "settings.toml";  // The folder is made.
  ASSERT_TRUE(saveSettings(path, s));
  const LoadedSettings l = loadSettings(path);
  EXPECT_TRUE(l.warnings.empty()) << l.warnings.front();
  EXPECT_EQ(settingsToml(l.settings), settingsToml(s));
  EXPECT_EQ(l.settings.display.frame_cap_hz, 144);
  EXPECT_TRUE(l.settings.controls.steer_axis.inverted);
  EXPECT_DOUBLE_EQ(l.settings.controls.steer_axis.gamma, 1.7);
  EXPECT_EQ(l.settings.controls.bindings[0].sources, s.controls.bindings[0].sources);
  EXPECT_DOUBLE_EQ(l.settings.feedback.gain, 1.4);
  EXPECT_DOUBLE_EQ(l.settings.audio.tires, 0.125);
  EXPECT_DOUBLE_EQ(l.settings.audio.effects, 0.375);
  EXPECT_EQ(l.settings.feedback_device, FeedbackDevice::Rumble);
  EXPECT_EQ(l.settings.units, SpeedUnits::Mph);
  EXPECT_EQ(l.settings.driver_name, s.driver_name);
  // No temporary is left beside it.
  int files = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(path.parent_path())) ++files;
  EXPECT_EQ(files, 1);
}

TEST(SettingsFile, ACorruptFileIsMovedAsideWithItsBytesAndTheDefaultsAreUsed) {
  const fs::path dir = scratch("corrupt");
  const fs::path path = dir / "settings.toml";
  const std::string bytes = "[display]\nwidth = 1920\nheight = = 1080\n# the rest of a file\n";
  write(path, bytes);
  const LoadedSettings l = loadSettings(path);
  ASSERT_EQ(l.warnings.size(), 1u);
  EXPECT_EQ(l.warnings[0].find('\n'), std::string::npos);
  EXPECT_NE(l.warnings[0].find(path.string() + ":3"), std::string::npos) << l.warnings[0];
  EXPECT_NE(l.warnings[0].find("settings.toml.bak"), std::string::npos) << l.warnings[0];
  EXPECT_EQ(l.settings.display.width_px, 1280);
  EXPECT_FALSE(fs::exists(path));
  EXPECT_EQ(slurp(dir / "settings.toml.bak"), bytes);
  // A second corrupt file does not overwrite the first backup.
  write(path, "not = [toml");
  loadSettings(path);
  EXPECT_EQ(slurp(dir / "settings.toml.bak"), bytes);
  EXPECT_EQ(slurp(dir / "settings.toml.bak.1"), "not = [toml");
}

TEST(SettingsFile, BadValuesWarnWithFileLineKeyAndExpectedAndKeepTheirDefault) {
  const std::string text =
      "units = \"furlongs\"\n"                 // 1
      "[display]\n"                            // 2
      "width = 1920\n"                         // 3
      "height = -5\n"                          // 4
      "vsync = \"yes\"\n"                      // 5
      "[feedback]\n"                           // 6
      "gain = 7.5\n"                           // 7
      "lateral = 0.4\n"                        // 8
      "[controls.steer_axis]\n"                // 9
      "deadzone = 0.95\n"                      // 10
      "[controls.bindings]\n"                  // 11
      "gear_up = [\"key:\"]\n"                 // 12
      "gear_down = [\"key:PageDown\"]\n"       // 13
      "[audio]\n"                              // 14
      "volume = 1\n";                          // 15
  const LoadedSettings l = parseSettings(text, "s.toml");
  const Settings d;
  EXPECT_EQ(l.settings.display.width_px, 1920);  // Good values in the same table are kept.
  EXPECT_EQ(l.settings.display.height_px, d.display.height_px);
  EXPECT_EQ(l.settings.display.vsync, d.display.vsync);
  EXPECT_DOUBLE_EQ(l.settings.feedback.gain, d.feedback.gain);
  EXPECT_DOUBLE_EQ(l.settings.feedback.lateral_strength, 0.4);
  EXPECT_DOUBLE_EQ(l.settings.controls.steer_axis.deadzone, d.controls.steer_axis.deadzone);
  EXPECT_EQ(l.settings.units, SpeedUnits::Kmh);
  EXPECT_EQ(l.settings.controls.bindings[static_cast<int>(Control::GearUp)].sources,
            d.controls.bindings[static_cast<int>(Control::GearUp)].sources);
  EXPECT_EQ(bindingText(l.settings.controls.bindings[static_cast<int>(Control::GearDown)].sources.at(0)), "key:PageDown");
  const std::vector<std::string> expected_starts = {
      "s.toml:4: key 'display.height': expected an integer in [200, 16384], got -5",
      "s.toml:5: key 'display.vsync': expected true or false",
      "s.toml:7: key 'feedback.gain': expected a number in [0, 2], got 7.5",
      "s.toml:10: key 'controls.steer_axis.deadzone': expected a number in [0, 0.9] (fraction of travel), got 0.95;",
      "s.toml:12: key 'controls.bindings.gear_up': expected an array of bindings",
      "s.toml:15: key 'audio.volume': not a setting; ignored",
      "s.toml:1: key 'units': expected \"kmh\" or \"mph\", got 'furlongs'",
  };
  ASSERT_EQ(l.warnings.size(), expected_starts.size());
  for (const std::string& start : expected_starts) {
    bool found = false;
    for (const std::string& w : l.warnings) found = found || w.rfind(start, 0) == 0;
    EXPECT_TRUE(found) << "no warning starting " << start << " in:\n" << [&] { std::string all; for (const std::string& w : l.warnings) all += w + "\n"; return all; }();
  }
}

// display.render_scale (render/render_scale.h): 0.25 to 1, or 0 for the quality preset's own;
// anything else warns with the file, line and what was expected, and keeps the preset's.
TEST(SettingsFile, TheRenderScaleIsAFractionOrThePresetsAndBadValuesWarn) {
  EXPECT_EQ(Settings{}.display.render_scale, 0.0);
  EXPECT_EQ(parseSettings("[display]\nrender_scale = 0.6\n", "s.toml").settings.display.render_scale, 0.6);
  EXPECT_EQ(parseSettings("[display]\nrender_scale = 1\n", "s.toml").settings.display.render_scale, 1.0);
  const LoadedSettings zero = parseSettings("[display]\nrender_scale = 0\n", "s.toml");
  EXPECT_TRUE(zero.warnings.empty());
  EXPECT_EQ(zero.settings.display.render_scale, 0.0);
  for (const char* bad : {"0.1", "1.5", "-1", "\"half\"", "true"}) {
    const LoadedSettings l = parseSettings(std::string("[display]\nrender_scale = ") + bad + "\n", "s.toml");
    ASSERT_EQ(l.warnings.size(), 1u) << bad;
    EXPECT_EQ(l.warnings[0].rfind("s.toml:2: key 'display.render_scale': expected a number in [0.25, 1]", 0), 0u)
        << l.warnings[0];
    EXPECT_NE(l.warnings[0].find("0, the quality preset's"), std::string::npos) << l.warnings[0];
    EXPECT_EQ(l.settings.display.render_scale, 0.0) << bad;
  }
}

TEST(SettingsFile, DefaultPathFollowsXdgThenHome) {
  const char* old_xdg = std::getenv("XDG_CONFIG_HOME");
  const std::string saved = old_xdg ? old_xdg : "";
  ::setenv("XDG_CONFIG_HOME", "/x/cfg", 1);
  EXPECT_EQ(defaultSettingsPath(), fs::path("/x/cfg/redline/settings.toml"));
  ::unsetenv("XDG_CONFIG_HOME");
  ::setenv("HOME", std::getenv("HOME") ? std::getenv("HOME") : "/home/u", 1);
  EXPECT_EQ(defaultSettingsPath(), fs::path(std::getenv("HOME")) / ".config/redline/settings.toml");
  ::setenv("XDG_CONFIG_HOME", "relative/cfg", 1);  // The XDG spec: a relative path is ignored.
  EXPECT_EQ(defaultSettingsPath(), fs::path(std::getenv("HOME")) / ".config/redline/settings.toml");
  ::unsetenv("XDG_CONFIG_HOME");
  if (old_xdg) ::setenv("XDG_CONFIG_HOME", saved.c_str(), 1);
}

TEST(SettingsFile, AnUnknownFeedbackDeviceWarnsAndKeepsAuto) {
  const LoadedSettings l = parseSettings("[feedback]\ndevice = \"novint\"\n", "settings.toml");
  ASSERT_EQ(l.warnings.size(), 1u);
  EXPECT_NE(l.warnings[0].find("settings.toml:2: key 'feedback.device'"), std::string::npos) << l.warnings[0];
  EXPECT_EQ(l.settings.feedback_device, FeedbackDevice::Auto);
  EXPECT_EQ(parseSettings("[feedback]\ndevice = \"none\"\n", "s.toml").settings.feedback_device, FeedbackDevice::None);
  EXPECT_EQ(parseSettings("[feedback]\ndevice = \"falcon\"\n", "s.toml").settings.feedback_device, FeedbackDevice::Falcon);
}

// The reader and the writer share one table (settings_keys.h): every key in it, set to a value
// other than its default, is written under its name and read back to the same field.
TEST(SettingsFile, EveryKeyOfTheTableIsWrittenAndReadBack) {
  for (const SettingKey& key : settingKeys()) {
    Settings s;
    std::visit(
        [&](const auto& type) {
          using Type = std::decay_t<decltype(type)>;
          if constexpr (std::is_same_v<Type, NumberKey>) {
            const Bounds b = type.bounds(s);
            type.field(s) = type.field(s) == b.hi ? (b.lo + b.hi) / 2 : b.hi;
          } else if constexpr (std::is_same_v<Type, IntegerKey>) {
            type.field(s) = type.field(s) == type.max ? type.min : type.max;
          } else if constexpr (std::is_same_v<Type, BooleanKey>) {
            type.field(s) = !type.field(s);
          } else if constexpr (std::is_same_v<Type, TextKey>) {
            ASSERT_TRUE(type.parse(key.name == "driver_name" ? "Ayrton"
                                   : key.name == "units"     ? "mph"
                                   : key.name == "quality"   ? "ultra"
                                   : key.name == "time_of_day" ? "evening"
                                                             : "none",
                                   s))
                << key.name;
          } else {
            s.controls.bindings[0].sources = {*bindingFromText("key:J")};
          }
        },
        key.type);
    const std::string text = settingsToml(s);
    const LoadedSettings l = parseSettings(text, "s.toml");
    EXPECT_TRUE(l.warnings.empty()) << key.table << "." << key.name << ": " << l.warnings.front();
    EXPECT_EQ(settingsToml(l.settings), text) << key.table << "." << key.name;
    EXPECT_NE(text, settingsToml(Settings{})) << key.table << "." << key.name << " is not written";
  }
}

// Doubles in their shortest round-trip form, as a player would write them: 0.03, not
// 0.029999999999999999; a whole number stays a TOML float.
TEST(SettingsFile, NumbersAreWrittenInTheirShortestForm) {
  Settings s;
  s.feedback.gain = 0.03;
  s.audio.master = 1.0;
  s.controls.keyboard.steer_rate_per_s = 2.5;
  const std::string text = settingsToml(s);
  EXPECT_NE(text.find("\ngain = 0.03\n"), std::string::npos) << text;
  EXPECT_NE(text.find("\nmaster = 1.0\n"), std::string::npos) << text;
  EXPECT_NE(text.find("\nsteer_rate_per_s = 2.5\n"), std::string::npos) << text;
  EXPECT_EQ(parseSettings(text, "s.toml").settings.feedback.gain, 0.03);
}

// Every double the menu can hold reads back bit for bit, written in as few digits as that
// takes: a value one ulp off 0.03 is not written as 0.03.
TEST(SettingsFile, EveryNumberRoundTripsInItsShortestForm) {
  std::mt19937_64 dice(16);
  std::uniform_real_distribution<double> in_range(0.0, 2.0);
  std::vector<double> values = {0.0, 0.1, 0.2, 0.3, 1.0 / 3.0, 2.0, 0.03, std::nextafter(0.03, 1.0),
                                std::nextafter(0.03, 0.0), 5e-324, 1e-300};
  for (int i = 0; i < 2000; ++i) values.push_back(in_range(dice));
  for (const double v : values) {
    Settings s;
    s.feedback.gain = v;
    const std::string text = settingsToml(s);
    const LoadedSettings back = parseSettings(text, "s.toml");
    ASSERT_TRUE(back.warnings.empty()) << v << ": " << back.warnings.front();
    ASSERT_EQ(back.settings.feedback.gain, v) << text;
    // Shortest: one digit fewer of the written mantissa does not read back as the same value.
    const std::size_t at = text.find("\ngain = ") + 8;
    const std::string written = text.substr(at, text.find('\n', at) - at);
    const std::size_t digits = written.find_first_of("e") == std::string::npos ? written.size() : written.find('e');
    if (digits > 3 && written.find('e') == std::string::npos) {
      const std::string shorter = written.substr(0, digits - 1);
      EXPECT_NE(std::strtod(shorter.c_str(), nullptr), v) << written << " has a digit too many";
    }
  }
}

// The name typed into the prompt and the controls overlay's "seen" are written when they happen;
// the menu's copy, loaded at the start, keeps them when it saves (the typed name was lost).
TEST(SettingsFile, TheMenusSaveKeepsTheKeysSavedElsewhere) {
  const fs::path path = scratch("elsewhere") / "settings.toml";
  Settings at_start;  // What the game loaded: no name yet.
  Settings typed = at_start;
  typed.driver_name = "Ayrton";
  typed.controls_help_seen = true;
  ASSERT_TRUE(saveSettings(path, typed));  // The prompt's save.
  Settings menu = at_start;
  menu.display.vsync = !menu.display.vsync;  // V pressed: the menu's copy is saved.
  keepKeysSavedElsewhere(menu, loadSettings(path).settings);
  ASSERT_TRUE(saveSettings(path, menu));
  const Settings now = loadSettings(path).settings;
  EXPECT_EQ(now.driver_name, "Ayrton");
  EXPECT_TRUE(now.controls_help_seen);
  EXPECT_EQ(now.display.vsync, !at_start.display.vsync);
}

// Split screen's keyboard halves (input/split_controls.h) are tables of their own: a player's key
// read back as written, the other player's half left at its default, and both written out.
std::vector<std::string> bindingTexts(const std::vector<ControlBindings>& bindings) {
  std::vector<std::string> out;
  for (const ControlBindings& cb : bindings) {
    std::string line(controlName(cb.control));
    for (const Binding& b : cb.sources) line += " " + bindingText(b);
    out.push_back(line);
  }
  return out;
}

TEST(SettingsFile, SplitScreensKeyboardHalvesAreReadAndWritten) {
  const LoadedSettings l = parseSettings("[split.player2]\nthrottle = [\"key:I\"]\n", "s.toml");
  EXPECT_TRUE(l.warnings.empty());
  const Settings d;
  for (const ControlBindings& cb : l.settings.split.player2) {
    if (cb.control == Control::Throttle) {
      ASSERT_EQ(cb.sources.size(), 1u);
      EXPECT_EQ(bindingText(cb.sources[0]), "key:I");
    }
  }
  EXPECT_EQ(bindingTexts(l.settings.split.player1), bindingTexts(d.split.player1));
  EXPECT_EQ(bindingTexts(l.settings.controls.bindings), bindingTexts(d.controls.bindings));  // [controls.bindings] untouched.
  const fs::path path = scratch("split") / "settings.toml";
  ASSERT_TRUE(saveSettings(path, l.settings));
  const std::string text = slurp(path);
  EXPECT_NE(text.find("[split.player1]"), std::string::npos);
  EXPECT_NE(text.find("[split.player2]"), std::string::npos);
  const LoadedSettings again = loadSettings(path);
  EXPECT_TRUE(again.warnings.empty());
  EXPECT_EQ(bindingTexts(again.settings.split.player2), bindingTexts(l.settings.split.player2));
  EXPECT_EQ(bindingTexts(again.settings.split.player1), bindingTexts(d.split.player1));
}

}  // namespace
}  // namespace redline
