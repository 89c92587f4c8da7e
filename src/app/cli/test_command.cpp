#include "app/cli/test_command.h"

#include <iostream>
#include <optional>

#include "app/cli/car_selection.h"
#include "app/cli/result_json.h"

namespace redline {

Json runTestScenario(const std::string& name, const CarSettings& car, VehicleModel model) {
  const ScenarioOptions options{.model = model};
  const std::string m = modelName(model);
  if (name == "accel") return toJson(runAccel(car, options), car.id, m);
  if (name == "brake") return toJson(runBrake(car, options), car.id, m);
  if (name == "skidpad") return toJson(runSkidpad(car, options), car.id, m);
  if (name == "topspeed") return toJson(runTopSpeed(car, options), car.id, m);
  if (name == "drift") return toJson(runDrift(car, options), car.id, m);
  if (name == "fishhook") return toJson(runFishhook(car, options), car.id, m);
  if (name == "lanechange") return toJson(runLaneChange(car, options), car.id, m);
  if (name == "stepsteer") return toJson(runStepSteer(car, options), car.id, m);
  if (name == "ingear") return toJson(runInGearTests(car, options), car.id, m);
  Json all;
  for (const char* each : {"accel", "brake", "skidpad", "topspeed", "drift", "ingear"}) {
    all[each] = runTestScenario(each, car, model);
  }
  return all;
}

int runTestCommand(const std::string& name, const CommonOptions& options) {
  const std::optional<ModelAndCar> selected = loadModelAndCarOrReport(options);
  if (!selected) return kExitBadInput;
  const Json result = runTestScenario(name, selected->car, selected->model);
  if (options.json) {
    std::cout << jsonLine(result) << '\n';
  } else if (name == "all") {
    for (const auto& [test, body] : result.items()) std::cout << test << '\n' << toText(body);
  } else {
    std::cout << name << '\n' << toText(result);
  }
  return kExitOk;
}

}  // namespace redline
