#pragma once
// A race's result as the JSON of shared/CLI.md ("Headless races"): what `redline drive` prints,
// and `redline replay` prints for the same run.

#include "app/cli/result_json.h"
#include "sim/race/race.h"

namespace redline {

Json raceJson(const RaceResult& r, const std::string& model);

}  // namespace redline
