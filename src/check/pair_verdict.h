// gsbump check: the one verdict on two images that should shade the same, pixel by pixel.
//
// Every verdict gsbump prints on two images (compare's pairs and pixel checks, the main
// job, the batch over a folder, the demo's live line, study's summary) is judgePair over
// a PixelBudget made by pairBudgetOf, so no two of them can disagree on the same pixels.
//
// A pixel is judged by these rules, in this order (docs/equivalence.md, section 8):
//   - either image not finite there: FAIL (a NaN or Inf colour is never right);
//   - the two colours bit-equal (r, g, b, a): pass, whatever the budget, even none;
//   - its draw is not expected equal (a conditional pair whose condition does not hold
//     for that draw): left out, counted as `excluded`;
//   - no finite budget (a triangle whose UV determinant's sign is unreliable, or no
//     triangle where the budget needs one): not checked, counted as `unbudgeted`;
//   - |a - b| over the budget where the pixel centre lies on its triangle's edge, within
//     the rasteriser's snapping of window coordinates (ReferenceImage::edge): not checked,
//     counted as `edge` (the other pipeline may have covered it with the neighbour);
//   - |a - b| over the budget in any of r, g, b: FAIL.
// The pair is FAIL if any pixel is; else "not checked" if any pixel is; else pass.
// A budget above one level of an 8-bit output (1/255) cannot see a one-level error: such
// covered pixels are counted as `blind` (reported, never a failure by themselves).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <gsbump/core/image.h>
#include "verify/reference_shading.h"

namespace gsb {

enum class Verdict : std::uint8_t { kPass, kFail, kNotChecked };
const char* verdictName(Verdict v);  // "pass", "FAIL", "not checked"

// One level of an 8-bit output: a budget above it is blind to a one-level difference.
constexpr double kBlindBudget = 1.0 / 255.0;

// What two images are judged against.
struct PixelBudget {
  int width = 0, height = 0;
  std::vector<double> budget;      // per pixel and channel; 0 on the background (bit-equal there); inf: none derived
  std::vector<int> draw;           // the draw covering each pixel, -1 on the background
  std::vector<std::uint8_t> edge;  // 1: on a triangle edge, within the rasteriser's snapping (ReferenceImage::edge)
};

// Which per-pixel bound of shadeReference a pair of images is held to:
//   kGpuPair     one side the geometry stage, the other its attribute twin
//                (ReferenceImage::pairTolerance: gs:cpu, up:cpu-up, compute:cpu, ...)
//   kEqualFrames two conventions whose exact frames agree within the triangle's frame
//                budget (a conditional pair whose condition holds:
//                ReferenceImage::equalFramesTolerance)
//   kReference   a GPU image against the double reference (ReferenceImage::tolerance)
enum class BudgetKind : std::uint8_t { kGpuPair, kEqualFrames, kReference };
PixelBudget pairBudgetOf(const ReferenceImage& ref, BudgetKind kind);

struct PairJudgement {
  std::int64_t covered = 0;        // pixels with a triangle
  std::int64_t over = 0;           // pixels over their budget (any of r, g, b)
  std::int64_t nonFinite = 0;      // pixels where either image is not finite
  std::int64_t unbudgeted = 0;     // pixels that differ where no finite budget exists (not checked)
  std::int64_t edge = 0;           // pixels over budget on a triangle edge (not checked: coverage may differ)
  std::int64_t excluded = 0;       // differing pixels of draws not expected equal (left out)
  std::int64_t blind = 0;          // covered pixels whose budget exceeds kBlindBudget
  std::int64_t differing = 0;      // pixels that are not bit-equal
  double maxAbs = 0, meanAbs = 0;  // over covered pixels, the largest of r, g, b, a
  double maxOverBudget = 0;        // max of |a - b| / budget over budgeted pixels
  double largestBudget = 0;        // the largest finite budget of a covered pixel
  int worstX = -1, worstY = -1;    // the pixel of maxOverBudget (row 0 = bottom)
  Verdict verdict() const;
  double blindShare() const { return covered ? double(blind) / double(covered) : 0.0; }
  // "12 px without a finite budget" when not checked, "3 px over" when failed, else "".
  std::string why() const;
};

// `expectedDraw` empty: every draw is expected equal; else one flag per draw index.
// Both images and the budget must be the same size (the caller's precondition).
PairJudgement judgePair(const ImageF& a, const ImageF& b, const PixelBudget& budget, const std::vector<bool>& expectedDraw = {});
// The same rules against a double reference image (kReference).
PairJudgement judgeAgainst(const ImageF& a, const std::vector<glm::dvec4>& reference, const PixelBudget& budget);

}  // namespace gsb
