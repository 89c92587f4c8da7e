// `redline render` offscreen (SDL_VIDEODRIVER=offscreen, EGL): the frame is not blank and the
// HUD is drawn over it. Where no display or EGL can be made the render command says so and
// exits 1; these tests then skip with its reason rather than fail.

#include <gtest/gtest.h>
#define STB_IMAGE_IMPLEMENTATION  // This test is the one user of stb_image's reader.
#include <sched.h>
#include <stb_image.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "assets/car_loader.h"
#include "assets/car_mesh.h"
#include "render/car_lights.h"
#include "render/quality_preset.h"
#include "scratch_dir.h"

namespace redline {
namespace {

struct Image {
  int width = 0, height = 0;
  std::vector<unsigned char> rgb;
  [[nodiscard]] const unsigned char* at(int x, int y) const {
    return &rgb[(static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) * 3];
  }
};

/// Runs `redline render` into `png`; empty with `why` set when it could not render. With `json`,
/// the command's --json output goes there; `env`: variables set for the command ("A=1 B=2").
std::optional<Image> render(const std::string& png, const std::string& flags, std::string& why,
                            std::string* json = nullptr, const std::string& env = "") {
  const std::string log = png + ".log";
  // Leak checking is off for this one command (ASan's other checks and UBSan stay on): Mesa's
  // llvmpipe driver, loaded by EGL with dlopen, keeps two 56-byte blocks for the life of the
  // process, and LeakSanitizer cannot name the library they come from to suppress only them.
  const std::string cmd = "SDL_VIDEODRIVER=offscreen ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 " + env + " " +
                          std::string(REDLINE_BINARY) + " render --out " + png +
                          " --frames 3 --width 480 --height 270 " + flags +
                          (json != nullptr ? " --json > " + png + ".json" : std::string(" > /dev/null")) + " 2> " + log;
  const int rc = std::system(cmd.c_str());
  if (rc != 0) {
    std::FILE* f = std::fopen(log.c_str(), "r");
    char line[512] = {};
    if (f != nullptr) {
      if (std::fgets(line, sizeof line, f) == nullptr) line[0] = 0;
      std::fclose(f);
    }
    why = line;
    return std::nullopt;
  }
  Image img;
  int channels = 0;
  unsigned char* data = stbi_load(png.c_str(), &img.width, &img.height, &channels, 3);
  if (data == nullptr) {
    why = "unreadable PNG";
    return std::nullopt;
  }
  img.rgb.assign(data, data + static_cast<std::size_t>(img.width) * static_cast<std::size_t>(img.height) * 3);
  stbi_image_free(data);
  if (json != nullptr) {
    std::ifstream in(png + ".json");
    json->assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  return img;
}

std::string tempPng(const char* name) {
  return (test::scratchDir("render") / (std::string(name) + ".png")).string();
}

/// Mean absolute difference of two images over a rectangle (0..255).
double meanDiff(const Image& a, const Image& b, int x0, int y0, int x1, int y1) {
  double sum = 0;
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) {
      for (int c = 0; c < 3; ++c) sum += std::abs(a.at(x, y)[c] - b.at(x, y)[c]);
    }
  }
  return sum / (3.0 * (x1 - x0) * (y1 - y0));
}

/// Colour bytes that differ between two frames; every byte when their sizes differ.
std::size_t bytesDiffering(const Image& a, const Image& b) {
  if (a.rgb.size() != b.rgb.size()) return std::max(a.rgb.size(), b.rgb.size());
  std::size_t differ = 0;
  for (std::size_t i = 0; i < a.rgb.size(); ++i) differ += a.rgb[i] != b.rgb[i] ? 1 : 0;
  return differ;
}

TEST(RenderOffscreen, FrameIsNotBlankAndHudIsDrawn) {
  std::string why;
  const std::optional<Image> with = render(tempPng("hud"), "", why);
  if (!with && why.find("cannot render") != std::string::npos) GTEST_SKIP() << why;
  ASSERT_TRUE(with) << why;
  const std::optional<Image> without = render(tempPng("nohud"), "--no-hud", why);
  ASSERT_TRUE(without) << why;
  ASSERT_EQ(with->width, 480);
  ASSERT_EQ(with->height, 270);

  // Not blank: many distinct colours (sky, road, grass, buildings, car), not one clear colour.
  std::vector<bool> seen(1 << 12, false);
  int distinct = 0;
  for (std::size_t i = 0; i + 2 < without->rgb.size(); i += 3) {
    const int key = (without->rgb[i] >> 4) << 8 | (without->rgb[i + 1] >> 4) << 4 | (without->rgb[i + 2] >> 4);
    if (!seen[static_cast<std::size_t>(key)]) seen[static_cast<std::size_t>(key)] = true, ++distinct;
  }
  EXPECT_GT(distinct, 30) << "the frame is (nearly) one colour";

  // The HUD: its lap box top left and its tachometer bottom right differ from the bare scene;
  // the sim is deterministic, so the middle of the scene is the same in both.
  EXPECT_GT(meanDiff(*with, *without, 4, 4, 80, 40), 10.0) << "no lap panel top left";
  EXPECT_GT(meanDiff(*with, *without, 360, 150, 476, 266), 10.0) << "no tachometer bottom right";
  EXPECT_LT(meanDiff(*with, *without, 200, 150, 340, 265), 2.0) << "the scene itself changed";
}

TEST(RenderOffscreen, TheMirrorShowsTheRoadBehindInAStripAtTheTop) {
  std::string why;
  const std::optional<Image> with = render(tempPng("mirror"), "--no-hud --mirror", why);
  if (!with && why.find("cannot render") != std::string::npos) GTEST_SKIP() << why;
  ASSERT_TRUE(with) << why;
  const std::optional<Image> without = render(tempPng("nomirror"), "--no-hud", why);
  ASSERT_TRUE(without) << why;
  // The strip: 30% of the width, centred, 4:1, near the top (480×270: x 168..312, y 7..43 from
  // the top). It holds the road behind, so its lower half is darker than the sky it replaces.
  EXPECT_GT(meanDiff(*with, *without, 175, 25, 305, 40), 10.0) << "no mirror";
  EXPECT_LT(meanDiff(*with, *without, 0, 120, 480, 270), 2.0) << "the mirror changed the scene below it";
}

/// The number after `"key":` in a one-line JSON object, or −1.
double jsonNumber(const std::string& json, const std::string& key) {
  const std::size_t at = json.find("\"" + key + "\":");
  return at == std::string::npos ? -1.0 : std::atof(json.c_str() + at + key.size() + 3);
}

/// A view rendered twice: with `flags`, then with `flags_b` and `env_b` set. `skipped` where no GL
/// context can be made (the tests then skip with `why`); otherwise both frames are there.
struct RenderedPair {
  std::optional<Image> a, b;
  std::string json, json_b, why;
  bool skipped = false;
};
RenderedPair renderPair(const char* name, const std::string& flags, const std::string& flags_b,
                        const std::string& env_b = "") {
  RenderedPair r;
  r.a = render(tempPng(name), flags, r.why, &r.json);
  if (!r.a && r.why.find("cannot render") != std::string::npos) {
    r.skipped = true;
    return r;
  }
  EXPECT_TRUE(r.a) << r.why;
  r.b = render(tempPng((std::string(name) + "_b").c_str()), flags_b, r.why, &r.json_b, env_b);
  EXPECT_TRUE(r.b) << r.why;
  return r;
}

/// renderPair, and the two frames the same byte for byte.
RenderedPair renderWithAndWithout(const char* name, const std::string& flags, const std::string& flags_b,
                                  const std::string& env_b = "") {
  RenderedPair r = renderPair(name, flags, flags_b, env_b);
  if (r.a && r.b) {
    EXPECT_EQ(bytesDiffering(*r.a, *r.b), 0u) << flags_b << " " << env_b;
  }
  return r;
}

/// Standard deviation of the luminance (0..255) over a rectangle.
double lumaSpread(const Image& img, int x0, int y0, int x1, int y1) {
  double sum = 0, sum2 = 0;
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) {
      const unsigned char* p = img.at(x, y);
      const double l = 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
      sum += l;
      sum2 += l * l;
    }
  }
  const double n = static_cast<double>(x1 - x0) * (y1 - y0), mean = sum / n;
  return std::sqrt(std::max(0.0, sum2 / n - mean * mean));
}

TEST(RenderOffscreen, TheInsideViewShowsTheCockpit) {
  // assets/cockpit_mesh.h: from the seat the lower part of the frame is the dash, the binnacle's
  // dials and the wheel's rim, not the one dark slab the inside camera showed before (luminance
  // spread 2.3 there, measured on the old build at this view; 30.7 on low and 38.7 on high with
  // the cockpit). Both lighting paths: the cabin is drawn by every preset.
  for (const char* q : {"low", "high"}) {
    std::string why;
    const std::optional<Image> img =
        render(tempPng((std::string("cockpit_") + q).c_str()),
               std::string("--no-hud --camera inside --warmup-s 20 --quality ") + q, why);
    if (!img && why.find("cannot render") != std::string::npos) GTEST_SKIP() << why;
    ASSERT_TRUE(img) << q << ": " << why;
    // The lower quarter, in from the sides (480x270: x 60..420, y 205..265).
    EXPECT_GT(lumaSpread(*img, 60, 205, 420, 265), 8.0) << q << ": the cockpit's lower part is one flat colour";
  }
}

TEST(RenderOffscreen, OcclusionCullingLeavesOutChunksAndChangesNoPixel) {
  // Among the city blocks of the lap's second half, the chunks behind the buildings are left out;
  // the frame must be the same, pixel for pixel, as the one drawn with every chunk in the frustum.
  // The chase camera at two places, and the inside camera with the mirror (its own culler).
  // 74 s into the AI's laps is 0.81 of its 90.6 s lap on the minimum-curvature line, among the
  // blocks (80 s was the same place at the old line's 98.4 s lap).
  for (const char* view : {"--warmup-s 3", "--warmup-s 74", "--warmup-s 74 --camera inside --mirror"}) {
    const std::string flags = std::string("--no-hud ") + view;
    const RenderedPair r = renderWithAndWithout("occlusion", flags, flags + " --no-occlusion");
    if (r.skipped) GTEST_SKIP() << r.why;
    EXPECT_GT(jsonNumber(r.json, "chunks_hidden_median"), 10.0) << r.json;
    EXPECT_EQ(jsonNumber(r.json_b, "chunks_hidden_median"), 0.0) << r.json_b;
    EXPECT_LT(jsonNumber(r.json, "triangles_drawn_median"), jsonNumber(r.json_b, "triangles_drawn_median"));
  }
}

TEST(RenderOffscreen, TheSmoothingPassLeftOffTheOpenSkyChangesNoPixel) {
  // The sky above the skyline is cleared instead of smoothed (render/skyline.h): the frame must be
  // the one smoothed all over, border rows included.
  for (const char* view : {"--warmup-s 3", "--warmup-s 80 --camera inside --mirror", "--camera bumper"}) {
    const std::string flags = std::string("--no-hud ") + view;
    const RenderedPair r = renderWithAndWithout("sky_cleared", flags, flags + " --smooth-sky");
    if (r.skipped) GTEST_SKIP() << r.why;
  }
}

TEST(RenderOffscreen, HandingTheSceneOverInRunsDrawsEveryChunkAndChangesNoPixel) {
  // The scene pass flushed to the rasteriser in runs (RenderSettings::submit_parts): the same
  // chunks, in the same order, so the same frame as one flush at the end; 64 runs put a run's
  // end between nearly every two chunks, and at the unshadowed chunks' start.
  struct View {
    const char* flags;
    const char* runs;
  };
  for (const View view : {View{"--warmup-s 3", ""}, View{"--warmup-s 80", " --submit-parts 64"}}) {
    const std::string flags = std::string("--no-hud ") + view.flags;
    const RenderedPair r = renderWithAndWithout("runs", flags + view.runs, flags + " --submit-parts 1");
    if (r.skipped) GTEST_SKIP() << r.why;
    EXPECT_EQ(jsonNumber(r.json, "triangles_drawn_median"), jsonNumber(r.json_b, "triangles_drawn_median"));
  }
}

bool hasKey(const std::string& json, const std::string& key, bool value) {
  return json.find("\"" + key + "\":" + (value ? "true" : "false")) != std::string::npos;
}

TEST(RenderOffscreen, TheSmoothingPassOnTheCpuGivesTheShadersFrame) {
  // render/software/smoothing_filter.h: on llvmpipe the scene is drawn to the window's framebuffer, the
  // pass runs on the CPU over it read back, and what it changed is copied back. Its sums are the
  // shader's; the frames differ only where an edge rasterises a pixel over in the window's
  // framebuffer (its rows lie the other way up in memory) or float rounding tips a threshold:
  // 0.1 % of the bytes at most in these views. A frame copied back upside down, shifted, or
  // with red and blue swapped would differ in most of them.
  // At render scale 1: below it the two paths also scale up differently (the CPU's sharpening
  // takes its lobe from luma, the shader's per channel; render/software/bilinear_upscale.h).
  for (const char* view : {"--warmup-s 3", "--warmup-s 80 --camera inside --mirror", "--camera bumper --smooth-sky"}) {
    const std::string flags = std::string("--no-hud --render-scale 1 ") + view;
    const RenderedPair r = renderPair("smooth_cpu", flags, flags + " --shader-smoothing");
    if (r.skipped) GTEST_SKIP() << r.why;
    ASSERT_TRUE(r.a && r.b) << r.why;
    EXPECT_TRUE(hasKey(r.json_b, "smoothing_on_cpu", false)) << r.json_b;
    const bool software = r.json.find("llvmpipe") != std::string::npos || r.json.find("softpipe") != std::string::npos;
    EXPECT_TRUE(hasKey(r.json, "smoothing_on_cpu", software)) << r.json;
    ASSERT_EQ(r.a->rgb.size(), r.b->rgb.size());
    EXPECT_LE(bytesDiffering(*r.a, *r.b), r.a->rgb.size() / 100) << view;  // 1 %
    EXPECT_LT(meanDiff(*r.a, *r.b, 0, 0, r.a->width, r.a->height), 0.1) << view;
  }
}

TEST(RenderOffscreen, ACarModelThatWillNotReadIsBadInputBeforeAWindowOpens) {
  namespace fs = std::filesystem;
  const fs::path dir = test::scratchDir("render_model");
  std::ifstream in(std::string(REDLINE_DATA_DIR) + "/cars/audi_r8.toml");
  std::ofstream(dir / "car.toml") << in.rdbuf() << "\n[visual]\nmodel = \"body.obj\"\n";
  std::ofstream(dir / "body.obj") << "not a mesh\n";
  const std::string cmd = "SDL_VIDEODRIVER=offscreen " + std::string(REDLINE_BINARY) + " render --out /dev/null --car " +
                          (dir / "car.toml").string() + " > /dev/null 2> " + (dir / "log").string();
  const int rc = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(rc));
  EXPECT_EQ(WEXITSTATUS(rc), 2);
  std::ifstream log(dir / "log");
  const std::string text((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("body.obj"), std::string::npos) << text;
  EXPECT_NE(text.find("visual.model"), std::string::npos) << text;
}

TEST(RenderOffscreen, EveryQualityPresetRendersWithNoGlError) {
  // render/quality_preset.h: each preset through the same pipeline, KHR_debug's callback on
  // (REDLINE_GL_DEBUG=1) where the context has it and glGetError drained every frame; the JSON
  // names the preset it drew, the draw calls, and the GPU time where timer queries answer.
  for (const char* q : {"low", "medium", "high", "ultra"}) {
    std::string why, json;
    const std::optional<Image> img =
        render(tempPng(q), std::string("--no-hud --quality ") + q, why, &json, "REDLINE_GL_DEBUG=1");
    if (!img && why.find("cannot render") != std::string::npos) GTEST_SKIP() << why;
    ASSERT_TRUE(img) << q << ": " << why;
    EXPECT_NE(json.find(std::string("\"quality\":\"") + q + "\""), std::string::npos) << json;
    EXPECT_EQ(jsonNumber(json, "gl_errors"), 0.0) << q << ": " << json;
    EXPECT_GT(jsonNumber(json, "draw_calls_median"), 5.0) << json;
    // Timer queries are core in GL 3.3; render waits for each frame (glFinish), so frame 1's
    // results are in by frame 2's start: a median, not null, from the 3 frames.
    EXPECT_EQ(json.find("\"gpu_ms_median\":null"), std::string::npos) << q << ": " << json;
    EXPECT_GT(jsonNumber(json, "gpu_ms_median"), 0.0) << q << ": " << json;
    // Not blank: the sky, the road, the grass and the car are apart in the frame's colours.
    std::vector<bool> seen(1 << 12, false);
    int distinct = 0;
    for (std::size_t i = 0; i + 2 < img->rgb.size(); i += 3) {
      const int key = (img->rgb[i] >> 4) << 8 | (img->rgb[i + 1] >> 4) << 4 | (img->rgb[i + 2] >> 4);
      if (!seen[static_cast<std::size_t>(key)]) seen[static_cast<std::size_t>(key)] = true, ++distinct;
    }
    EXPECT_GT(distinct, 30) << q << ": the frame is (nearly) one colour";
  }
}

TEST(RenderOffscreen, AShortRenderReportsAPossibleGpuTime) {
  // gl/gpu_timer.h: `render --frames 3` once reported gpu_ms_median 41397554 (11.5 hours: llvmpipe's
  // reading of a query whose begin no rasteriser thread recorded, the machine's uptime in ns). No
  // pass's GPU time can be longer than the whole command took, so each is under the command's own
  // wall time, on both lighting paths, or null; and every frame is read once (finish()).
  for (const char* q : {"low", "high"}) {
    std::string why, json;
    const auto start = std::chrono::steady_clock::now();
    const std::optional<Image> img = render(tempPng((std::string("gpu_ms_") + q).c_str()),
                                            std::string("--no-hud --quality ") + q, why, &json);
    const double wall_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    if (!img && why.find("cannot render") != std::string::npos) GTEST_SKIP() << why;
    ASSERT_TRUE(img) << q << ": " << why;
    const double timed = jsonNumber(json, "gpu_frames_timed"), rejected = jsonNumber(json, "gpu_frames_rejected");
    EXPECT_LE(timed + rejected, 3.0) << json;
    if (json.find("\"gpu_ms_median\":null") != std::string::npos) {
      EXPECT_EQ(timed, 0.0) << json;
      continue;
    }
    EXPECT_GT(timed, 0.0) << json;
    const double gpu_ms = jsonNumber(json, "gpu_ms_median");
    EXPECT_GT(gpu_ms, 0.0) << q << ": " << json;
    for (const char* pass : {"shadow", "opaque", "post"}) {
      EXPECT_LT(jsonNumber(json, pass), wall_ms) << q << ": the " << pass << " pass took longer than the command: " << json;
    }
  }
}

TEST(RenderOffscreen, TheShadowPassesDrawTheCoarsestCar) {
  // car_lights.h's carShadowLevel: high's two cascades once drew the finest body (33,608
  // triangles) for an outline the coarsest draws alike. From 5 m away the view draws the finest
  // car; each of the two maps holds the coarsest shell (body and glass) and its four wheels.
  const Result<CarSettings> car = loadCarFile(std::string(REDLINE_DATA_DIR) + "/cars/audi_r8.toml");
  ASSERT_TRUE(car) << car.error().message();
  const CarMeshes meshes = buildCarMeshes(car.value());
  const CarLevel& coarse = meshes.levels[static_cast<std::size_t>(carShadowLevel())];
  const double per_map = static_cast<double>(coarse.body.triangles.size() + coarse.glass.triangles.size() +
                                             4 * coarse.wheel.triangles.size());
  std::string why, json;
  const std::optional<Image> img =
      render(tempPng("shadow_car_level"), "--no-hud --quality high --view-distance-m 5", why, &json);
  if (!img && why.find("cannot render") != std::string::npos) GTEST_SKIP() << why;
  ASSERT_TRUE(img) << why;
  EXPECT_EQ(jsonNumber(json, "car_triangles_shadow_median"), 2 * per_map) << json;
  // The view's car is the finer: the shadow passes' level is their own, not the view's.
  const CarLevel& finest = meshes.levels[0];
  EXPECT_GT(jsonNumber(json, "triangles_drawn_median") - jsonNumber(json, "triangles_shadow_median"),
            static_cast<double>(finest.body.triangles.size()))
      << json;
}

TEST(RenderOffscreen, AutoQualityIsLowOnASoftwareRasteriser) {
  std::string why, json;
  const std::optional<Image> img = render(tempPng("auto"), "--no-hud", why, &json);
  if (!img && why.find("cannot render") != std::string::npos) GTEST_SKIP() << why;
  ASSERT_TRUE(img) << why;
  const std::string key = "\"gl_renderer\":\"";
  const std::size_t at = json.find(key);
  ASSERT_NE(at, std::string::npos) << json;
  const std::size_t from = at + key.size();
  const bool software = redline::softwareRasteriser(json.substr(from, json.find('"', from) - from));
  EXPECT_NE(json.find(software ? "\"quality\":\"low\"" : "\"quality\":\"high\""), std::string::npos) << json;
}

// Runs `redline ARGS`, which must be refused as bad input: exit code 2, with what it printed on
// stderr returned for the test to read (one line naming the flag, as the CLI contract says).
std::string refusedWith(const std::string& args, const char* log_name) {
  const std::string log = tempPng(log_name) + ".log";
  const std::string cmd = std::string(REDLINE_BINARY) + " " + args + " > /dev/null 2> " + log;
  const int rc = std::system(cmd.c_str());
  EXPECT_TRUE(WIFEXITED(rc)) << args;
  EXPECT_EQ(WEXITSTATUS(rc), 2) << args;
  std::ifstream in(log);
  return {(std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>()};
}

TEST(RenderOffscreen, BadQualityIsBadInputInOneLine) {
  const std::string text = refusedWith("render --out /dev/null --quality epic", "bad_quality");
  EXPECT_NE(text.find("--quality"), std::string::npos) << text;
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1) << text;
}

TEST(RenderOffscreen, BadTimeOfDayIsBadInputInOneLine) {
  // render/time_of_day.h: morning, noon or evening; anything else names the flag, exit 2.
  for (const char* command : {"render --out /dev/null --time-of-day dusk", "play --time-of-day midnight"}) {
    const std::string text = refusedWith(command, "bad_time_of_day");
    EXPECT_NE(text.find("--time-of-day"), std::string::npos) << text;
    EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1) << text;
  }
}

// The set of near-white pixels (the HUD's text) in a rectangle, as indices.
std::vector<std::size_t> whitePixels(const Image& img, int x0, int y0, int x1, int y1) {
  std::vector<std::size_t> out;
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) {
      const unsigned char* p = img.at(x, y);
      if (p[0] > 235 && p[1] > 235 && p[2] > 235) out.push_back(static_cast<std::size_t>(y * img.width + x));
    }
  }
  return out;
}

TEST(RenderOffscreen, RenderScaleDrawsTheSceneSmallerAndTheHudAtTheWindowsPixels) {
  // render/render_scale.h: at 0.5 the passes draw into a 240×135 target (as GL holds it), and
  // the frame written is the window's 480×270, on both paths: low's upscale on the CPU (on a
  // software rasteriser) and the sharpening shader (high). The HUD is drawn after, into the
  // window: its text's pixels are where they are at scale 1, not a 240×135 HUD stretched.
  for (const char* q : {"low", "high"}) {
    std::string why, json_full, json_half;
    const std::optional<Image> full =
        render(tempPng((std::string("scale_full_") + q).c_str()), std::string("--render-scale 1 --quality ") + q, why, &json_full);
    if (!full && why.find("cannot render") != std::string::npos) GTEST_SKIP() << why;
    ASSERT_TRUE(full) << why;
    const std::optional<Image> half = render(tempPng((std::string("scale_half_") + q).c_str()),
                                             std::string("--render-scale 0.5 --quality ") + q, why, &json_half,
                                             "REDLINE_GL_DEBUG=1");
    ASSERT_TRUE(half) << q << ": " << why;
    EXPECT_EQ(jsonNumber(json_full, "internal_width"), 480.0) << json_full;
    EXPECT_EQ(jsonNumber(json_full, "internal_height"), 270.0) << json_full;
    EXPECT_EQ(jsonNumber(json_half, "render_scale"), 0.5) << json_half;
    EXPECT_EQ(jsonNumber(json_half, "internal_width"), 240.0) << json_half;
    EXPECT_EQ(jsonNumber(json_half, "internal_height"), 135.0) << json_half;
    EXPECT_EQ(jsonNumber(json_half, "gl_errors"), 0.0) << json_half;
    ASSERT_EQ(half->width, 480);
    ASSERT_EQ(half->height, 270);
    // The scene is there, scaled up: the middle of the frame near the full-size one's.
    EXPECT_LT(meanDiff(*full, *half, 120, 100, 360, 260), 20.0) << q;
    // The HUD's lap panel, top left: its white text on the same pixels at both scales.
    const std::vector<std::size_t> a = whitePixels(*full, 0, 0, 160, 60), b = whitePixels(*half, 0, 0, 160, 60);
    ASSERT_GT(a.size(), 20u) << q << ": no HUD text found top left";
    std::vector<std::size_t> both;
    std::set_intersection(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(both));
    const double jaccard = static_cast<double>(both.size()) / static_cast<double>(a.size() + b.size() - both.size());
    EXPECT_GT(jaccard, 0.9) << q << ": " << a.size() << " and " << b.size() << " white pixels, " << both.size() << " shared";
  }
}

TEST(RenderOffscreen, BadRenderScaleIsBadInputInOneLine) {
  // render/render_scale.h: a plain decimal from 0.25 to 1; anything else names the flag, exit 2.
  for (const char* command : {"render --out /dev/null --render-scale 2", "render --out /dev/null --render-scale 0.1",
                              "render --out /dev/null --render-scale half", "play --render-scale 1.5x"}) {
    const std::string text = refusedWith(command, "bad_render_scale");
    EXPECT_NE(text.find("--render-scale"), std::string::npos) << text;
    EXPECT_NE(text.find("0.25 to 1"), std::string::npos) << text;
    EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1) << text;
  }
}

TEST(RenderOffscreen, BadCameraIsBadInput) {
  const std::string cmd = std::string(REDLINE_BINARY) + " render --out /dev/null --camera sideways > /dev/null 2>&1";
  const int rc = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(rc));
  EXPECT_EQ(WEXITSTATUS(rc), 2);
}

}  // namespace
}  // namespace redline
