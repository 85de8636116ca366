// gsbump check: renders one scene through every path and compares path pairs.
//
// Pairs and what they are expected to show come from the method registry (core/path.h,
// Method::pairs), in its row order:
//   gs:cpu          equal within the float32 budget (the equivalence gsbump exists for)
//   gs-kilgard:gs   equal where Kilgard's frame is Lengyel's (orthogonal UVs, vertex
//                   normal = face normal), otherwise a convention difference
//   cpu-smooth:cpu  equal where per-vertex accumulation changes nothing
//   analytic:cpu    (torus) the discretisation error of per-triangle frames
//   derivative:gs   a per-pixel frame against per-corner ones
//   up:cpu-up       equal within the same derived budget as gs:cpu, for the up frame
//   up:gs           a convention difference by design (T follows +Y, not dP/ds)
//   gs:mikktspace, gs-kilgard:mikktspace, cpu:mikktspace, cpu-smooth:mikktspace
//                   reported (kReported), never a failure: how far the run-time frame is from
//                   the one a MikkTSpace-baked normal map was made against, per corner
//                   (CornerAgreement, check/comparison_reference.h) and in the image, as the
//                   largest difference over the per-pixel pair budget of the method's
//                   convention (pixels:gs:cpu's budget; the whole-image tolerance where the
//                   budget checks are off): below 1, the run-time frame shades like the baked
//                   convention within what float32 arithmetic alone allows
// "Expected equal" is decided from the CPU frames (kilgardVersusLengyel and the smooth
// tangents against the corner ones, in double), never from the images.
//
// Three comparisons make the equivalence check (docs/equivalence.md):
//   frames     what the geometry shader emitted per corner (transform feedback) against
//              the C++ twins in double, per triangle budget
//   gs vs cpu  the two GPU images, per pixel budget of the covering triangle
//   gs vs ref  the gs image against the CPU reference shading (visibility buffer +
//              double precision shading), per pixel budget
// each for every method whose frames can be captured (gs, gs-kilgard, up) against its own
// convention; the pixel pair check is "pixels:gs:cpu", "pixels:up:cpu-up". Displaced scenes
// add "positions:gs", the GPU-displaced corners against displaceMesh() (bit-equal), and
// compute every CPU reference on surfaceScene(); scenes with shadows skip the two
// reference checks (the reference shades without the shadow map) and say so.
#pragma once

#include <cmath>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <gsbump/core/tangent_frame.h>
#include "check/comparison_reference.h"
#include "check/pair_verdict.h"
#include "render/renderer.h"
#include "scene/scene.h"
#include "verify/error_budget.h"
#include "verify/frame_check.h"
#include "verify/image_compare.h"
#include "verify/reference_shading.h"

namespace gsb {

struct PairResult {
  Path a, b;
  // Expected equal on at least one draw: always for kEqual; for kEqualUnderCondition where
  // the condition holds on some bump-mapped draw (or the scene has none).
  bool expectEqual = true;
  DiffStats diff;               // whole-image statistics per channel (the tolerance column: judged.largestBudget)
  PairJudgement judged;         // the verdict's pixels (check/pair_verdict.h), on the draws expected equal
  const char* budgetName = "";  // "pixel pair", "equal frames" (per-pixel budgets), or "image" without a visibility buffer
  std::string_view condition;   // the registry row's: where equal, or why they differ by design
  // A conditional pair: the bump-mapped draws it was decided on, and those where it does
  // not hold ("draw 2 'roof' (rows 0.11 apart, triangle 7)"), whose pixels are left out.
  std::size_t conditionDraws = 0;
  std::vector<std::string> conditionFails;
  // kReported pairs (b the reference): never a failure.
  bool reported = false;
  CornerAgreement corners;            // a's corner frames against b's
  double budgetFraction = 0;          // max over pixels and channels of |a - b| / the pixel's pair budget (inf: none finite)
  std::int64_t pixelsOverBudget = 0;  // pixels where that exceeds 1
  Verdict verdict() const { return expectEqual && !reported ? judged.verdict() : Verdict::kPass; }
  bool pass() const { return verdict() != Verdict::kFail; }
};

// One of the budgeted checks.
struct BudgetCheck {
  std::string name;  // "frames:gs", "pixels:gs:cpu", "pixels:gs:reference", ...
  bool isFrames = false;
  bool isPositions = false;  // "positions:gs": displaced corners, in `pixels` (covered = corners, over = not bit-equal)
  FrameCheckReport frames;
  PairJudgement pixels;
  Verdict verdict() const {
    if (isFrames) return !frames.pass() ? Verdict::kFail : frames.unbudgeted ? Verdict::kNotChecked : Verdict::kPass;
    return pixels.verdict();
  }
  bool pass() const { return verdict() != Verdict::kFail; }
  double maxErrorOverBudget() const { return isFrames ? frames.maxErrorOverBudget : pixels.maxOverBudget; }
  // Why it is not checked: "12 corners without a finite budget", "3 px without a finite budget".
  std::string notCheckedWhy() const;
};

struct ComparisonOptions {
  Fault fault = Fault::kNone;                      // injected into the gs path (tests of the checks)
  Formulation formulation = Formulation::kRobust;  // of the gs and cpu paths
  bool budgetChecks = true;                        // frame capture, visibility buffer and reference shading
};

struct ComparisonReport {
  std::string scene;
  int width = 0, height = 0;
  SceneBudget budget;
  ConventionDifference convention;  // Kilgard vs Lengyel frames, CPU, degrees
  std::map<Path, ImageF> images;
  std::vector<PairResult> pairs;
  std::vector<BudgetCheck> checks;
  // For the heat maps: reference images and per-pixel budgets of the pixel checks.
  std::map<std::string, std::vector<glm::dvec4>> checkReference;
  std::map<std::string, std::vector<double>> checkBudget;
  std::map<std::string, Path> checkImage;
  std::vector<std::string> skippedChecks;  // named, with the reason
  bool pass() const;                       // no pair and no check FAIL
  // The pairs and checks that are "not checked" (no finite budget where the images
  // differ), each as "NAME: why"; never a failure, always named on the verdict line.
  std::vector<std::string> notChecked() const;
};

Result<ComparisonReport> runComparison(Renderer& renderer, const Scene& scene, int width, int height,
                                       const ComparisonOptions& options = {});

// The per-pixel pair budget of `path` (a captured method: gs, gs-kilgard, up, compute)
// against its attribute twin on `scene` at width x height, computed as runComparison
// computes it (the visibility buffer and the reference shading of surfaceScene): what the
// demo's live line and study judge gs against cpu with, so they agree with compare.
Result<PixelBudget> pairBudgetFor(Renderer& renderer, const Scene& scene, Path path, int width, int height,
                                  Formulation formulation = Formulation::kRobust);

const BudgetCheck* findCheck(const ComparisonReport& r, const std::string& name);

}  // namespace gsb
