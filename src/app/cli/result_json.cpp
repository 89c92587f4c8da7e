#include "app/cli/result_json.h"

#include <cmath>
#include <sstream>

#include "core/state_hash.h"

namespace redline {

// Figures are rounded for reading; the state_hash carries the exact state.
Json rounded(double v, int digits) {
  const double scale = std::pow(10.0, digits);
  return std::round(v * scale) / scale;
}
Json rounded(const std::optional<double>& v, int digits) {
  return v ? rounded(*v, digits) : Json(nullptr);
}

namespace {

Json header(const char* test, const std::string& car, const std::string& model) {
  Json j;
  j["test"] = test;
  j["car"] = car;
  j["model"] = model;
  return j;
}

}  // namespace

Json toJson(const AccelResult& r, const std::string& car, const std::string& model) {
  Json j = header("accel", car, model);
  j["t_0_60_mph_s"] = rounded(r.t_0_60_mph_s);
  j["t_0_100_kmh_s"] = rounded(r.t_0_100_kmh_s);
  j["t_0_100_mph_s"] = rounded(r.t_0_100_mph_s);
  j["t_0_120_mph_s"] = rounded(r.t_0_120_mph_s);
  j["t_0_150_mph_s"] = rounded(r.t_0_150_mph_s);
  j["t_0_200_kmh_s"] = rounded(r.t_0_200_kmh_s);
  j["quarter_mile_s"] = rounded(r.quarter_mile_s);
  j["quarter_mile_trap_kmh"] = rounded(r.quarter_mile_trap_kmh, 1);
  j["top_speed_kmh"] = rounded(r.top_speed_kmh, 1);
  Json shifts = Json::array();
  for (const ShiftEvent& s : r.shifts) {
    shifts.push_back({{"t_s", rounded(s.t_s)}, {"from", s.from}, {"to", s.to},
                      {"kmh", rounded(s.speed_kmh, 1)}});
  }
  j["shifts"] = shifts;
  j["state_hash"] = toHex64(r.state_hash);
  return j;
}

Json toJson(const BrakeResult& r, const std::string& car, const std::string& model) {
  Json j = header("brake", car, model);
  j["brake_100_0_kmh_m"] = rounded(r.brake_100_0_kmh_m, 2);
  j["brake_60_0_mph_ft"] = rounded(r.brake_60_0_mph_ft, 1);
  j["brake_100_0_mph_ft"] = rounded(r.brake_100_0_mph_ft, 1);
  j["state_hash"] = toHex64(r.state_hash);
  return j;
}

Json toJson(const SkidpadResult& r, const std::string& car, const std::string& model) {
  Json j = header("skidpad", car, model);
  j["radius_m"] = r.radius_m;
  j["lateral_g"] = rounded(r.lateral_g);
  j["speed_kmh"] = rounded(r.speed_kmh, 1);
  j["state_hash"] = toHex64(r.state_hash);
  return j;
}

Json toJson(const TopSpeedResult& r, const std::string& car, const std::string& model) {
  Json j = header("topspeed", car, model);
  j["top_speed_kmh"] = rounded(r.top_speed_kmh, 1);
  j["gear"] = r.gear;
  j["rpm"] = rounded(r.rpm, 0);
  j["state_hash"] = toHex64(r.state_hash);
  return j;
}

Json toJson(const InGearResult& r, const std::string& car, const std::string& model) {
  Json j = header("ingear", car, model);
  j["t_50_70_mph_4th_s"] = rounded(r.fourth_50_70_mph.time_s, 2);
  j["t_110_130_mph_6th_s"] = rounded(r.sixth_110_130_mph.time_s, 2);
  // The engine speeds at the marks: where on the torque curve each figure was measured.
  j["rpm_50_mph_4th"] = rounded(r.fourth_50_70_mph.rpm_from, 0);
  j["rpm_70_mph_4th"] = rounded(r.fourth_50_70_mph.rpm_to, 0);
  j["rpm_110_mph_6th"] = rounded(r.sixth_110_130_mph.rpm_from, 0);
  j["rpm_130_mph_6th"] = rounded(r.sixth_110_130_mph.rpm_to, 0);
  j["state_hash"] = toHex64(r.state_hash);
  return j;
}

Json toJson(const DriftResult& r, const std::string& car, const std::string& model) {
  Json j = header("drift", car, model);
  j["max_body_slip_deg"] = rounded(r.max_body_slip_deg, 2);
  j["recovered"] = r.recovered;
  j["recovery_s"] = rounded(r.recovery_s, 2);
  j["state_hash"] = toHex64(r.state_hash);
  return j;
}

Json toJson(const FishhookResult& r, const std::string& car, const std::string& model) {
  Json j = header("fishhook", car, model);
  j["steer_0_3g_deg"] = rounded(r.steer_0_3g_deg, 2);
  j["amplitude_deg"] = rounded(r.amplitude_deg, 2);
  j["max_wheel_lift_mm"] = rounded(r.max_wheel_lift_mm, 1);
  j["rolled"] = r.rolled;
  Json runs = Json::array();
  for (const FishhookRun& run : r.runs) {
    runs.push_back({{"entry_mph", run.entry_mph},
                    {"first", run.left_first ? "left" : "right"},
                    {"max_wheel_lift_mm", rounded(run.max_wheel_lift_mm, 1)},
                    {"max_roll_deg", rounded(run.max_roll_deg, 2)},
                    {"rolled", run.rolled}});
  }
  j["runs"] = runs;
  j["state_hash"] = toHex64(r.state_hash);
  return j;
}

Json toJson(const LaneChangeResult& r, const std::string& car, const std::string& model) {
  Json j = header("lanechange", car, model);
  j["lane1_width_m"] = rounded(r.lane1_width_m);
  j["lane3_width_m"] = rounded(r.lane3_width_m);
  j["lane5_width_m"] = rounded(r.lane5_width_m);
  j["max_entry_kmh"] = rounded(r.max_entry_kmh, 1);
  j["max_wheel_lift_mm"] = rounded(r.max_wheel_lift_mm, 1);
  j["rolled"] = r.rolled;
  Json runs = Json::array();
  for (const LaneChangeRun& run : r.runs) {
    runs.push_back({{"entry_kmh", rounded(run.entry_kmh, 1)},
                    {"passed", run.passed},
                    {"cones_touched", run.cones_touched},
                    {"max_wheel_lift_mm", rounded(run.max_wheel_lift_mm, 1)},
                    {"rolled", run.rolled}});
  }
  j["runs"] = runs;
  j["state_hash"] = toHex64(r.state_hash);
  return j;
}

Json toJson(const StepSteerResult& r, const std::string& car, const std::string& model) {
  Json j = header("stepsteer", car, model);
  j["speed_kmh"] = rounded(r.speed_kmh, 1);
  j["max_wheel_lift_mm"] = rounded(r.max_wheel_lift_mm, 1);
  j["rolled"] = r.rolled;
  Json runs = Json::array();
  for (const StepSteerRun& run : r.runs) {
    runs.push_back({{"step", run.step},
                    {"direction", run.left ? "left" : "right"},
                    {"steer_deg", rounded(run.steer_deg, 2)},
                    {"lateral_g", rounded(run.lateral_g)},
                    {"yaw_response_s", rounded(run.yaw_response_s)},
                    {"yaw_overshoot_pct", rounded(run.yaw_overshoot_pct, 1)},
                    {"max_wheel_lift_mm", rounded(run.max_wheel_lift_mm, 1)},
                    {"rolled", run.rolled}});
  }
  j["runs"] = runs;
  j["state_hash"] = toHex64(r.state_hash);
  return j;
}

std::string jsonLine(const Json& j) { return j.dump(-1, ' ', false, Json::error_handler_t::replace); }

std::string toText(const Json& j) {
  std::ostringstream out;
  for (const auto& [key, value] : j.items()) {
    out << "  " << key;
    for (std::size_t pad = key.size(); pad < 24; ++pad) out << ' ';
    if (value.is_array()) {
      for (const Json& e : value) {
        if (e.contains("from")) {
          out << e["from"] << "->" << e["to"] << " @" << e["kmh"] << "km/h  ";
        } else {
          out << jsonLine(e) << ' ';
        }
      }
    } else if (value.is_string()) {
      out << value.get<std::string>();
    } else if (value.is_null()) {
      out << "not reached";
    } else {
      out << jsonLine(value);
    }
    out << '\n';
  }
  return out.str();
}

}  // namespace redline
