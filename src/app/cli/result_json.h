#pragma once
// Scenario results as the JSON of shared/CLI.md (keys exactly as written there, units in the
// names), and as short human-readable text for the terminal.

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "sim/scenarios/accel.h"
#include "sim/scenarios/brake.h"
#include "sim/scenarios/drift.h"
#include "sim/scenarios/fishhook.h"
#include "sim/scenarios/in_gear.h"
#include "sim/scenarios/lane_change.h"
#include "sim/scenarios/skidpad.h"
#include "sim/scenarios/step_steer.h"
#include "sim/scenarios/topspeed.h"

namespace redline {

using Json = nlohmann::ordered_json;

Json toJson(const AccelResult& r, const std::string& car, const std::string& model);
Json toJson(const BrakeResult& r, const std::string& car, const std::string& model);
Json toJson(const SkidpadResult& r, const std::string& car, const std::string& model);
Json toJson(const TopSpeedResult& r, const std::string& car, const std::string& model);
Json toJson(const DriftResult& r, const std::string& car, const std::string& model);
Json toJson(const FishhookResult& r, const std::string& car, const std::string& model);
Json toJson(const LaneChangeResult& r, const std::string& car, const std::string& model);
Json toJson(const StepSteerResult& r, const std::string& car, const std::string& model);
Json toJson(const InGearResult& r, const std::string& car, const std::string& model);

/// `v` rounded to `digits` decimals, for reading (the state_hash carries the exact state);
/// none: null.
Json rounded(double v, int digits = 3);
Json rounded(const std::optional<double>& v, int digits = 3);

/// The one line of JSON a command prints. Strings that are not valid UTF-8 (a driver name from
/// an old database, a path with Latin-1 bytes) come out with U+FFFD in place of the bad bytes
/// rather than an exception from the serialiser.
std::string jsonLine(const Json& j);

/// One "key  value" line per entry of a flat JSON object (nested arrays summarised).
std::string toText(const Json& j);

}  // namespace redline
