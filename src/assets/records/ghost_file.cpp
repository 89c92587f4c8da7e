#include "assets/records/ghost_file.h"

#include <cctype>
#include <cmath>
#include <system_error>

#include "assets/io/regular_file.h"
#include "assets/records/atomic_write.h"
#include "assets/records/binary_codec.h"
#include "assets/records/lap_store.h"

namespace redline {
namespace {

constexpr int kFloatsPerSample = 17;

}  // namespace

std::string encodeGhost(const Ghost& g) {
  codec::Writer w;
  w.raw(kGhostMagic, sizeof kGhostMagic);
  w.u32(kGhostFormatVersion);
  w.str(g.track);
  w.str(g.driver);
  w.str(g.car);
  w.str(g.model);
  w.str(g.date);
  w.u64(g.track_hash);
  w.f64(g.lap.lap_s);
  w.u32(static_cast<std::uint32_t>(g.lap.samples.size()));
  for (const LapTraceSample& s : g.lap.samples) {
    const double v[kFloatsPerSample] = {s.t_s, s.distance_m, s.position.x, s.position.y, s.position.z,
                                        s.orientation[0], s.orientation[1], s.orientation[2],
                                        s.orientation[3], s.speed_kmh, s.rpm, s.throttle, s.brake,
                                        s.lat_g, s.long_g, s.slip_angle_deg, s.slip_ratio};
    for (double x : v) w.f32(static_cast<float>(x));
  }
  return std::move(w.bytes());
}

Result<Ghost> decodeGhost(std::string_view bytes, const std::string& path) {
  Result<codec::Reader> opened =
      codec::openFile(bytes, path, std::string_view(kGhostMagic, sizeof kGhostMagic), "ghost", kGhostFormatVersion);
  if (!opened) return opened.error();
  codec::Reader& rd = opened.value();
  Ghost g;
  g.track = rd.str("track");
  g.driver = rd.str("driver");
  g.car = rd.str("car");
  g.model = rd.str("model");
  g.date = rd.str("date");
  g.track_hash = rd.u64("track_hash");
  g.lap.lap_s = rd.f64("lap_s");
  if (rd.ok() && !(std::isfinite(g.lap.lap_s) && g.lap.lap_s > 0)) {
    rd.fail("lap_s", "a lap time > 0 (s)", std::to_string(g.lap.lap_s));
  }
  const std::uint32_t count = rd.u32("samples");
  if (rd.ok() && (count < 2 || count > kMaxGhostSamples)) {
    rd.fail("samples", "from 2 to " + std::to_string(kMaxGhostSamples) + " samples", std::to_string(count));
  }
  // The count must match the bytes left before anything is allocated for it.
  if (rd.ok() && rd.remaining() != static_cast<std::size_t>(count) * kFloatsPerSample * 4) {
    rd.fail("samples", std::to_string(static_cast<std::size_t>(count) * kFloatsPerSample * 4) + " bytes of samples",
            std::to_string(rd.remaining()) + " bytes (truncated or damaged)");
  }
  if (rd.ok()) g.lap.samples.reserve(count);
  for (std::uint32_t i = 0; rd.ok() && i < count; ++i) {
    double v[kFloatsPerSample];
    for (double& x : v) x = rd.f32("sample");
    const std::string key = "samples[" + std::to_string(i) + "]";
    bool finite = true;
    for (double x : v) finite = finite && std::isfinite(x);
    if (!finite) {
      rd.fail(key, "finite numbers", "NaN or infinity");
      break;
    }
    LapTraceSample s;
    s.t_s = v[0];
    s.distance_m = v[1];
    s.position = {v[2], v[3], v[4]};
    s.orientation = {v[5], v[6], v[7], v[8]};
    s.speed_kmh = v[9];
    s.rpm = v[10];
    s.throttle = v[11];
    s.brake = v[12];
    s.lat_g = v[13];
    s.long_g = v[14];
    s.slip_angle_deg = v[15];
    s.slip_ratio = v[16];
    const double qn = s.orientation[0] * s.orientation[0] + s.orientation[1] * s.orientation[1] +
                      s.orientation[2] * s.orientation[2] + s.orientation[3] * s.orientation[3];
    if (std::abs(qn - 1.0) > 1e-3) {
      rd.fail(key + ".orientation", "a unit quaternion", "length² " + std::to_string(qn));
      break;
    }
    if (!g.lap.samples.empty() && s.t_s < g.lap.samples.back().t_s) {
      rd.fail(key + ".t_s", "times in order (at least " + std::to_string(g.lap.samples.back().t_s) + " s)",
              std::to_string(s.t_s));
      break;
    }
    g.lap.samples.push_back(s);
  }
  if (!rd.ok()) return rd.error();
  if (g.track.empty()) return Error{path, 0, "track", "a track name", "an empty one"};
  return g;
}

Result<bool> writeGhostFile(const std::filesystem::path& path, const Ghost& ghost) {
  std::error_code ec;
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path(), ec);
  if (ec) return Error{path.parent_path().string(), 0, "ghost", "a folder that can be created", ec.message()};
  return writeFileAtomically(path, encodeGhost(ghost), "ghost");
}

Result<Ghost> readGhostFile(const std::filesystem::path& path) {
  const Result<std::string> bytes = readWholeFile(path, "a Redline ghost file (.rlg)");
  if (!bytes) return bytes.error();
  return decodeGhost(bytes.value(), path.string());
}

std::filesystem::path ghostPathFor(const std::filesystem::path& dir, const std::string& track) {
  std::string name;
  for (const char c : track) {
    const auto u = static_cast<unsigned char>(c);
    name += std::isalnum(u) != 0 && u < 128 ? static_cast<char>(std::tolower(u)) : '_';
  }
  if (name.empty()) name = "track";
  return dir / (name + ".rlg");
}

std::filesystem::path defaultGhostDir() {
  const std::filesystem::path records = defaultRecordsPath();
  return records.empty() ? records : records.parent_path() / "ghosts";
}

}  // namespace redline
