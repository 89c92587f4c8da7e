#include "app/cli/track_command.h"

#include <cmath>
#include <iostream>

#include "app/cli/car_selection.h"
#include "app/cli/result_json.h"
#include "assets/mesh_export.h"

namespace redline {

int runTrackInfo(const std::string& name, const CommonOptions& options) {
  const Result<Track> track = loadSelectedTrack(name);
  if (!track) {
    std::cerr << "redline: " << track.error().message() << '\n';
    return kExitBadInput;
  }
  const Track& t = track.value();
  Json j;
  j["name"] = t.name;
  j["length_m"] = std::round(t.centerline.length() * 10) / 10;
  j["centerline_points"] = t.centerline.size();
  j["collision_triangles"] = t.collision.triangleCount();
  j["visual_triangles"] = t.visual.triangleCount();
  j["sectors"] = t.sectors;
  if (options.json) {
    std::cout << jsonLine(j) << '\n';
  } else {
    std::cout << "track\n" << toText(j);
  }
  return kExitOk;
}

int runTrackBuild(const std::string& spec, const std::string& out_dir, const CommonOptions& options) {
  const Result<Track> track = loadSelectedTrack(spec);
  const double width = track ? 2 * track.value().centerline[0].half_width_m : 0;
  const Result<bool> written = track ? exportTrack(track.value(), width, out_dir) : Result<bool>(track.error());
  if (!written) {
    std::cerr << "redline: " << written.error().message() << '\n';
    return kExitBadInput;
  }
  if (options.json) {
    Json j;
    j["name"] = track.value().name;
    j["out"] = out_dir;
    j["files"] = {"collision.dae", "visual.obj", "centerline.csv", "track.toml"};
    std::cout << jsonLine(j) << '\n';
  } else {
    std::cerr << "redline: wrote collision.dae, visual.obj, centerline.csv and track.toml to "
              << out_dir << '\n';
  }
  return kExitOk;
}

}  // namespace redline
