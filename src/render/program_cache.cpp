#include "render/program_cache.h"

#include <gsbump/core/shared_defs.h>
#include "render/gl_program.h"
#include "render/vertex_layout.h"

namespace gsb {

const char* setupName(Setup s) {
  switch (s) {
    case Setup::kGsLengyel: return "gs";
    case Setup::kGsKilgard: return "gs-kilgard";
    case Setup::kGsUp: return "up";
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

std::string describeVariant(const VariantKey& key) {
  std::string s = setupName(key.setup);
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
  add("lights=" + std::to_string(lightCountOf(key.features)));
  if (key.capture) add("capture");
  if (key.naive) add("naive");
  if (key.gsStage) add(gsStageName(key.gsStage));
  if (key.fault != Fault::kNone) add(std::string("fault=") + faultName(key.fault));
  return s + " + " + f;
}

namespace {
std::string lightDefine(const VariantKey& key) { return "GSB_LIGHT_COUNT " + std::to_string(lightCountOf(key.features)); }

bool isGsSetup(Setup s) { return s == Setup::kGsLengyel || s == Setup::kGsKilgard || s == Setup::kGsUp; }

}  // namespace

// The define tangent_setup.geom dispatches on; no other setup has that stage.
const char* geometryPathDefine(Setup s) {
  switch (s) {
    case Setup::kGsLengyel: return "GSB_PATH_GS";
    case Setup::kGsKilgard: return "GSB_PATH_GS_KILGARD";
    case Setup::kGsUp: return "GSB_PATH_UP";
    case Setup::kAttribute:
    case Setup::kVisibility:
    case Setup::kDerivative:
    case Setup::kAttributePassthroughGs:
    case Setup::kShadowDepth:
    case Setup::kComputeFrames: break;
  }
  unsupportedCombination(std::string("geometryDefines: setup '") + setupName(s) + "' has no tangent_setup.geom variant");
}
bool isAttributeSetup(Setup s) { return s == Setup::kAttribute || s == Setup::kAttributePassthroughGs; }

// Displacement and placement run in the vertex stage of the gs paths and of their
// shadow pass only: the other paths upload the surface the CPU displaced and placed. The shadow coordinate is made
// wherever the tangent-space outputs are (attribute vertex stage or geometry stage).
std::vector<std::string> vertexDefines(const VariantKey& key) {
  std::vector<std::string> d{lightDefine(key)};
  if ((key.features & kFeatureDisplace) && (isGsSetup(key.setup) || key.setup == Setup::kShadowDepth)) d.push_back("GSB_DISPLACE");
  if ((key.features & kFeaturePlacement) && (isGsSetup(key.setup) || key.setup == Setup::kShadowDepth)) d.push_back("GSB_PLACE");
  if (key.fault == Fault::kDisplaceNoHalfTexel) d.push_back("GSB_FAULT_DISPLACE_NO_HALF_TEXEL");
  if ((key.features & kFeatureShadow) && isAttributeSetup(key.setup)) d.push_back("GSB_SHADOW");
  if (key.gsStage & kGsPackedInputs) d.push_back("GSB_PACKED_INPUTS");
  if (key.gsStage & kGsClipInGs) d.push_back("GSB_CLIP_IN_GS");
  return d;
}

std::vector<std::string> geometryDefines(const VariantKey& key) {
  std::vector<std::string> d{lightDefine(key), geometryPathDefine(key.setup)};
  if (key.features & kFeatureDisplace) d.push_back("GSB_DISPLACE");
  if (key.features & kFeatureShadow) d.push_back("GSB_SHADOW");
  if (key.capture) d.push_back("GSB_CAPTURE");
  if (key.naive) d.push_back("GSB_NAIVE");
  if (key.gsStage & kGsPackedOutputs) d.push_back("GSB_PACKED_OUTPUTS");
  if (key.gsStage & kGsPackedInputs) d.push_back("GSB_PACKED_INPUTS");
  if (key.gsStage & kGsClipInGs) d.push_back("GSB_CLIP_IN_GS");
  switch (key.fault) {
    case Fault::kNone: break;
    case Fault::kFlipBitangent: d.push_back("GSB_FAULT_FLIP_BITANGENT"); break;
    case Fault::kNoGramSchmidt: d.push_back("GSB_FAULT_NO_GRAM_SCHMIDT"); break;
    case Fault::kSwapTexcoords: d.push_back("GSB_FAULT_SWAP_TEXCOORDS"); break;
    case Fault::kNoNormalize: d.push_back("GSB_FAULT_NO_NORMALIZE"); break;
    case Fault::kDisplaceNoHalfTexel: break;  // a vertex-stage fault
  }
  return d;
}

std::vector<std::string> fragmentDefines(const VariantKey& key) {
  std::vector<std::string> d{lightDefine(key)};
  if (key.features & kFeatureNormalMap) d.push_back("GSB_NORMAL_MAP");
  if (key.features & kFeatureBaseTexture) d.push_back("GSB_BASE_TEXTURE");
  if (key.features & kFeatureSpecular) d.push_back("GSB_SPECULAR");
  if (key.features & kFeatureCubeNormalize) d.push_back("GSB_CUBE_NORMALIZE");
  if (key.features & kFeatureShadow) d.push_back("GSB_SHADOW");
  if (key.setup == Setup::kDerivative) d.push_back("GSB_DERIVATIVE_FRAME");  // the frame is built in this stage
  if (key.naive) d.push_back("GSB_NAIVE");
  if (key.gsStage & kGsPackedOutputs) d.push_back("GSB_PACKED_OUTPUTS");
  return d;
}

std::vector<std::string> computeDefines(const VariantKey& key) {
  const auto def = [](const char* name, std::size_t v) { return std::string(name) + " " + std::to_string(v); };
  std::vector<std::string> d{lightDefine(key), def("GSB_VERTEX_FLOATS", kVertexFloats), def("GSB_VERTEX_NORMAL", kVertexNormalAt),
                             def("GSB_VERTEX_TEXCOORD", kVertexTexcoordAt), def("GSB_VERTEX_TANGENT", kVertexTangentAt)};
  if (key.features & kFeatureDisplace) d.push_back("GSB_DISPLACE");
  if (key.features & kFeaturePlacement) d.push_back("GSB_PLACE");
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
    case Setup::kAttribute:
    case Setup::kAttributePassthroughGs: return "attrib_tangent.vert";
    case Setup::kVisibility: return "visibility.vert";
    case Setup::kShadowDepth: return "shadow_depth.vert";
    default: return "passthrough.vert";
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
