#include "render/gl/shader_library.h"

#include <algorithm>
#include <array>
#include <stdexcept>
#include <string>

namespace redline {

namespace {

constexpr ShaderFile kFiles[] = {
#include "shader_sources.inc"
};

const std::array<ProgramRecipe, static_cast<std::size_t>(ProgramId::Count)>& recipes() {
  static const std::array<ProgramRecipe, static_cast<std::size_t>(ProgramId::Count)> r{{
      {"lit_per_vertex", {"version.glsl", "model_uniform.glsl", "lit_per_vertex.vert"}, {"version.glsl", "lit_per_vertex.frag"}},
      {"lit_per_vertex_unshadowed",
       {"version.glsl", "model_uniform.glsl", "lit_per_vertex.vert"},
       {"version.glsl", "lit_per_vertex_unshadowed.frag"}},
      {"pbr",
       {"version.glsl", "model_uniform.glsl", "colour.glsl", "pbr.vert"},
       {"version.glsl", "sky_common.glsl", "pbr.frag"}},
      {"shadow", {"version.glsl", "model_uniform.glsl", "shadow.vert"}, {"version.glsl", "shadow.frag"}},
      {"sky", {"version.glsl", "fullscreen.vert"}, {"version.glsl", "sky_common.glsl", "sky.frag"}},
      {"tonemap", {"version.glsl", "fullscreen.vert"}, {"version.glsl", "colour.glsl", "tonemap.frag"}},
      {"fxaa_bands", {"version.glsl", "fxaa_bands.vert"}, {"version.glsl", "fxaa.frag"}},
      {"copy", {"version.glsl", "copy.vert"}, {"version.glsl", "copy.frag"}},
      {"effects", {"version.glsl", "effects.vert"}, {"version.glsl", "colour.glsl", "effects.frag"}},
      // The scenery's instanced props (render/passes/scenery_pass.h): the same shaders, the
      // model matrix from the instance's attributes. Low's unshadowed (a tree's shadow is not
      // in low's map), per-fragment's with the shadow taps.
      {"lit_per_vertex_instanced",
       {"version.glsl", "model_instanced.glsl", "lit_per_vertex.vert"},
       {"version.glsl", "lit_per_vertex_unshadowed.frag"}},
      {"pbr_instanced",
       {"version.glsl", "model_instanced.glsl", "colour.glsl", "pbr.vert"},
       {"version.glsl", "sky_common.glsl", "pbr.frag"}},
      {"shadow_instanced", {"version.glsl", "model_instanced.glsl", "shadow.vert"}, {"version.glsl", "shadow.frag"}},
      {"upscale", {"version.glsl", "fullscreen.vert"}, {"version.glsl", "upscale.frag"}},
  }};
  return r;
}

}  // namespace

std::span<const ShaderFile> shaderFiles() { return kFiles; }

std::string_view shaderText(std::string_view name) {
  for (const ShaderFile& f : kFiles) {
    if (f.name == name) return f.text;
  }
  throw std::logic_error("no shader file data/shaders/" + std::string(name) + " was embedded");
}

const ProgramRecipe& programRecipe(ProgramId id) { return recipes().at(static_cast<std::size_t>(id)); }

}  // namespace redline
