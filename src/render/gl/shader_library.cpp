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
      {"lit_per_vertex", {"version.glsl", "lit_per_vertex.vert"}, {"version.glsl", "lit_per_vertex.frag"}},
      {"lit_per_vertex_unshadowed",
       {"version.glsl", "lit_per_vertex.vert"},
       {"version.glsl", "lit_per_vertex_unshadowed.frag"}},
      {"pbr",
       {"version.glsl", "colour.glsl", "pbr.vert"},
       {"version.glsl", "sky_common.glsl", "pbr.frag"}},
      {"shadow", {"version.glsl", "shadow.vert"}, {"version.glsl", "shadow.frag"}},
      {"sky", {"version.glsl", "fullscreen.vert"}, {"version.glsl", "sky_common.glsl", "sky.frag"}},
      {"tonemap", {"version.glsl", "fullscreen.vert"}, {"version.glsl", "colour.glsl", "tonemap.frag"}},
      {"fxaa_bands", {"version.glsl", "fxaa_bands.vert"}, {"version.glsl", "fxaa.frag"}},
      {"copy", {"version.glsl", "copy.vert"}, {"version.glsl", "copy.frag"}},
      {"effects", {"version.glsl", "effects.vert"}, {"version.glsl", "colour.glsl", "effects.frag"}},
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
