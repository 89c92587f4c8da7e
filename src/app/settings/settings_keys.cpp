#include "app/settings/settings_keys.h"

#include <optional>

#include "assets/records/driver_name.h"
#include "render/quality_preset.h"
#include "render/render_scale.h"
#include "render/time_of_day.h"

namespace redline {
namespace {

NumberKey number(Bounds bounds, std::string unit, std::function<double&(Settings&)> field) {
  return {[bounds](const Settings&) { return bounds; }, std::move(unit), std::move(field)};
}

// The four keys of one axis's shaping (input/axis_curve.h).
void addAxis(std::vector<SettingKey>& keys, const std::string& name, AxisSettings& (*axis)(Settings&)) {
  const std::string table = "controls." + name;
  keys.push_back({table, "deadzone",
                  number(Bounds::closed(0, 0.9), "fraction of travel",
                         [axis](Settings& s) -> double& { return axis(s).deadzone; })});
  keys.push_back({table, "saturation",
                  NumberKey{[axis](const Settings& s) {
                              return Bounds::openClosed(axis(const_cast<Settings&>(s)).deadzone, 1);
                            },
                            "fraction of travel", [axis](Settings& s) -> double& { return axis(s).saturation; }}});
  keys.push_back({table, "gamma",
                  number(Bounds::closed(0.2, 5), "", [axis](Settings& s) -> double& { return axis(s).gamma; })});
  keys.push_back({table, "inverted", BooleanKey{[axis](Settings& s) -> bool& { return axis(s).inverted; }}});
}

std::vector<SettingKey> makeKeys() {
  std::vector<SettingKey> k;
  k.push_back({"", "units",
               TextKey{"\"kmh\" or \"mph\"",
                       [](const std::string& v, Settings& s) {
                         if (v != "kmh" && v != "mph") return false;
                         s.units = v == "mph" ? SpeedUnits::Mph : SpeedUnits::Kmh;
                         return true;
                       },
                       [](const Settings& s) { return std::string(s.units == SpeedUnits::Mph ? "mph" : "kmh"); },
                       false}});
  k.push_back({"", "driver_name",
               TextKey{"1 to 32 printable characters, no space at either end",
                       [](const std::string& v, Settings& s) {
                         if (!validDriverName(v)) return false;
                         s.driver_name = v;
                         return true;
                       },
                       [](const Settings& s) { return s.driver_name; }, true}});
  k.push_back({"", "controls_help_seen",
               BooleanKey{[](Settings& s) -> bool& { return s.controls_help_seen; }}});

  k.push_back({"display", "width", IntegerKey{320, 16384, [](Settings& s) -> int& { return s.display.width_px; }}});
  k.push_back({"display", "height", IntegerKey{200, 16384, [](Settings& s) -> int& { return s.display.height_px; }}});
  k.push_back({"display", "fullscreen", BooleanKey{[](Settings& s) -> bool& { return s.display.fullscreen; }}});
  k.push_back({"display", "vsync", BooleanKey{[](Settings& s) -> bool& { return s.display.vsync; }}});
  k.push_back({"display", "frame_cap_hz", IntegerKey{0, 1000, [](Settings& s) -> int& { return s.display.frame_cap_hz; }}});
  k.push_back({"display", "quality",
               TextKey{"auto, low, medium, high or ultra",
                       [](const std::string& v, Settings& s) {
                         const std::optional<QualityPreset> q = parseQualityPreset(v);
                         if (q) s.display.quality = *q;
                         return q.has_value();
                       },
                       [](const Settings& s) { return std::string(qualityPresetName(s.display.quality)); }, false}});
  // render/render_scale.h's limits, and 0 for the preset's own.
  k.push_back({"display", "render_scale",
               NumberKey{[](const Settings&) { return Bounds::closed(kRenderScaleMin, kRenderScaleMax); },
                         "the fraction of the window's width and height the scene is drawn at; or 0, the quality preset's",
                         [](Settings& s) -> double& { return s.display.render_scale; }, 0.0}});
  k.push_back({"display", "time_of_day",
               TextKey{"morning, noon or evening",
                       [](const std::string& v, Settings& s) {
                         const std::optional<TimeOfDay> t = parseTimeOfDay(v);
                         if (t) s.display.time_of_day = *t;
                         return t.has_value();
                       },
                       [](const Settings& s) { return std::string(timeOfDayName(s.display.time_of_day)); }, false}});

  addAxis(k, "steer_axis", [](Settings& s) -> AxisSettings& { return s.controls.steer_axis; });
  addAxis(k, "throttle_axis", [](Settings& s) -> AxisSettings& { return s.controls.throttle_axis; });
  addAxis(k, "brake_axis", [](Settings& s) -> AxisSettings& { return s.controls.brake_axis; });
  addAxis(k, "clutch_axis", [](Settings& s) -> AxisSettings& { return s.controls.clutch_axis; });

  const Bounds rate = Bounds::openClosed(0, 100);
  const std::string keyboard = "controls.keyboard";
  k.push_back({keyboard, "steer_rate_per_s",
               number(rate, "1/s", [](Settings& s) -> double& { return s.controls.keyboard.steer_rate_per_s; })});
  k.push_back({keyboard, "steer_return_per_s",
               number(rate, "1/s", [](Settings& s) -> double& { return s.controls.keyboard.steer_return_per_s; })});
  k.push_back({keyboard, "pedal_rate_per_s",
               number(rate, "1/s", [](Settings& s) -> double& { return s.controls.keyboard.pedal_rate_per_s; })});
  k.push_back({keyboard, "pedal_release_per_s",
               number(rate, "1/s", [](Settings& s) -> double& { return s.controls.keyboard.pedal_release_per_s; })});
  k.push_back({"controls.bindings", "", BindingsKey{}});
  // Split screen's keyboard halves (input/split_controls.h); their pads and wheels take the
  // buttons and axes of [controls.bindings].
  k.push_back({"split.player1", "", BindingsKey{[](Settings& s) -> std::vector<ControlBindings>& { return s.split.player1; }}});
  k.push_back({"split.player2", "", BindingsKey{[](Settings& s) -> std::vector<ControlBindings>& { return s.split.player2; }}});
  // Speed-sensitive steering for keys and pads (input/speed_sensitive_steering.h).
  k.push_back({"controls.speed_steer", "enabled",
               BooleanKey{[](Settings& s) -> bool& { return s.controls.speed_steer.enabled; }}});
  k.push_back({"controls.speed_steer", "half_lock_kmh",
               number(Bounds::closed(5, 500), "km/h", [](Settings& s) -> double& { return s.controls.speed_steer.half_lock_kmh; })});
  k.push_back({"controls.speed_steer", "min_lock",
               number(Bounds::closed(0.01, 1), "fraction of full lock",
                      [](Settings& s) -> double& { return s.controls.speed_steer.min_lock; })});
  // Brake held at a standstill selects reverse after this long; 0 turns it off (brake_to_reverse.h).
  k.push_back({"controls.reverse", "brake_hold_s",
               number(Bounds::closed(0, 10), "s", [](Settings& s) -> double& { return s.controls.brake_reverse.hold_s; })});

  const Bounds unit = Bounds::closed(0, 1);
  k.push_back({"feedback", "gain", number(Bounds::closed(0, 2), "", [](Settings& s) -> double& { return s.feedback.gain; })});
  k.push_back({"feedback", "lateral", number(unit, "", [](Settings& s) -> double& { return s.feedback.lateral_strength; })});
  k.push_back({"feedback", "aligning", number(unit, "", [](Settings& s) -> double& { return s.feedback.aligning_strength; })});
  k.push_back({"feedback", "throttle", number(unit, "", [](Settings& s) -> double& { return s.feedback.throttle_strength; })});
  k.push_back({"feedback", "collision", number(unit, "", [](Settings& s) -> double& { return s.feedback.collision_strength; })});
  k.push_back({"feedback", "rumble", number(unit, "", [](Settings& s) -> double& { return s.feedback.rumble_strength; })});
  k.push_back({"feedback", "device",
               TextKey{"\"auto\", \"wheel\", \"rumble\", \"falcon\", \"falcon-sim\" or \"none\"",
                       [](const std::string& v, Settings& s) {
                         const std::optional<FeedbackDevice> d = feedbackDeviceFromName(v);
                         if (d) s.feedback_device = *d;
                         return d.has_value();
                       },
                       [](const Settings& s) { return std::string(feedbackDeviceName(s.feedback_device)); }, false}});
  k.push_back({"feedback", "falcon_firmware",
               TextKey{"the path of Novint's Falcon firmware file",
                       [](const std::string& v, Settings& s) {
                         s.falcon_firmware = v;
                         return true;
                       },
                       [](const Settings& s) { return s.falcon_firmware; }, true}});
  // The Novint Falcon's mapping (input/feedback/haptic3_device.h).
  const std::string falcon = "feedback.falcon";
  const Bounds reach = Bounds::closed(-0.05, 0.05);
  k.push_back({falcon, "x_gain", number(Bounds::closed(0, 2), "", [](Settings& s) -> double& { return s.falcon.x_gain; })});
  k.push_back({falcon, "z_gain", number(Bounds::closed(0, 2), "", [](Settings& s) -> double& { return s.falcon.z_gain; })});
  k.push_back({falcon, "max_force_n", number(Bounds::closed(0, 9), "N", [](Settings& s) -> double& { return s.falcon.max_force_N; })});
  k.push_back({falcon, "invert_x", BooleanKey{[](Settings& s) -> bool& { return s.falcon.invert_x; }}});
  k.push_back({falcon, "invert_z", BooleanKey{[](Settings& s) -> bool& { return s.falcon.invert_z; }}});
  k.push_back({falcon, "centre_x_m", number(reach, "m", [](Settings& s) -> double& { return s.falcon.centre_x_m; })});
  k.push_back({falcon, "centre_z_m", number(reach, "m", [](Settings& s) -> double& { return s.falcon.centre_z_m; })});
  k.push_back({falcon, "deadzone_m", number(Bounds::closed(0, 0.02), "m", [](Settings& s) -> double& { return s.falcon.deadzone_m; })});

  k.push_back({"assists", "preset",
               TextKey{"\"none\", \"some\" or \"all\"",
                       [](const std::string& v, Settings& s) {
                         const std::optional<AssistPreset> p = assistPresetFromName(v);
                         if (p) s.assists = *p;
                         return p.has_value();
                       },
                       [](const Settings& s) { return std::string(assistPresetName(s.assists)); }, false}});
  k.push_back({"audio", "master", number(unit, "", [](Settings& s) -> double& { return s.audio.master; })});
  k.push_back({"audio", "engine", number(unit, "", [](Settings& s) -> double& { return s.audio.engine; })});
  k.push_back({"audio", "tires", number(unit, "", [](Settings& s) -> double& { return s.audio.tires; })});
  k.push_back({"audio", "wind", number(unit, "", [](Settings& s) -> double& { return s.audio.wind; })});
  k.push_back({"audio", "effects", number(unit, "", [](Settings& s) -> double& { return s.audio.effects; })});
  return k;
}

}  // namespace

const std::vector<SettingKey>& settingKeys() {
  static const std::vector<SettingKey> keys = makeKeys();
  return keys;
}

}  // namespace redline
