#include "app/io/settings_menu.h"

#include <imgui.h>

#include <array>
#include <cstdio>

#include "input/binding_label.h"
#include "render/quality_preset.h"
#include "render/time_of_day.h"

namespace redline {
namespace {

bool sliderDouble(const char* label, double& v, double lo, double hi, const char* format = "%.2f") {
  return ImGui::SliderScalar(label, ImGuiDataType_Double, &v, &lo, &hi, format);
}


void displayTab(DisplaySettings& d, SettingsMenuResult& r) {
  constexpr std::array<std::array<int, 2>, 5> kSizes = {{{1280, 720}, {1600, 900}, {1920, 1080}, {2560, 1440}, {3840, 2160}}};
  char current[32];
  std::snprintf(current, sizeof current, "%d x %d", d.width_px, d.height_px);
  if (ImGui::BeginCombo("Resolution", current)) {
    for (const auto& [w, h] : kSizes) {
      char item[32];
      std::snprintf(item, sizeof item, "%d x %d", w, h);
      if (ImGui::Selectable(item, w == d.width_px && h == d.height_px)) {
        d.width_px = w;
        d.height_px = h;
        r.display = true;
      }
    }
    ImGui::EndCombo();
  }
  r.display |= ImGui::Checkbox("Fullscreen (F11)", &d.fullscreen);
  r.display |= ImGui::Checkbox("Vsync (V)", &d.vsync);
  constexpr std::array<int, 5> kCaps = {0, 30, 60, 120, 144};
  char cap[32];
  std::snprintf(cap, sizeof cap, d.frame_cap_hz == 0 ? "none" : "%d Hz", d.frame_cap_hz);
  if (ImGui::BeginCombo("Frame cap", cap)) {
    for (const int c : kCaps) {
      char item[32];
      std::snprintf(item, sizeof item, c == 0 ? "none" : "%d Hz", c);
      if (ImGui::Selectable(item, c == d.frame_cap_hz)) {
        d.frame_cap_hz = c;
        r.display = true;
      }
    }
    ImGui::EndCombo();
  }
  if (ImGui::BeginCombo("Quality", qualityPresetName(d.quality))) {  // render/quality_preset.h
    for (const QualityPreset q :
         {QualityPreset::Auto, QualityPreset::Low, QualityPreset::Medium, QualityPreset::High, QualityPreset::Ultra}) {
      if (ImGui::Selectable(qualityPresetName(q), d.quality == q)) {
        d.quality = q;
        r.display = true;
      }
    }
    ImGui::EndCombo();
  }
  // The render scale (render/render_scale.h): the scene's share of the window's width and height,
  // in steps; 0 is the quality preset's own. A value from settings.toml off the steps shows as is.
  {
    constexpr double kScales[] = {0, 1.0, 0.85, 0.75, 0.67, 0.6, 0.5};
    const auto label = [](double v, char* out, std::size_t n) {
      if (v <= 0) {
        std::snprintf(out, n, "the preset's");
      } else {
        std::snprintf(out, n, "%.0f %%", v * 100);
      }
    };
    char shown[32];
    label(d.render_scale, shown, sizeof shown);
    if (ImGui::BeginCombo("Render scale", shown)) {
      for (const double v : kScales) {
        char item[32];
        label(v, item, sizeof item);
        if (ImGui::Selectable(item, v == d.render_scale)) {
          d.render_scale = v;
          r.display = true;
        }
      }
      ImGui::EndCombo();
    }
  }
  if (ImGui::BeginCombo("Time of day", timeOfDayName(d.time_of_day))) {  // render/time_of_day.h
    for (const TimeOfDay t : {TimeOfDay::Morning, TimeOfDay::Noon, TimeOfDay::Evening}) {
      if (ImGui::Selectable(timeOfDayName(t), d.time_of_day == t)) {
        d.time_of_day = t;
        r.display = true;
      }
    }
    ImGui::EndCombo();
  }
}

bool axisEditor(const char* name, AxisSettings& a) {
  bool changed = false;
  if (ImGui::TreeNode(name)) {
    changed |= sliderDouble("deadzone", a.deadzone, 0, 0.5);
    changed |= sliderDouble("saturation", a.saturation, a.deadzone + 0.01, 1);
    changed |= sliderDouble("gamma", a.gamma, 0.2, 5);
    changed |= ImGui::Checkbox("inverted", &a.inverted);
    ImGui::TreePop();
  }
  return changed;
}

// A capture started here that has finished: take its binding, or say why there is none. Done
// whichever tab is showing, so a capture is never lost to a change of tab.
void takeCapture(ControlSettings& c, SettingsMenuState& state, RebindCapture& capture, SettingsMenuResult& r) {
  if (state.awaiting_capture && capture.state() != RebindCapture::State::Listening) {
    state.awaiting_capture = false;
    const std::string control = controlLabel(capture.control());
    if (capture.state() == RebindCapture::State::Bound && capture.result()) {
      rememberForUndo(state, c.bindings, control + " bound to " + bindingLabel(*capture.result()));
      assignBinding(c.bindings, capture.control(), *capture.result());
      state.capture_message = control + " bound to " + bindingLabel(*capture.result());
      r.controls = true;
    } else {
      state.capture_message = control + ": " +
                              (capture.state() == RebindCapture::State::TimedOut ? "nothing pressed; unchanged" : "cancelled");
    }
  }
}

void controlsTab(ControlSettings& c, SettingsMenuState& state, RebindCapture& capture, SettingsMenuResult& r) {
  const bool listening = capture.state() == RebindCapture::State::Listening;
  // Wrapped to the window: on one line the prompt ran past its right edge.
  if (listening) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4{1, 0.8f, 0.2f, 1});
    ImGui::TextWrapped("Press the key, button or pedal for %s. Move an axis the way it should act. Esc cancels.",
                       controlLabel(capture.control()).c_str());
    ImGui::PopStyleColor();
  } else if (!state.capture_message.empty()) {
    ImGui::TextWrapped("%s", state.capture_message.c_str());
  }
  if (state.undo_bindings) {
    if (ImGui::SmallButton("Undo") && !listening && undoBindings(c, state)) r.controls = true;
    ImGui::SameLine();
    ImGui::TextDisabled("%s", state.undo_what.c_str());
  }
  ImGui::TextDisabled("Click a binding to remove it; + to add one.");
  if (ImGui::BeginTable("bindings", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingStretchProp)) {
    for (ControlBindings& cb : c.bindings) {
      ImGui::PushID(static_cast<int>(cb.control));
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(controlLabel(cb.control).c_str());
      ImGui::TableNextColumn();
      for (std::size_t i = 0; i < cb.sources.size(); ++i) {
        ImGui::PushID(static_cast<int>(i));
        const std::string label = bindingLabel(cb.sources[i]);
        if (ImGui::SmallButton(label.c_str()) && !listening) {
          rememberForUndo(state, c.bindings, "\"" + label + "\" removed from " + controlLabel(cb.control));
          cb.sources.erase(cb.sources.begin() + static_cast<std::ptrdiff_t>(i));
          r.controls = true;
          ImGui::PopID();
          break;
        }
        ImGui::PopID();
        ImGui::SameLine();
      }
      if (ImGui::SmallButton("+") && !listening) {
        capture.start(cb.control);
        state.awaiting_capture = true;
        state.capture_message.clear();
      }
      ImGui::PopID();
    }
    ImGui::EndTable();
  }
  if (ImGui::Button("Default bindings") && !listening) {
    rememberForUndo(state, c.bindings, "default bindings");
    c.bindings = defaultBindings();
    r.controls = true;
  }
  r.controls |= axisEditor("Steering axis", c.steer_axis);
  r.controls |= axisEditor("Throttle axis", c.throttle_axis);
  r.controls |= axisEditor("Brake axis", c.brake_axis);
  r.controls |= axisEditor("Clutch axis", c.clutch_axis);
  if (ImGui::TreeNode("Keyboard ramps (per second)")) {
    r.controls |= sliderDouble("steer", c.keyboard.steer_rate_per_s, 0.5, 20);
    r.controls |= sliderDouble("steer return", c.keyboard.steer_return_per_s, 0.5, 20);
    r.controls |= sliderDouble("pedal", c.keyboard.pedal_rate_per_s, 0.5, 50);
    r.controls |= sliderDouble("pedal release", c.keyboard.pedal_release_per_s, 0.5, 50);
    ImGui::TreePop();
  }
}

void feedbackTab(Settings& s, const SettingsMenuContext& ctx, SettingsMenuResult& r) {
  if (ImGui::BeginCombo("Device", std::string(feedbackDeviceName(s.feedback_device)).c_str())) {
    for (const FeedbackDevice d : {FeedbackDevice::Auto, FeedbackDevice::Wheel, FeedbackDevice::Rumble, FeedbackDevice::Falcon,
                                   FeedbackDevice::FalconSim, FeedbackDevice::None}) {
      if (ImGui::Selectable(std::string(feedbackDeviceName(d)).c_str(), d == s.feedback_device)) {
        s.feedback_device = d;
        r.feedback = true;
      }
    }
    ImGui::EndCombo();
  }
  ImGui::Text("Driving: %s", ctx.feedback_device.c_str());
  FeedbackSettings& f = s.feedback;
  r.feedback |= sliderDouble("Overall gain", f.gain, 0, 2);
  r.feedback |= sliderDouble("Lateral G", f.lateral_strength, 0, 1);
  r.feedback |= sliderDouble("Aligning torque", f.aligning_strength, 0, 1);
  r.feedback |= sliderDouble("Throttle", f.throttle_strength, 0, 1);
  r.feedback |= sliderDouble("Collisions", f.collision_strength, 0, 1);
  r.feedback |= sliderDouble("Road rumble", f.rumble_strength, 0, 1);
  if (ImGui::TreeNode("Novint Falcon")) {
    Haptic3Settings& h = s.falcon;
    r.feedback |= sliderDouble("Steering force gain", h.x_gain, 0, 2);
    r.feedback |= sliderDouble("Throttle force gain", h.z_gain, 0, 2);
    r.feedback |= sliderDouble("Force limit (N)", h.max_force_N, 0, 9);
    r.feedback |= ImGui::Checkbox("Invert X (steering)", &h.invert_x);
    r.feedback |= ImGui::Checkbox("Invert Z (throttle)", &h.invert_z);
    ImGui::Text("Centre: x %.1f mm, z %.1f mm", h.centre_x_m * 1000, h.centre_z_m * 1000);
    if (ImGui::Button("Calibrate the centre (hold the grip at rest)")) r.falcon_calibrate = true;
    ImGui::TreePop();
  }
}

void audioTab(SoundSettings& a, const SettingsMenuContext& ctx, SettingsMenuResult& r) {
  ImGui::Text("Sound: %s", ctx.audio.c_str());
  r.audio |= sliderDouble("Master", a.master, 0, 1);
  r.audio |= sliderDouble("Engine", a.engine, 0, 1);
  r.audio |= sliderDouble("Tires", a.tires, 0, 1);
  r.audio |= sliderDouble("Wind", a.wind, 0, 1);
  r.audio |= sliderDouble("Shifts and collisions", a.effects, 0, 1);
}

}  // namespace

void rememberForUndo(SettingsMenuState& state, const std::vector<ControlBindings>& bindings, std::string what) {
  state.undo_bindings = bindings;
  state.undo_what = std::move(what);
}

bool undoBindings(ControlSettings& controls, SettingsMenuState& state) {
  if (!state.undo_bindings) return false;
  controls.bindings = std::move(*state.undo_bindings);
  state.undo_bindings.reset();
  state.capture_message = "undone: " + state.undo_what;
  state.undo_what.clear();
  return true;
}

SettingsMenuResult drawSettingsMenu(Settings& s, SettingsMenuState& state, RebindCapture& capture,
                                    const SettingsMenuContext& ctx) {
  SettingsMenuResult r;
  takeCapture(s.controls, state, capture, r);
  const ImVec2 screen = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos({screen.x / 2, screen.y / 2}, ImGuiCond_Appearing, {0.5f, 0.5f});
  ImGui::SetNextWindowSize({620, 580}, ImGuiCond_Appearing);  // The Controls tab without a scroll bar at 720 px.
  ImGui::Begin("Settings", nullptr, ImGuiWindowFlags_NoCollapse);
  if (ImGui::BeginTabBar("tabs")) {
    if (ImGui::BeginTabItem("Display")) {
      displayTab(s.display, r);
      ImGui::EndTabItem();
    }
    if (ImGui::BeginTabItem("Controls")) {
      controlsTab(s.controls, state, capture, r);
      ImGui::EndTabItem();
    }
    if (ImGui::BeginTabItem("Feedback")) {
      feedbackTab(s, ctx, r);
      ImGui::EndTabItem();
    }
    if (ImGui::BeginTabItem("Audio")) {
      audioTab(s.audio, ctx, r);
      ImGui::EndTabItem();
    }
    if (ImGui::BeginTabItem("Units")) {
      int units = s.units == SpeedUnits::Mph ? 1 : 0;
      r.units |= ImGui::RadioButton("km/h", &units, 0);
      ImGui::SameLine();
      r.units |= ImGui::RadioButton("mph", &units, 1);
      s.units = units == 1 ? SpeedUnits::Mph : SpeedUnits::Kmh;
      ImGui::EndTabItem();
    }
    ImGui::EndTabBar();
  }
  ImGui::Separator();
  ImGui::Text("Devices: %zu connected", ctx.devices.size());
  for (const std::string& d : ctx.devices) ImGui::BulletText("%s", d.c_str());
  ImGui::TextDisabled("%s", ctx.save_status.c_str());
  if (ImGui::Button("Back", {120, 0}) && capture.state() != RebindCapture::State::Listening) r.close = true;
  ImGui::End();
  return r;
}

}  // namespace redline
