// gsbump core (internal): the files of shaders/ and the GLSL generated from shaders/shared.defs,
// embedded at build time by cmake/embed_shaders.cmake (a table of raw string literals).
#pragma once

namespace gsb {

struct EmbeddedShader {
  const char* name;  // path relative to shaders/, e.g. "lib/shading.glsl"
  const char* source;
};
extern const EmbeddedShader kEmbeddedShaders[];
extern const int kEmbeddedShaderCount;

}  // namespace gsb
