// gsbump render: the shader sources under shaders/, embedded into the binary at build
// time (cmake/embed_shaders.cmake), and the assembly of one stage's source strings.
//
// Naming rule for shaders/: <what it does>.<stage> for stage entry points (vert, geom,
// frag) and lib/<topic>.glsl for interface-free functions shared between stages; a lib
// function with a C++ twin has one of the same name in src/core, and each file's header
// names its twins and its GPU-only functions (derivativeFrame, cubeNormalize, ...). Two
// lib files are generated from shaders/shared.defs and embedded with the rest:
// lib/shared_defs.glsl (flags, epsilons, units, locations) and lib/capture_record.glsl.
// `#include "lib/x.glsl"` lines are expanded here, each file at most once per stage.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <gsbump/core/status.h>

namespace gsb {

struct EmbeddedShader {
  const char* name;  // path relative to shaders/, e.g. "lib/shading.glsl"
  const char* source;
};
extern const EmbeddedShader kEmbeddedShaders[];
extern const int kEmbeddedShaderCount;

// Source of one embedded file, or an error naming it.
Result<std::string> shaderSource(std::string_view name);

// The strings handed to glShaderSource for one stage: the #version line, one #define
// per feature, then the entry file with its includes expanded. Also returned: the
// files in order, for error messages.
struct StageSource {
  std::vector<std::string> strings;
  std::vector<std::string> files;
  std::string joined() const;
};
Result<StageSource> assembleStage(std::string_view entryFile, const std::vector<std::string>& defines);

}  // namespace gsb
