#pragma once
// The shader files of data/shaders, embedded at build time (cmake/EmbedShaders.cmake), and the
// programs the renderer makes of them. A program's stage is several files joined in order:
// version.glsl first, then shared pieces (colour.glsl, sky_common.glsl), then the stage's own.
//
// Embedded rather than read from data/ at run time: the sources are part of the program, not
// something a player edits, so a `redline` binary draws without a data path and a compile error
// is a build's bug (tests/render/shader_compile_test.cpp compiles every program on a 3.3 core
// context), never a user's bad file.

#include <span>
#include <string_view>
#include <vector>

namespace redline {

struct ShaderFile {
  std::string_view name;  ///< File name in data/shaders, e.g. "pbr.frag".
  std::string_view text;
};

/// Every embedded file, sorted by name.
std::span<const ShaderFile> shaderFiles();
/// The file's text; throws std::logic_error for a name not embedded (a bug in the recipes).
std::string_view shaderText(std::string_view name);

enum class ProgramId {
  LitPerVertex,            ///< Low: lit per vertex, one shadow tap.
  LitPerVertexUnshadowed,  ///< Low: the same outside the shadow map.
  Pbr,                     ///< Medium and up: per-fragment light, HDR out.
  Shadow,                  ///< Depth from the sun.
  Sky,                     ///< The sky and the sun (HDR presets).
  Tonemap,                 ///< HDR to the display.
  FxaaBands,               ///< The edge blend (low and medium).
  Copy,                    ///< The CPU smoothing pass's result copied back (software rasterisers).
  Effects,                 ///< Skid marks, the contact shadow, tyre smoke (passes/effects_pass.h).
  LitPerVertexInstanced,   ///< Low: the scenery's instanced props, unshadowed.
  PbrInstanced,            ///< Medium and up: the same, lit per fragment.
  ShadowInstanced,         ///< The props' depth from the sun.
  Upscale,                 ///< The scene target scaled up to the window, sharpened (passes/upscale_pass.h).
  Count
};

struct ProgramRecipe {
  const char* name;
  std::vector<std::string_view> vertex, fragment;  ///< File names, joined in order.
};

/// The recipe of each ProgramId, by its value.
const ProgramRecipe& programRecipe(ProgramId id);

}  // namespace redline
