#include "render/quality_preset.h"
#include "render/render_scale.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace redline {
namespace {

TEST(QualityPreset, AutoIsLowOnASoftwareRasteriserAndHighOnAGpu) {
  for (const char* software : {"llvmpipe (LLVM 15.0.6, 256 bits)", "softpipe", "Mesa X11 swrast", "Software Rasterizer"}) {
    EXPECT_EQ(resolveQuality(QualityPreset::Auto, software), QualityPreset::Low) << software;
  }
  for (const char* gpu : {"NVIDIA GeForce RTX 4070/PCIe/SSE2", "AMD Radeon RX 7800 XT (radeonsi, navi32, LLVM 15.0.7)",
                          "Mesa Intel(R) UHD Graphics 630 (CFL GT2)"}) {
    EXPECT_EQ(resolveQuality(QualityPreset::Auto, gpu), QualityPreset::High) << gpu;
  }
  EXPECT_EQ(resolveQuality(QualityPreset::Ultra, "llvmpipe"), QualityPreset::Ultra);  // Asked for, it is kept.
  EXPECT_EQ(resolveQualityFor(QualityPreset::Auto, true), QualityPreset::Low);
  EXPECT_EQ(resolveQualityFor(QualityPreset::Auto, false), QualityPreset::High);
  EXPECT_EQ(resolveQualityFor(QualityPreset::Medium, true), QualityPreset::Medium);
}

TEST(QualityPreset, AutoMustBeResolvedBeforeItsSettings) {
  EXPECT_THROW(renderSettingsFor(QualityPreset::Auto), std::invalid_argument);
}

TEST(QualityPreset, NamesRoundTripAndOthersAreRefused) {
  for (const QualityPreset q :
       {QualityPreset::Auto, QualityPreset::Low, QualityPreset::Medium, QualityPreset::High, QualityPreset::Ultra}) {
    EXPECT_EQ(parseQualityPreset(qualityPresetName(q)), q);
  }
  EXPECT_FALSE(parseQualityPreset("Ultra"));
  EXPECT_FALSE(parseQualityPreset(""));
  EXPECT_FALSE(parseQualityPreset("epic"));
}

TEST(QualityPreset, EachStepUpAddsToTheOneBelow) {
  const RenderSettings low = renderSettingsFor(QualityPreset::Low), medium = renderSettingsFor(QualityPreset::Medium);
  const RenderSettings high = renderSettingsFor(QualityPreset::High), ultra = renderSettingsFor(QualityPreset::Ultra);
  EXPECT_EQ(low.lighting, Lighting::PerVertex);
  EXPECT_EQ(low.msaa_samples, 0);
  EXPECT_EQ(medium.lighting, Lighting::PerFragment);
  EXPECT_EQ(medium.msaa_samples, 0);  // The edge blend instead.
  EXPECT_EQ(high.msaa_samples, 4);
  EXPECT_GT(high.shadow_taps, medium.shadow_taps);
  EXPECT_GT(ultra.shadow_taps, high.shadow_taps);
  EXPECT_GE(ultra.shadow_map_px, high.shadow_map_px);
  EXPECT_GE(high.shadow_map_px, low.shadow_map_px);
  EXPECT_EQ(ultra.quality, QualityPreset::Ultra);
}

// render_scale.h: low draws its scene below the window's pixels; a GPU's presets at them.
TEST(QualityPreset, OnlyLowDrawsItsSceneBelowTheWindowsPixels) {
  EXPECT_LT(renderSettingsFor(QualityPreset::Low).render_scale, 1.0f);
  EXPECT_GE(renderSettingsFor(QualityPreset::Low).render_scale, kRenderScaleMin);
  for (const QualityPreset q : {QualityPreset::Medium, QualityPreset::High, QualityPreset::Ultra}) {
    EXPECT_EQ(renderSettingsFor(q).render_scale, 1.0f) << qualityPresetName(q);
  }
  EXPECT_EQ(renderSettingsFor(resolveQualityFor(QualityPreset::Auto, false)).render_scale, 1.0f);
}

}  // namespace
}  // namespace redline
