#include <gsbump/core/shader_kit.h>

#include <algorithm>
#include <sstream>

#include <gsbump/core/frame_kernel.h>
#include "core/embedded_shaders.h"
#include "core/stage_recipe.h"

namespace gsb {

Result<std::string> shaderSource(std::string_view name) {
  for (int i = 0; i < kEmbeddedShaderCount; ++i)
    if (name == kEmbeddedShaders[i].name) return std::string(kEmbeddedShaders[i].source);
  return makeError(ErrorCode::kUsage, "shader kit: no file '" + std::string(name) + "' (shaders/)");
}

std::vector<std::string> shaderFiles() {
  std::vector<std::string> names;
  for (int i = 0; i < kEmbeddedShaderCount; ++i) names.emplace_back(kEmbeddedShaders[i].name);
  std::sort(names.begin(), names.end());
  return names;
}

namespace {

// Expands `file` into `out`, each file numbered by its index in `files` (first appearance) and
// wrapped in an include guard, so that the GLSL preprocessor, not this expansion, decides which
// copy counts: a file first included under a dropped #if is still defined where it is included
// again. `stack` holds the files being expanded (a cycle is an error).
Status expand(std::string_view file, std::vector<std::string>& files, std::vector<std::string>& stack, std::string& out) {
  if (std::find(stack.begin(), stack.end(), file) != stack.end())
    return makeError(ErrorCode::kInvalidInput, "shader kit: '" + std::string(file) + "' includes itself (through " + stack.back() + ")");
  Result<std::string> src = shaderSource(file);
  if (!src.isOk()) return src.status();
  auto at = std::find(files.begin(), files.end(), file);
  const int index = int(at - files.begin());
  if (at == files.end()) files.emplace_back(file);
  const std::string guard = "GSB_INCLUDED_" + std::to_string(index);
  stack.emplace_back(file);
  out += "#ifndef " + guard + "\n#define " + guard + "\n#line 1 " + std::to_string(index) + "\n";
  std::istringstream in(src.value());
  std::string line;
  int lineNo = 0;
  while (std::getline(in, line)) {
    ++lineNo;
    const std::string_view key = "#include \"";
    if (line.rfind(key, 0) == 0) {
      const std::size_t end = line.find('"', key.size());
      if (end == std::string::npos)
        return makeError(ErrorCode::kInvalidInput,
                         "shader kit: " + std::string(file) + ":" + std::to_string(lineNo) + ": malformed #include");
      if (Status st = expand(line.substr(key.size(), end - key.size()), files, stack, out); !st) return st;
      out += "#line " + std::to_string(lineNo + 1) + " " + std::to_string(index) + "\n";
      continue;
    }
    out += line + "\n";
  }
  out += "#endif\n";
  stack.pop_back();
  return Status::ok();
}

}  // namespace

Result<StageSource> assembleStage(std::string_view entryFile, const std::vector<std::string>& defines) {
  StageSource s;
  s.strings.push_back("#version 450 core\n");
  std::string defs;
  for (const std::string& d : defines) defs += "#define " + d + "\n";
  s.strings.push_back(defs);
  std::string body;
  std::vector<std::string> stack;
  if (Status st = expand(entryFile, s.files, stack, body); !st) return st;
  s.strings.push_back(body);
  return s;
}

std::string StageSource::joined() const {
  std::string all;
  for (const std::string& x : strings) all += x;
  return all;
}

StageRecipe stageRecipe(const Method& m, ShaderStage stage, std::uint32_t features, bool naive) {
  const bool geometry = m.stage == SetupStage::kGeometry, attribute = m.stage == SetupStage::kAttribute;
  StageRecipe r;
  r.defines.push_back("GSB_LIGHT_COUNT " + std::to_string(lightCountOf(features)));
  const auto when = [&](bool on, const char* define) {
    if (on) r.defines.emplace_back(define);
  };
  switch (stage) {
    case ShaderStage::kVertex:
      // Deformation, displacement and placement run in the vertex stage of the geometry-stage methods only:
      // the others draw the surface the CPU displaced and placed. The shadow coordinate is made
      // where the tangent-space outputs are (here for attribute methods, else the geometry stage).
      r.entry = attribute ? "attrib_tangent.vert" : "passthrough.vert";
      when(geometry && (features & kFeatureDisplace), "GSB_DISPLACE");
      when(geometry && (features & kFeaturePlacement), "GSB_PLACE");
      when(geometry && (features & kFeatureDeform), "GSB_DEFORM");
      when(attribute && (features & kFeatureShadow), "GSB_SHADOW");
      break;
    case ShaderStage::kGeometry:
      r.entry = "tangent_setup.geom";
      r.defines.emplace_back(frameKernelOf(m.convention)->define);
      when(features & kFeatureDisplace, "GSB_DISPLACE");
      when(features & kFeatureShadow, "GSB_SHADOW");
      when(naive, "GSB_NAIVE");
      break;
    case ShaderStage::kFragment:
      r.entry = "shade.frag";
      when(features & kFeatureNormalMap, "GSB_NORMAL_MAP");
      when(features & kFeatureBaseTexture, "GSB_BASE_TEXTURE");
      when(features & kFeatureSpecular, "GSB_SPECULAR");
      when(features & kFeatureCubeNormalize, "GSB_CUBE_NORMALIZE");
      when(features & kFeatureShadow, "GSB_SHADOW");
      when(m.stage == SetupStage::kFragment, "GSB_DERIVATIVE_FRAME");  // the frame is built in this stage
      when(naive, "GSB_NAIVE");
      break;
  }
  return r;
}

Result<StageRecipe> setupStageRecipe(Path p, ShaderStage stage, std::uint32_t features, Formulation formulation) {
  if (std::size_t(p) >= kMethods.size())
    return makeError(ErrorCode::kUsage, "shader kit: method id " + std::to_string(int(p)) + " is not in the registry");
  const Method& m = method(p);
  const std::string what = "shader kit: method '" + std::string(m.name) + "'";
  constexpr std::uint32_t kKnown = kFeatureNormalMap | kFeatureBaseTexture | kFeatureSpecular | kFeatureCubeNormalize | kFeatureDisplace |
                                   kFeatureShadow | kFeaturePlacement | kFeatureDeform | (7u << kLightCountShift);
  if (features & ~kKnown) return makeError(ErrorCode::kUsage, what + ": unknown feature bits " + std::to_string(features & ~kKnown));
  if (const int n = lightCountOf(features); n < 1 || n > kMaxLights)
    return makeError(ErrorCode::kUsage, what + ": light count " + std::to_string(n) + " is outside 1.." + std::to_string(kMaxLights));
  if (m.stage == SetupStage::kCompute)
    return makeError(ErrorCode::kUsage, what + " builds its frames in tangent_setup.comp, which is bound to gsbump's renderer buffers");
  if (stage == ShaderStage::kGeometry && !(m.stage == SetupStage::kGeometry && frameKernelOf(m.convention)))
    return makeError(ErrorCode::kUsage, what + " has no geometry stage");
  return stageRecipe(m, stage, features, formulation == Formulation::kNaive && m.naive);
}

Result<StageSource> setupStageSource(Path p, ShaderStage stage, std::uint32_t features, Formulation formulation) {
  Result<StageRecipe> r = setupStageRecipe(p, stage, features, formulation);
  if (!r.isOk()) return r.status();
  return assembleStage(r->entry, r->defines);
}

}  // namespace gsb
