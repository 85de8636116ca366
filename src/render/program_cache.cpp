#include "render/program_cache.h"

#include <gsbump/core/shared_defs.h>
#include "core/stage_recipe.h"
#include "render/gl_program.h"
#include "render/vertex_layout.h"

namespace gsb {

const char* setupName(Setup s) {
  switch (s) {
    case Setup::kGeometryFrame: return "geometry-frame";
    case Setup::kAttribute: return "attribute";
    case Setup::kDerivative: return "derivative";
    case Setup::kAttributePassthroughGs: return "attribute+passthrough-gs";
    case Setup::kShadowDepth: return "shadow-depth";
    case Setup::kVisibility: return "visibility";
    case Setup::kComputeFrames: return "compute-frames";
  }
  unsupportedCombination("setupName: a Setup value outside the enum");
}

const char* faultName(Fault f) {
  switch (f) {
    case Fault::kNone: return "none";
    case Fault::kFlipBitangent: return "flip-bitangent";
    case Fault::kNoGramSchmidt: return "no-gram-schmidt";
    case Fault::kSwapTexcoords: return "swap-texcoords";
    case Fault::kNoNormalize: return "no-normalize";
    case Fault::kDisplaceNoHalfTexel: return "displace-no-half-texel";
    case Fault::kNormalUnskinned: return "normal-unskinned";
    case Fault::kMorphWeightIgnored: return "morph-weight-ignored";
  }
  return "?";
}

std::string gsStageName(std::uint32_t bits) {
  std::string s;
  for (const auto& [bit, name] :
       {std::pair{kGsPackedOutputs, "packed-outputs"}, {kGsPackedInputs, "packed-inputs"}, {kGsClipInGs, "clip-in-gs"}})
    if (bits & bit) s += (s.empty() ? "" : ",") + std::string(name);
  return s;
}

namespace {
// The name a variant is known by: a frame-building setup by the method whose stage it is ("gs",
// "gs-kilgard", "up"), every other by its setup's name.
std::string variantName(const VariantKey& key) {
  if (key.setup == Setup::kGeometryFrame)
    for (const Method& m : kMethods)
      if (m.stage == SetupStage::kGeometry && m.convention == key.convention) return std::string(m.name);
  return setupName(key.setup);
}
}  // namespace

std::string describeVariant(const VariantKey& key) {
  std::string s = variantName(key);
  std::string f;
  const auto add = [&](const std::string& n) {
    if (!f.empty()) f += ',';
    f += n;
  };
  if (key.features & kFeatureNormalMap) add("normal-map");
  if (key.features & kFeatureBaseTexture) add("base-texture");
  if (key.features & kFeatureSpecular) add("specular");
  if (key.features & kFeatureCubeNormalize) add("cube-normalize");
  if (key.features & kFeatureDisplace) add("displace");
  if (key.features & kFeatureShadow) add("shadow");
  if (key.features & kFeaturePlacement) add("placement");
  if (key.features & kFeatureDeform) add("deform");
  add("lights=" + std::to_string(lightCountOf(key.features)));
  if (key.capture) add("capture");
  if (key.naive) add("naive");
  if (key.gsStage) add(gsStageName(key.gsStage));
  if (key.fault != Fault::kNone) add(std::string("fault=") + faultName(key.fault));
  return s + " + " + f;
}

namespace {
std::string lightDefine(const VariantKey& key) { return "GSB_LIGHT_COUNT " + std::to_string(lightCountOf(key.features)); }

bool isGsSetup(Setup s) { return s == Setup::kGeometryFrame; }

}  // namespace

std::string frameKernelDefine(FrameConvention c) {
  if (const FrameKernel* k = frameKernelOf(c)) return std::string(k->define);
  unsupportedCombination("frameKernelDefine: this convention has no frame kernel (core/frame_kernel.h)");
}

namespace {

// The registry method whose program a setup is (the kit's recipe, core/shader_kit.h), or none for
// the renderer's own passes (visibility, shadow depth, compute frames).
const Method* methodOf(const VariantKey& key) {
  switch (key.setup) {
    case Setup::kGeometryFrame:
      for (const Method& m : kMethods)
        if (m.stage == SetupStage::kGeometry && m.convention == key.convention) return &m;
      break;
    case Setup::kAttribute:
    case Setup::kAttributePassthroughGs: return &method(Path::kCpu);  // every attribute method draws this program
    case Setup::kDerivative: return &method(Path::kDerivative);
    case Setup::kVisibility:
    case Setup::kShadowDepth:
    case Setup::kComputeFrames: break;
  }
  return nullptr;
}

StageRecipe recipeOf(const VariantKey& key, ShaderStage stage) { return stageRecipe(*methodOf(key), stage, key.features, key.naive); }

std::vector<std::string> gsStageDefines(std::uint32_t bits, std::uint32_t which) {
  std::vector<std::string> d;
  if (bits & which & kGsPackedOutputs) d.push_back("GSB_PACKED_OUTPUTS");
  if (bits & which & kGsPackedInputs) d.push_back("GSB_PACKED_INPUTS");
  if (bits & which & kGsClipInGs) d.push_back("GSB_CLIP_IN_GS");
  return d;
}

void append(std::vector<std::string>& to, const std::vector<std::string>& more) { to.insert(to.end(), more.begin(), more.end()); }

}  // namespace

// A method's stages are the kit's recipe (core/shader_kit.h: scene-reachable defines); the
// renderer adds only test-only ones (capture, faults, interface variants). The shadow pass
// deforms, displaces and places like the gs vertex stage.
std::vector<std::string> vertexDefines(const VariantKey& key) {
  std::vector<std::string> d{lightDefine(key)};
  if (methodOf(key)) d = recipeOf(key, ShaderStage::kVertex).defines;
  if (key.setup == Setup::kShadowDepth && (key.features & kFeatureDisplace)) d.push_back("GSB_DISPLACE");
  if (key.setup == Setup::kShadowDepth && (key.features & kFeaturePlacement)) d.push_back("GSB_PLACE");
  if (key.setup == Setup::kShadowDepth && (key.features & kFeatureDeform)) d.push_back("GSB_DEFORM");
  if (key.fault == Fault::kDisplaceNoHalfTexel) d.push_back("GSB_FAULT_DISPLACE_NO_HALF_TEXEL");
  if (key.fault == Fault::kNormalUnskinned) d.push_back("GSB_FAULT_NORMAL_UNSKINNED");
  if (key.fault == Fault::kMorphWeightIgnored) d.push_back("GSB_FAULT_MORPH_WEIGHT_IGNORED");
  append(d, gsStageDefines(key.gsStage, kGsPackedInputs | kGsClipInGs));
  return d;
}

std::vector<std::string> geometryDefines(const VariantKey& key) {
  std::vector<std::string> d = recipeOf(key, ShaderStage::kGeometry).defines;
  if (key.capture) d.push_back("GSB_CAPTURE");
  append(d, gsStageDefines(key.gsStage, kGsStageAll));
  switch (key.fault) {
    case Fault::kNone: break;
    case Fault::kFlipBitangent: d.push_back("GSB_FAULT_FLIP_BITANGENT"); break;
    case Fault::kNoGramSchmidt: d.push_back("GSB_FAULT_NO_GRAM_SCHMIDT"); break;
    case Fault::kSwapTexcoords: d.push_back("GSB_FAULT_SWAP_TEXCOORDS"); break;
    case Fault::kNoNormalize: d.push_back("GSB_FAULT_NO_NORMALIZE"); break;
    case Fault::kDisplaceNoHalfTexel:
    case Fault::kNormalUnskinned:
    case Fault::kMorphWeightIgnored: break;  // vertex-stage faults
  }
  return d;
}

std::vector<std::string> fragmentDefines(const VariantKey& key) {
  std::vector<std::string> d{lightDefine(key)};
  if (methodOf(key)) d = recipeOf(key, ShaderStage::kFragment).defines;
  append(d, gsStageDefines(key.gsStage, kGsPackedOutputs));
  return d;
}

std::vector<std::string> computeDefines(const VariantKey& key) {
  const auto def = [](const char* name, std::size_t v) { return std::string(name) + " " + std::to_string(v); };
  std::vector<std::string> d{lightDefine(key),
                             def("GSB_VERTEX_FLOATS", kVertexFloats),
                             def("GSB_VERTEX_NORMAL", kVertexNormalAt),
                             def("GSB_VERTEX_TEXCOORD", kVertexTexcoordAt),
                             def("GSB_VERTEX_TANGENT", kVertexTangentAt),
                             frameKernelDefine(key.convention)};
  if (key.features & kFeatureDisplace) d.push_back("GSB_DISPLACE");
  if (key.features & kFeaturePlacement) d.push_back("GSB_PLACE");
  if (key.features & kFeatureDeform) d.push_back("GSB_DEFORM");
  if (key.naive) d.push_back("GSB_NAIVE");
  if (key.capture) {
    const CaptureLayout c = captureLayout(std::size_t(lightCountOf(key.features)));  // shaders/shared.defs' record
    d.push_back("GSB_CAPTURE");
    for (const auto& [name, at] : {std::pair{"GSB_CAPTURE_T", c.t},
                                   {"GSB_CAPTURE_B", c.b},
                                   {"GSB_CAPTURE_N", c.n},
                                   {"GSB_CAPTURE_VIEW_TS", c.viewTs},
                                   {"GSB_CAPTURE_LIGHT_TS", c.lightTs},
                                   {"GSB_CAPTURE_FLAGS", c.flags},
                                   {"GSB_CAPTURE_POSITION", c.position},
                                   {"GSB_CAPTURE_FLOATS", c.floats}})
      d.push_back(def(name, at));
  }
  return d;
}

const char* vertexEntry(const VariantKey& key) {
  switch (key.setup) {
    case Setup::kVisibility: return "visibility.vert";
    case Setup::kShadowDepth: return "shadow_depth.vert";
    case Setup::kAttribute:
    case Setup::kAttributePassthroughGs: return "attrib_tangent.vert";
    default: return "passthrough.vert";  // the kit's recipe for the geometry-stage and derivative methods
  }
}

const char* geometryEntry(const VariantKey& key) {
  if (key.setup == Setup::kAttributePassthroughGs) return "passthrough.geom";
  return isGsSetup(key.setup) ? "tangent_setup.geom" : nullptr;
}

const char* fragmentEntry(const VariantKey& key) {
  if (key.setup == Setup::kShadowDepth) return "shadow_depth.frag";
  return key.setup == Setup::kVisibility ? "visibility.frag" : "shade.frag";
}

Result<const Program*> ProgramCache::get(const VariantKey& key) {
  if (auto it = programs_.find(key); it != programs_.end()) return &it->second;
  if (key.gsStage && (!isGsSetup(key.setup) || (key.gsStage & ~std::uint32_t(kGsStageAll))))
    return makeError(ErrorCode::kUsage,
                     "variant '" + describeVariant(key) + "': geometry-stage interface bits on a setup without that stage");
  std::vector<StageSpec> stages;
  if (key.setup == Setup::kComputeFrames) stages.push_back({GL_COMPUTE_SHADER, "tangent_setup.comp", computeDefines(key)});
  else stages.push_back({GL_VERTEX_SHADER, vertexEntry(key), vertexDefines(key)});
  if (key.setup != Setup::kComputeFrames && geometryEntry(key))
    stages.push_back(
        {GL_GEOMETRY_SHADER, geometryEntry(key), key.setup == Setup::kAttributePassthroughGs ? vertexDefines(key) : geometryDefines(key)});
  if (key.setup != Setup::kComputeFrames) stages.push_back({GL_FRAGMENT_SHADER, fragmentEntry(key), fragmentDefines(key)});
  Result<GLuint> prog = buildProgram(stages, "variant '" + describeVariant(key) + "'");
  if (!prog.isOk()) return prog.status();
  Program p;
  p.id = prog.value();
  p.key = key;
  p.hasGeometryStage = geometryEntry(key) != nullptr;
  return &programs_.emplace(key, p).first->second;
}

ProgramCache::~ProgramCache() {
  for (auto& [k, p] : programs_) glDeleteProgram(p.id);
}

}  // namespace gsb
