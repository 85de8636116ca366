// gsbump core: the method registry. One row per tangent-setup method (a "path"), and
// every property of it in that row: what the CLI lists and accepts, which program
// variant the renderer builds, what it uploads, which frame the debug views and the
// frame check use, which comparison applies and in which commands it is offered.
//
// No method ever substitutes another: a method that cannot run on a scene is an error
// (pathAvailable, scene/scene.h), and a (stage, convention) pair the renderer has no
// variant for is a compile-time error (render/program_cache.h checks every row).
//
// Adding a method means: its row below (and its id in `Path`), its GLSL (shaders/lib and
// the dispatch in the stage's entry file), its C++ twin (src/core) and its tests.
//
// Columns:
//   name         the CLI spelling, unique
//   summary      one line for help texts
//   stage        where the frame is built: attribute (CPU, uploaded per vertex or corner),
//                geometry (per triangle in tangent_setup.geom), fragment (per pixel),
//                compute (per triangle in tangent_setup.comp, once, into a per-corner buffer)
//   convention   which frame: Lengyel (T along dP/ds, Gram-Schmidt against N), Kilgard
//                (gradient rows, a cotangent frame), analytic (the surface's own), derivative
//                (screen-space dFdx/dFdy), up (Gram-Schmidt of a fixed up vector against N,
//                core/up_frame.h)
//   upload       what the renderer uploads: the indexed mesh without tangents, or tangents
//                from one of the CPU generators (attributeTangents, core/method_tangents.h)
//   naive        whether a naive formulation (the published text as written) exists besides
//                the robust one; `--formulation naive` is refused for the others
//   faults       whether the fault-injection variants (render/program_cache.h Fault) apply
//   needs        kNeedsTexcoords, kNeedsNormals, kNeedsAnalyticSurface (scene.torus),
//                kNeedsUndisplaced (not on displaced scenes, notDisplacedWhy says why); checked
//                by pathAvailable (scene/scene.h)
//   capture      whether Renderer::captureFrames reads this method's frames (transform
//                feedback of tangent_setup.geom, or tangent_setup.comp's record; one per corner:
//                t, b, n, viewTs, lightTs[L], flags, position: 3 * (4 + L) + 1 + 3 floats)
//   frameShownAs the method whose geometry-stage frame the debug views draw for it: itself,
//                its GPU twin (cpu -> gs, cpu-up -> up: by design the same frame), or none
//                (the views say so instead of showing another method's frame)
//   pairs        the references it is compared with in `compare` (at most two), and what each
//                pair must show: equal within the float32 pair budget (gs:cpu's derivation,
//                for the pair's own convention), equal only under `condition` (a convention
//                difference elsewhere), or different by design (reported as expected, never
//                a failure), or reported against a reference (kReported: angle statistics
//                per corner and the image difference as a fraction of the pair budget,
//                check/comparison_reference.h; never a failure)
//   available    the commands that offer it: render, compare, bench, tangents (export),
//                study, demo
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace gsb {

// The id of a method: the row index in kMethods.
enum class Path : std::uint8_t {
  kGs,           // geometry shader, Lengyel's convention
  kGsKilgard,    // geometry shader, Kilgard 2007
  kCpu,          // CPU Lengyel per triangle corner (double), uploaded as attributes
  kCpuSmooth,    // CPU Lengyel per vertex, accumulated over shared vertices
  kAnalytic,     // analytic frame as attributes (torus only)
  kDerivative,   // per-pixel cotangent frame from screen-space derivatives (Schüler 2013)
  kUp,           // geometry shader, the lecture's 'tangent = up' rule (core/up_frame.h)
  kCpuUp,        // CPU 'tangent = up' per triangle corner (double), uploaded as attributes
  kMikktspace,   // CPU MikkTSpace per corner (core/mikktspace.h), uploaded as attributes
  kCompute,      // compute shader, gs's frames once into a per-corner buffer, drawn as cpu draws
  kMikkCarried,  // CPU MikkTSpace at the bind shape, carried by the skin and the morph targets (the engine's way)
};

enum class SetupStage : std::uint8_t { kAttribute, kGeometry, kFragment, kCompute };
enum class FrameConvention : std::uint8_t { kLengyel, kKilgard, kAnalytic, kDerivative, kUp };
enum class Upload : std::uint8_t {
  kIndexedNoTangent,     // indexed P, N, uv: the frame is built on the GPU
  kCornerTangents,       // de-indexed, fastCornerTangents (core/fast_tangents.h; naive: cornerTangents)
  kVertexTangents,       // indexed, smoothVertexTangents
  kAnalyticTangents,     // indexed, torusAnalyticTangents
  kCornerUpTangents,     // de-indexed, cornerUpTangents (core/up_frame.h)
  kCornerMikkTangents,   // de-indexed, mikkTangents (core/mikktspace.h)
  kCarriedMikkTangents,  // de-indexed, carriedMikkTangents (core/method_tangents.h): mikkTangents of the bind shape, carried
};
enum class PairExpectation : std::uint8_t { kNone, kEqual, kEqualUnderCondition, kDiffersByDesign, kReported };

// kNeedsUndisplaced: not on displaced scenes (`notDisplacedWhy` says why).
enum MethodNeeds : std::uint8_t { kNeedsTexcoords = 1, kNeedsNormals = 2, kNeedsAnalyticSurface = 4, kNeedsUndisplaced = 8 };
enum Command : std::uint8_t {
  kInRender = 1,
  kInCompare = 2,
  kInBench = 4,
  kInTangents = 8,
  kInStudy = 16,
  kInDemo = 32,
  kInEvery = 63,
};

// The test that decides, draw by draw, where a kEqualUnderCondition pair is expected equal
// (check/frame_conditions.h computes each from the CPU frames).
enum class PairCondition : std::uint8_t {
  kNone,
  kKilgardIsLengyel,  // Kilgard's rows equal Lengyel's frame (orthogonal UVs, vertex normal = face normal)
  kSmoothIsCorner,    // per-vertex accumulated tangents equal the per-corner ones
};

// One comparison of `compare`: this method's image against `with`'s.
struct Pairing {
  Path with = Path::kGs;
  PairExpectation expect = PairExpectation::kNone;
  std::string_view condition = "";            // kEqualUnderCondition: where equal; kDiffersByDesign: why not
  PairCondition when = PairCondition::kNone;  // kEqualUnderCondition: the test of `condition`
};

struct Method {
  Path id;
  std::string_view name;
  std::string_view summary;
  SetupStage stage;
  FrameConvention convention;
  Upload upload;
  bool naive;
  bool faults;
  std::uint8_t needs;
  std::string_view notDisplacedWhy;  // with kNeedsUndisplaced
  bool capture;
  std::optional<Path> frameShownAs;
  std::array<Pairing, 2> pairs;  // compared with, in `compare`; unused slots have expect kNone
  std::uint8_t available;
};

inline constexpr std::uint8_t kTexNorm = kNeedsTexcoords | kNeedsNormals;
// What gs, gs-kilgard, cpu and cpu-smooth are reported against: the MikkTSpace frames.
inline constexpr Pairing kAgainstBaker{Path::kMikktspace, PairExpectation::kReported, "the frames a MikkTSpace-baked normal map expects"};

// The registry. Row i is Path(i) (checked below).
inline constexpr std::array<Method, 11> kMethods = {{
    {.id = Path::kGs,
     .name = "gs",
     .summary = "geometry shader, Lengyel's dP/ds, dP/dt and Gram-Schmidt per corner",
     .stage = SetupStage::kGeometry,
     .convention = FrameConvention::kLengyel,
     .upload = Upload::kIndexedNoTangent,
     .naive = true,
     .faults = true,
     .needs = kTexNorm,
     .notDisplacedWhy = "",
     .capture = true,
     .frameShownAs = Path::kGs,
     .pairs = {{{Path::kCpu, PairExpectation::kEqual}, kAgainstBaker}},
     .available = kInEvery},
    {.id = Path::kGsKilgard,
     .name = "gs-kilgard",
     .summary = "geometry shader, Kilgard 2007: texcoord gradients crossed with N",
     .stage = SetupStage::kGeometry,
     .convention = FrameConvention::kKilgard,
     .upload = Upload::kIndexedNoTangent,
     .naive = true,
     .faults = false,
     .needs = kTexNorm,
     .notDisplacedWhy = "",
     .capture = true,
     .frameShownAs = Path::kGsKilgard,
     .pairs = {{{Path::kGs, PairExpectation::kEqualUnderCondition,
                 "where Kilgard's frame is Lengyel's (orthogonal UVs, vertex normal = face normal)", PairCondition::kKilgardIsLengyel},
                kAgainstBaker}},
     .available = kInEvery},
    {.id = Path::kCpu,
     .name = "cpu",
     .summary = "CPU Lengyel per triangle corner (double), uploaded as attributes",
     .stage = SetupStage::kAttribute,
     .convention = FrameConvention::kLengyel,
     .upload = Upload::kCornerTangents,
     .naive = true,
     .faults = false,
     .needs = kTexNorm,
     .notDisplacedWhy = "",
     .capture = false,
     .frameShownAs = Path::kGs,
     .pairs = {{kAgainstBaker}},
     .available = kInEvery},
    {.id = Path::kCpuSmooth,
     .name = "cpu-smooth",
     .summary = "CPU Lengyel per vertex, summed over the triangles sharing it",
     .stage = SetupStage::kAttribute,
     .convention = FrameConvention::kLengyel,
     .upload = Upload::kVertexTangents,
     .naive = false,
     .faults = false,
     .needs = kTexNorm,
     .notDisplacedWhy = "",
     .capture = false,
     .frameShownAs = std::nullopt,
     .pairs = {{{Path::kCpu, PairExpectation::kEqualUnderCondition, "where per-vertex accumulation changes nothing",
                 PairCondition::kSmoothIsCorner},
                kAgainstBaker}},
     .available = kInRender | kInCompare | kInBench | kInTangents | kInDemo},
    {.id = Path::kAnalytic,
     .name = "analytic",
     .summary = "the surface's analytic frame as attributes (torus only)",
     .stage = SetupStage::kAttribute,
     .convention = FrameConvention::kAnalytic,
     .upload = Upload::kAnalyticTangents,
     .naive = false,
     .faults = false,
     .needs = kTexNorm | kNeedsAnalyticSurface | kNeedsUndisplaced,
     .notDisplacedWhy = "the analytic frame is the undisplaced torus's",
     .capture = false,
     .frameShownAs = std::nullopt,
     .pairs = {{{Path::kCpu, PairExpectation::kDiffersByDesign, "the discretisation error of per-triangle frames"}}},
     .available = kInRender | kInCompare | kInBench | kInDemo},
    {.id = Path::kDerivative,
     .name = "derivative",
     .summary = "per-pixel cotangent frame from dFdx/dFdy (Schüler 2013)",
     .stage = SetupStage::kFragment,
     .convention = FrameConvention::kDerivative,
     .upload = Upload::kIndexedNoTangent,
     .naive = false,
     .faults = false,
     .needs = kTexNorm | kNeedsUndisplaced,
     .notDisplacedWhy = "it needs normals of the displaced surface per vertex",
     .capture = false,
     .frameShownAs = std::nullopt,
     .pairs = {{{Path::kGs, PairExpectation::kDiffersByDesign, "a per-pixel frame against per-corner ones"}}},
     .available = kInRender | kInCompare | kInBench | kInDemo},
    {.id = Path::kUp,
     .name = "up",
     .summary = "geometry shader, the lecture's 'tangent = up' rule (+Y made orthogonal to N)",
     .stage = SetupStage::kGeometry,
     .convention = FrameConvention::kUp,
     .upload = Upload::kIndexedNoTangent,
     .naive = false,
     .faults = false,
     .needs = kTexNorm,
     .notDisplacedWhy = "",
     .capture = true,
     .frameShownAs = Path::kUp,
     .pairs = {{{Path::kCpuUp, PairExpectation::kEqual},
                {Path::kGs, PairExpectation::kDiffersByDesign,
                 "T follows +Y, not dP/ds: the normal map turns about N by the angle between them"}}},
     .available = kInEvery},
    {.id = Path::kCpuUp,
     .name = "cpu-up",
     .summary = "CPU 'tangent = up' per triangle corner (double), uploaded as attributes",
     .stage = SetupStage::kAttribute,
     .convention = FrameConvention::kUp,
     .upload = Upload::kCornerUpTangents,
     .naive = false,
     .faults = false,
     .needs = kTexNorm,
     .notDisplacedWhy = "",
     .capture = false,
     .frameShownAs = Path::kUp,
     .pairs = {},
     .available = kInEvery},
    {.id = Path::kMikktspace,
     .name = "mikktspace",
     .summary = "CPU MikkTSpace per corner (Mikkelsen 2008), the frames baked normal maps use",
     .stage = SetupStage::kAttribute,
     .convention = FrameConvention::kLengyel,
     .upload = Upload::kCornerMikkTangents,
     .naive = false,
     .faults = false,
     .needs = kTexNorm,
     .notDisplacedWhy = "",
     .capture = false,
     .frameShownAs = std::nullopt,
     .pairs = {},  // the reference of gs, gs-kilgard, cpu and cpu-smooth (kReported)
     .available = kInEvery},
    {.id = Path::kCompute,
     .name = "compute",
     .summary = "compute shader, gs's frames built once per corner and drawn as cpu draws (static meshes)",
     .stage = SetupStage::kCompute,
     .convention = FrameConvention::kLengyel,
     .upload = Upload::kIndexedNoTangent,
     .naive = true,
     .faults = false,
     .needs = kTexNorm,
     .notDisplacedWhy = "",
     .capture = true,
     .frameShownAs = Path::kGs,
     .pairs = {{{Path::kGs, PairExpectation::kEqual}, {Path::kCpu, PairExpectation::kEqual}}},
     .available = kInRender | kInCompare | kInBench | kInTangents | kInDemo},
    {.id = Path::kMikkCarried,
     .name = "mikk-carried",
     .summary = "CPU MikkTSpace once at the bind shape, carried by the joints and TANGENT deltas (skinned engines)",
     .stage = SetupStage::kAttribute,
     .convention = FrameConvention::kLengyel,
     .upload = Upload::kCarriedMikkTangents,
     .naive = false,
     .faults = false,
     .needs = kTexNorm,
     .notDisplacedWhy = "",
     .capture = false,
     .frameShownAs = std::nullopt,
     // Differs by design on a moving mesh (the frame is not re-derived): reported, per pose,
     // against MikkTSpace re-derived on the posed mesh; equal to it on a mesh at rest.
     .pairs = {{{Path::kMikktspace, PairExpectation::kReported, "MikkTSpace re-derived on the posed mesh"}}},
     // Not in the static bench (it is mikktspace there); the moving bench times it.
     .available = kInRender | kInCompare | kInDemo},
}};

constexpr const Method& method(Path p) { return kMethods[std::size_t(p)]; }

namespace registry_checks {
constexpr bool rowsInIdOrder() {
  for (std::size_t i = 0; i < kMethods.size(); ++i)
    if (std::size_t(kMethods[i].id) != i) return false;
  return true;
}
constexpr bool namesUnique() {
  for (std::size_t i = 0; i < kMethods.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (kMethods[i].name == kMethods[j].name) return false;
  return true;
}
// No method is compared with itself; a reported pair's method has corner frames (captured
// or uploaded) and its reference is an attribute method (frames from the CPU); a pair equal under a
// condition names the test of it, and no other pair does; an attribute method
// uploads tangents, a GPU one does not; a captured method builds its frame in the
// geometry or compute stage; a frame shown as another method's has that method's convention.
constexpr bool rowsConsistent() {
  for (const Method& m : kMethods) {
    for (const Pairing& p : m.pairs)
      if (p.expect != PairExpectation::kNone && p.with == m.id) return false;
    for (const Pairing& p : m.pairs)
      if ((p.expect == PairExpectation::kEqualUnderCondition) != (p.when != PairCondition::kNone)) return false;
    for (const Pairing& p : m.pairs)
      if (p.expect == PairExpectation::kReported &&
          ((!m.capture && m.stage != SetupStage::kAttribute) || method(p.with).stage != SetupStage::kAttribute))
        return false;
    if ((m.stage == SetupStage::kAttribute) == (m.upload == Upload::kIndexedNoTangent)) return false;
    if (m.capture && m.stage != SetupStage::kGeometry && m.stage != SetupStage::kCompute) return false;
    if (m.frameShownAs && method(*m.frameShownAs).convention != m.convention) return false;
    if (m.frameShownAs && method(*m.frameShownAs).stage != SetupStage::kGeometry) return false;
  }
  return true;
}
static_assert(rowsInIdOrder(), "kMethods: row i must be Path(i)");
static_assert(namesUnique(), "kMethods: two methods share a name");
static_assert(rowsConsistent(), "kMethods: a row contradicts itself (see rowsConsistent)");
}  // namespace registry_checks

std::string_view pathName(Path p);
std::optional<Path> parsePath(std::string_view name);
std::span<const Path> allPaths();
// "gs, gs-kilgard, cpu, ..." : the methods available in `command`, in registry order.
std::string methodList(Command command);
// One line per method available in `command`: "  name  summary".
std::string methodHelp(Command command);
// The method named `name` if it is available in `command`, else one error message naming
// it and the methods that are: "OPTION: unknown NOUN 'x' (known: ...)", NOUN being what the
// command calls a method ("path" for --path, "method" for --method).
struct MethodLookup {
  std::optional<Path> path;
  std::string error;
};
MethodLookup findMethod(std::string_view name, Command command, std::string_view option, std::string_view noun = "path");

// A combination the registry's rows never produce (a convention with no frame of that
// kind): prints "gsbump: internal error: WHAT" to stderr and aborts. Not constexpr, so a
// constexpr function that reaches it for some row fails to compile when checked.
[[noreturn]] void unsupportedCombination(std::string_view what);

// True for the methods whose frame is built in a geometry shader.
constexpr bool usesGeometryStage(Path p) { return method(p).stage == SetupStage::kGeometry; }
// True for the methods that upload a tangent attribute computed on the CPU.
constexpr bool usesTangentAttribute(Path p) { return method(p).stage == SetupStage::kAttribute; }

}  // namespace gsb
