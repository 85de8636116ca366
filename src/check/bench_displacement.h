// gsbump check: displacement mapping against bump mapping, measured (docs/results.md).
//
// The brick wall displaced by its height map (amount 1/64, per-face normals, no normal
// map) at increasing tessellation, against the same wall bump mapped with the normal
// map of the same height map at the matching strength (matchingBumpStrength: 4 texels,
// the scene's default). Per tessellation and path (gs: GPU displacement; cpu: CPU
// displacement, per-corner Lengyel), timed interleaved with the bump-mapped frame in
// one process:
//   - the per-pixel difference to the bump-mapped image over interior pixels (covered
//     by both surfaces and at least kEdgeMargin pixels from the background: away from
//     silhouettes), RMSE and max over r, g, b;
//   - the fraction of covered pixels that the light-0 shadow map darkens by more than
//     0.01 (self-shadowing: zero for the flat bump-mapped wall by construction);
//   - "displaced-gs-head-on": the same difference with both walls seen head-on through
//     a nearly orthographic camera (eye 300 units away), where displacement moves no
//     pixel: what remains is the normals (face normals of the displaced mesh against
//     the 8-bit normal map of central differences), without parallax.
#pragma once

#include <string>
#include <vector>

#include "check/bench.h"

namespace gsb {

constexpr float kBenchDisplaceAmount = 1.0f / 64.0f;
constexpr int kEdgeMargin = 3;

struct DisplacementRow {
  std::string method;  // "bump-gs" (the reference), "displaced-gs", "displaced-cpu", "displaced-gs-head-on"
  int tess = 0;        // cells per side (1 for the bump-mapped wall)
  std::size_t triangles = 0, pixels = 0, comparedPixels = 0;
  double setupMs = 0, frameMsMedian = 0, shadowFrameMsMedian = 0;
  double diffRmse = 0, diffMax = 0;  // against bump-gs
  double shadowedFraction = 0;       // of covered pixels, with --shadows
  int runs = 0;
};

Result<std::vector<DisplacementRow>> runDisplacementBench(Renderer& renderer, const BenchOptions& options);
std::string displacementCsv(const std::vector<DisplacementRow>& rows);
std::string displacementTable(const std::vector<DisplacementRow>& rows);
// Log-log: difference to bump mapping against frame time, one curve per path.
std::string displacementPlotSvg(const std::vector<DisplacementRow>& rows);

}  // namespace gsb
