// gsbump render: shader variants assembled from a scene's feature bits, compiled once
// and cached by their bits.
//
// A variant is (setup, features). Each stage sees only the bits it uses (the vertex
// stage ignores material bits, the fragment stage ignores the setup), so a scene
// without specular compiles no specular code, and the attribute paths link no
// geometry stage at all.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <gsbump/core/frame_kernel.h>
#include <gsbump/core/path.h>
#include <gsbump/core/status.h>
#include "render/gl.h"
#include "scene/scene.h"

namespace gsb {

// Where the frame is built: in the geometry stage (kGeometryFrame: tangent_setup.geom with the
// frame kernel of VariantKey::convention, core/frame_kernel.h) or from attributes.
// kVisibility is the visibility pass of the CPU reference (no shading at all).
// kDerivative builds a per-pixel frame in the fragment stage from dFdx/dFdy.
// kAttributePassthroughGs is a benchmark diagnostic: the attribute path plus a geometry
// stage that only re-emits (passthrough.geom).
// kShadowDepth is the light-0 shadow-map pass (depth only); its features carry only
// kFeatureDisplace, set when the vertex stage displaces (the gs paths' geometry).
// kComputeFrames is the compute method's setup program (tangent_setup.comp, a compute stage
// alone); its features carry only kFeatureDisplace, kFeaturePlacement and kFeatureDeform, and the light count
// for the capture record. The compute method draws with kAttribute, cpu's program.
enum class Setup : std::uint32_t {
  kGeometryFrame = 1,
  kAttribute = 3,
  kVisibility = 4,
  kDerivative = 5,
  kAttributePassthroughGs = 6,
  kShadowDepth = 7,
  kComputeFrames = 9
};

// The setup of a method, from its registry row (core/path.h): attribute stage -> kAttribute;
// geometry stage with a convention that has a frame kernel -> kGeometryFrame; fragment stage with the derivative
// convention -> kDerivative; compute stage with Lengyel's convention -> kAttribute (its frames are
// built by kComputeFrames beforehand and drawn as cpu's). Any other (stage, convention) has no program: reaching it is a
// compile-time error for every row (the static_assert below) and an abort naming it otherwise.
constexpr Setup setupOf(Path p) {
  const Method& m = method(p);
  switch (m.stage) {
    case SetupStage::kAttribute: return Setup::kAttribute;
    case SetupStage::kGeometry:
      if (hasFrameKernel(m.convention)) return Setup::kGeometryFrame;
      break;
    case SetupStage::kFragment:
      if (m.convention == FrameConvention::kDerivative) return Setup::kDerivative;
      break;
    case SetupStage::kCompute:
      if (hasFrameKernel(m.convention)) return Setup::kAttribute;
      break;
  }
  unsupportedCombination("setupOf: no program variant for this method's (stage, convention)");
}
namespace registry_checks {
constexpr bool everyMethodHasASetup() {
  for (const Method& m : kMethods) (void)setupOf(m.id);  // not a constant expression for a row without one
  return true;
}
static_assert(everyMethodHasASetup(), "a registry row's (stage, convention) has no program variant");
}  // namespace registry_checks

// Known bugs that can be injected into the gs (Lengyel) geometry shader, so that tests
// can show each one is caught by the frame check and the image check.
enum class Fault : std::uint32_t {
  kNone = 0,
  kFlipBitangent,        // B = -B
  kNoGramSchmidt,        // T = normalize(dP/ds), not orthogonalised against N
  kSwapTexcoords,        // corners 1 and 2 exchange texcoords in the setup
  kNoNormalize,          // T = dP/ds - N (N.dP/ds), not normalised
  kDisplaceNoHalfTexel,  // displaced scenes: the height map sampled without GL's half-texel offset
  kNormalUnskinned,      // deformed scenes: the vertex stage skins the position but leaves the normal as stored
  kMorphWeightIgnored,   // deformed scenes: the vertex stage ignores morph target 0's weight
};
const char* faultName(Fault f);

// Interface variants of the geometry-stage setups (gs, gs-kilgard, up), as bits of
// VariantKey::gsStage: the same frames and the same pixels through a narrower interface
// (benchmarks/gs_stage_bench.cpp measures them; docs/results.md, "The geometry stage's
// variants"). Every other setup has gsStage 0.
//   kGsPackedOutputs  ShadeIn's uv, viewTs and lightTs packed into the fewest vec4 slots
//                     (lib/packed_shade_in.glsl): GSB_PACKED_OUTPUTS, geometry and fragment stages
//   kGsPackedInputs   SetupIn's position, normal and uv as two vec4 slots: GSB_PACKED_INPUTS,
//                     vertex and geometry stages
//   kGsClipInGs       the geometry stage computes gl_Position from the position; the vertex
//                     stage writes none: GSB_CLIP_IN_GS, vertex and geometry stages
enum GsStageBits : std::uint32_t { kGsPackedOutputs = 1, kGsPackedInputs = 2, kGsClipInGs = 4, kGsStageAll = 7 };
std::string gsStageName(std::uint32_t bits);  // "packed-outputs,packed-inputs", "" for none
const char* setupName(Setup s);               // "geometry-frame", "attribute", ...
// The define that selects a convention's frame kernel (core/frame_kernel.h: GSB_FRAME_LENGYEL, ...;
// tangent_setup.geom, tangent_setup.comp and the debug views' geometry stages); a convention
// without a kernel aborts naming it.
std::string frameKernelDefine(FrameConvention c);

struct VariantKey {
  Setup setup;
  std::uint32_t features;  // kFeature* | lightCountBits(n)
  bool capture = false;    // geometry stage also writes its frames to transform feedback
  Fault fault = Fault::kNone;
  bool naive = false;         // gs, gs-kilgard, cpu: the published text as written instead of the robust formulation
  std::uint32_t gsStage = 0;  // GsStageBits; geometry-stage setups only
  // kGeometryFrame and kComputeFrames: whose frame kernel the setup stage includes (ignored by the others)
  FrameConvention convention = FrameConvention::kLengyel;
  // Bit fields of packed(), low to high; each value is checked to fit its field below.
  static constexpr int kFeatureBits = 16, kSetupBits = 4, kCaptureBits = 1, kFaultBits = 3, kNaiveBits = 1, kGsStageBits = 3,
                       kConventionBits = 3;
  static constexpr int kSetupShift = kFeatureBits, kCaptureShift = kSetupShift + kSetupBits, kFaultShift = kCaptureShift + kCaptureBits,
                       kNaiveShift = kFaultShift + kFaultBits, kGsStageShift = kNaiveShift + kNaiveBits,
                       kConventionShift = kGsStageShift + kGsStageBits;
  std::uint32_t packed() const {
    const bool framed = setup == Setup::kGeometryFrame || setup == Setup::kComputeFrames;
    return features | (std::uint32_t(setup) << kSetupShift) | (std::uint32_t(capture) << kCaptureShift) |
           (std::uint32_t(fault) << kFaultShift) | (std::uint32_t(naive) << kNaiveShift) | (gsStage << kGsStageShift) |
           (framed ? std::uint32_t(convention) << kConventionShift : 0u);
  }
  bool operator<(const VariantKey& o) const { return packed() < o.packed(); }
};
static_assert(VariantKey::kConventionShift + VariantKey::kConventionBits <= 32, "VariantKey::packed: fields exceed 32 bits");
namespace registry_checks {
constexpr bool everyKernelConventionFits() {
  for (const FrameKernel& k : kFrameKernels)
    if (std::uint32_t(k.convention) >= (1u << VariantKey::kConventionBits)) return false;
  return true;
}
static_assert(everyKernelConventionFits(), "VariantKey::packed: a frame kernel's FrameConvention does not fit its field");
}  // namespace registry_checks
static_assert(kGsStageAll < (1u << VariantKey::kGsStageBits), "VariantKey::packed: the geometry-stage bits do not fit their field");
static_assert((kFeatureDeform | lightCountBits(kMaxLights)) < (1u << VariantKey::kFeatureBits) && kFeatureDeform < (1u << kLightCountShift),
              "VariantKey::packed: the feature bits and the light count do not fit their field");
static_assert(std::uint32_t(Setup::kComputeFrames) < (1u << VariantKey::kSetupBits), "VariantKey::packed: a Setup does not fit its field");
static_assert(std::uint32_t(Fault::kMorphWeightIgnored) < (1u << VariantKey::kFaultBits),
              "VariantKey::packed: a Fault does not fit its field");

// "gs + normal-map,base-texture,specular,lights=1"
std::string describeVariant(const VariantKey& key);

// The #defines each stage receives for a variant (per-stage filtered).
std::vector<std::string> vertexDefines(const VariantKey& key);
std::vector<std::string> geometryDefines(const VariantKey& key);
std::vector<std::string> fragmentDefines(const VariantKey& key);
const char* vertexEntry(const VariantKey& key);    // passthrough.vert, attrib_tangent.vert, visibility.vert, shadow_depth.vert
const char* geometryEntry(const VariantKey& key);  // tangent_setup.geom or nullptr
const char* fragmentEntry(const VariantKey& key);  // shade.frag or visibility.frag
// kComputeFrames: the defines of tangent_setup.comp (the vertex layout, the capture record's offsets).
std::vector<std::string> computeDefines(const VariantKey& key);

struct Program {
  GLuint id = 0;
  VariantKey key{};
  bool hasGeometryStage = false;
  GLint uniform(const char* name) const { return glGetUniformLocation(id, name); }
};

class ProgramCache {
 public:
  ProgramCache() = default;
  ~ProgramCache();
  ProgramCache(const ProgramCache&) = delete;
  ProgramCache& operator=(const ProgramCache&) = delete;

  // Compiles and links on first use. A failure names the file(s), the variant's
  // feature list and the driver's log.
  Result<const Program*> get(const VariantKey& key);
  std::size_t size() const { return programs_.size(); }
  bool has(const VariantKey& key) const { return programs_.count(key) != 0; }

 private:
  std::map<VariantKey, Program> programs_;
};

}  // namespace gsb
