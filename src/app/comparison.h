// gsbump app: renders one scene through every path and compares path pairs.
//
// Pairs and what they are expected to show:
//   gs:cpu          equal within the float32 budget (the equivalence gsbump exists for)
//   gs-kilgard:gs   equal where Kilgard's frame is Lengyel's (orthogonal UVs, vertex
//                   normal = face normal), otherwise a convention difference
//   cpu-smooth:cpu  equal where per-vertex accumulation changes nothing
//   analytic:cpu    (torus) the discretisation error of per-triangle frames
// "Expected equal" is decided from the CPU frames (kilgardVersusLengyel and the smooth
// tangents against the corner ones, in double), never from the images.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "core/error_budget.h"
#include "core/image_compare.h"
#include "core/scene.h"
#include "core/tangent_frame.h"
#include "render/renderer.h"

namespace gsb {

struct PairResult {
  Path a, b;
  bool expectEqual = true;
  DiffStats diff;
  bool pass() const { return !expectEqual || (diff.pixelsOverTolerance == 0 && diff.nonFinite == 0); }
};

struct ComparisonReport {
  std::string scene;
  int width = 0, height = 0;
  SceneBudget budget;
  ConventionDifference convention;  // Kilgard vs Lengyel frames, CPU, degrees
  std::map<Path, ImageF> images;
  std::vector<PairResult> pairs;
  bool pass() const;
};

Result<ComparisonReport> runComparison(Renderer& renderer, const Scene& scene, int width, int height);

}  // namespace gsb
