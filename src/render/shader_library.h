// gsbump render: the shader sources under shaders/, embedded into the binary at build
// time (cmake/embed_shaders.cmake), and the assembly of one stage's source strings.
//
// Naming rule for shaders/: <what it does>.<stage> for stage entry points (vert, geom,
// frag) and lib/<topic>.glsl for interface-free functions shared between stages; each
// lib function has a C++ twin of the same name in src/core (see the file's header).
// `#include "lib/x.glsl"` lines are expanded here, each file at most once per stage.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "core/status.h"

namespace gsb {

struct EmbeddedShader {
  const char* name;    // path relative to shaders/, e.g. "lib/shading.glsl"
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
