// gsbump check: error against run time. Sweeps methods x tessellation x resolution on the
// torus (its analytic frame is the ground truth) and the other scenes, timing every
// method interleaved in one process and measuring its tangent and shaded error.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "render/renderer.h"

namespace gsb {

struct BenchMethod {
  const char* name;
  Path path;
  bool cubeNormalize;  // the lecture's normalization cube map instead of normalize()
  Formulation formulation = Formulation::kRobust;
  bool passthroughGs = false;  // diagnostic: cpu plus a geometry stage that only re-emits
};
const std::vector<BenchMethod>& benchMethods();

struct BenchConfig {
  std::string scene;
  glm::ivec2 tess{0, 0};  // 0: the scene's default
  int width = 0, height = 0;
};
std::vector<BenchConfig> benchSweep(bool quick);

struct BenchRow {
  std::string method, scene, reference;  // reference: "analytic" (torus) or "lengyel-double"
  glm::ivec2 tess{0, 0};
  std::size_t triangles = 0, pixels = 0;
  double setupMs = 0;
  double frameMsMedian = 0, frameMsMin = 0, frameMsMax = 0;
  int runs = 0;
  double tangentErrMeanDeg = NAN, tangentErrMaxDeg = NAN;  // NaN: no per-corner frame (derivative)
  double shadeRmse = 0, shadeMax = 0;
};

struct BenchOptions {
  bool quick = false;
  int runs = 0;  // timed frames per method and configuration (0: 3 quick, 7 full)
  std::function<void(std::size_t done, std::size_t total)> progress;
  const Scene* scene = nullptr;  // --mesh: this scene alone at 512x512 instead of the sweep
};

Result<std::vector<BenchRow>> runBench(Renderer& renderer, const BenchOptions& options);

std::string benchCsv(const std::vector<BenchRow>& rows);
// The table as printed: one fixed-format line per row.
std::string benchTable(const std::vector<BenchRow>& rows);
// Log-log plot of shaded RMSE against median frame time, one curve per method across
// tessellations, for the torus at one resolution.
std::string benchPlotSvg(const std::vector<BenchRow>& rows, int width, int height);

}  // namespace gsb
