// gsbump core: the setup shaders as a kit. The GLSL that builds the tangent frame in the
// geometry stage (and the vertex and fragment stages it is drawn with), assembled for a
// method and a set of feature bits exactly as gsbump's own renderer compiles it.
//
// The files are installed under share/gsbump/shaders/ (the same tree as shaders/ in the
// source, plus lib/shared_defs.glsl and lib/capture_record.glsl generated from
// shaders/shared.defs) and embedded in the library, so setupStageSource needs no files at
// run time. docs/shader-kit.md is the contract: inputs, outputs, uniforms, bindings, defines.
//
//   auto vs = gsb::setupStageSource(gsb::Path::kGs, gsb::ShaderStage::kVertex, features);
//   auto gs = gsb::setupStageSource(gsb::Path::kGs, gsb::ShaderStage::kGeometry, features);
//   auto fs = gsb::setupStageSource(gsb::Path::kGs, gsb::ShaderStage::kFragment, features);
//   glShaderSource(shader, vs->strings.size(), pointers to vs->strings, nullptr);  // one per string
//
// The strings are: "#version 450 core", the defines, then the entry file with every
// `#include "x"` expanded in place. Each included file is wrapped in its own include guard
// (GSB_INCLUDED_<n>) and numbered with #line <line> <n>, n the file's index in
// StageSource::files, so a driver's "0:12(3)" names files[0] line 12; a file included under an
// #if that the GLSL preprocessor drops is dropped, guard and all, and may be included again
// elsewhere.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <gsbump/core/path.h>
#include <gsbump/core/status.h>
#include <gsbump/core/tangent_frame.h>

namespace gsb {

// Feature bits: the shader variant a scene needs. Bits 0-7 are material features;
// bits 8-10 hold the light count (1..4).
enum Feature : std::uint32_t {
  kFeatureNormalMap = 1u << 0,      // sample a tangent-space normal map (else the flat normal)
  kFeatureBaseTexture = 1u << 1,    // sample a base-colour texture (else a constant colour)
  kFeatureSpecular = 1u << 2,       // Blinn-Phong specular term
  kFeatureCubeNormalize = 1u << 3,  // normalise l, v, h by a normalization cube map (the Cg book's), not normalize()
  kFeatureDisplace = 1u << 4,       // vertices move along the normal by the height map; per-face normals
  kFeatureShadow = 1u << 5,         // a shadow-map pass for light 0, looked up by every path
  kFeaturePlacement = 1u << 6,      // some draw has a placement (core/placement.h): the gs vertex stage places
  kFeatureDeform = 1u << 7,         // some draw is skinned or morphed (core/deformation.h): the gs vertex stage deforms
};
constexpr int kMaxLights = 4;
constexpr std::uint32_t kLightCountShift = 8;
constexpr std::uint32_t lightCountBits(int n) { return std::uint32_t(n) << kLightCountShift; }
constexpr int lightCountOf(std::uint32_t features) { return int((features >> kLightCountShift) & 7u); }

enum class ShaderStage : std::uint8_t { kVertex, kGeometry, kFragment };

// The strings handed to glShaderSource for one stage, and the files they came from (for the
// driver's messages: source-string number n is files[n]).
struct StageSource {
  std::vector<std::string> strings;
  std::vector<std::string> files;
  std::string joined() const;
};

// One file of the kit by its path relative to shaders/ ("kernels/lengyel.glsl"), or kUsage
// naming it.
[[nodiscard]] Result<std::string> shaderSource(std::string_view name);
// The names of every file of the kit, sorted.
std::vector<std::string> shaderFiles();

// An entry file with `defines` ("NAME" or "NAME VALUE") and its includes expanded. Errors:
// kUsage for a file not in the kit, kInvalidInput for a malformed #include or an include cycle,
// each naming the file and line.
[[nodiscard]] Result<StageSource> assembleStage(std::string_view entryFile, const std::vector<std::string>& defines);

// The entry file and the defines of one stage of `method` for `features`, as gsbump's renderer
// builds them (render/program_cache.h adds only test-only defines: capture, faults, interface
// variants). Stages: a geometry-stage method (gs, gs-kilgard, up) has all three
// (passthrough.vert, tangent_setup.geom with the convention's frame kernel, shade.frag); an
// attribute method (cpu, cpu-smooth, mikktspace, ...) has vertex (attrib_tangent.vert, which reads
// the tangent attribute) and fragment; derivative has vertex and fragment (the frame is built per
// pixel). `formulation` naive is used where the method has one (else ignored).
// Errors (kUsage, naming what was asked): a stage the method does not have; a method whose frame
// is not built by these stages (compute: tangent_setup.comp is bound to the renderer's buffers,
// see docs/shader-kit.md); a light count outside 1..kMaxLights; unknown feature bits.
struct StageRecipe {
  std::string entry;
  std::vector<std::string> defines;
};
[[nodiscard]] Result<StageRecipe> setupStageRecipe(Path method, ShaderStage stage, std::uint32_t features,
                                                   Formulation formulation = Formulation::kRobust);
[[nodiscard]] Result<StageSource> setupStageSource(Path method, ShaderStage stage, std::uint32_t features,
                                                   Formulation formulation = Formulation::kRobust);

}  // namespace gsb
