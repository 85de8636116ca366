// gsbump check: error against run time. Sweeps methods x tessellation x resolution on the
// torus (its analytic frame is the ground truth) and the other scenes, timing every
// method interleaved in one process and measuring its tangent and shaded error.
//
// Timing: per configuration every method is prepared, drawn once to warm up, then timed in
// rounds; round r draws every method once, starting at method r mod m (a rotation: over
// every m rounds each method takes each position in the order once). Frame times and the
// ratios of check/bench_ratios.h get a 95% interval over rounds. Where a ratio's interval
// is wider than ±maxHalfWidth, rounds are added one at a time while the configuration's
// extra time stays within budgetS; the BenchResult's notes say where that happened and
// which intervals stayed wide.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "check/bench_ratios.h"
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
  std::string headline;  // "geometry-bound", "fragment-bound", or "" (not a headline case)
};
// The sweep, headline cases included: full, 1M triangles at 256x256 (geometry-bound) and
// 64K at 1024x1024 (fragment-bound); quick, 16K at 64x64 and 1K at 256x256.
std::vector<BenchConfig> benchSweep(bool quick);
std::vector<BenchConfig> headlineCases(bool quick);
std::string caseName(const BenchConfig& c);  // "torus/1024x512/256x256"

struct BenchRow {
  std::string method, scene, reference;  // reference: "analytic" (torus) or "lengyel-double"
  glm::ivec2 tess{0, 0};
  std::size_t triangles = 0, pixels = 0;
  double setupMs = 0;        // PreparedPass::setupMs
  double sharedSetupMs = 0;  // the part of it every method does alike (PreparedPass::sharedMs); the method's own is the rest
  double frameMsMedian = 0, frameMsMin = 0, frameMsMax = 0;
  double frameMsCiLow = NAN, frameMsCiHigh = NAN;          // 95% interval of the median (NaN: under 6 rounds)
  int runs = 0;                                            // rounds timed
  double load1 = NAN;                                      // 1-minute load average when the configuration began
  double tangentErrMeanDeg = NAN, tangentErrMaxDeg = NAN;  // NaN: no per-corner frame (derivative)
  double shadeRmse = 0, shadeMax = 0;
};

struct BenchOptions {
  bool quick = false;
  int runs = 0;                // rounds before any are added (0: 7); also the displacement bench's frames (0: 3 quick, 7 full)
  bool headlineOnly = false;   // only headlineCases(quick)
  double budgetS = -1;         // extra seconds of rounds per configuration (< 0: 60, 3 with quick)
  double maxHalfWidth = 0.10;  // an interval wider than ±10% of its median adds rounds
  std::function<void(std::size_t done, std::size_t total)> progress;
  const Scene* scene = nullptr;  // --mesh: this scene alone at 512x512 instead of the sweep
};

struct BenchResult {
  std::vector<BenchRow> rows;
  std::vector<RatioRow> ratios;
  std::vector<std::string> notes;  // rounds added, intervals that stayed wide
  LoadAverage loadStart, loadEnd;  // of the whole run
};
Result<BenchResult> runBench(Renderer& renderer, const BenchOptions& options);

std::string benchCsv(const std::vector<BenchRow>& rows);
// The table as printed: one fixed-format line per row.
std::string benchTable(const std::vector<BenchRow>& rows);
// Log-log plot of shaded RMSE against median frame time, one curve per method across
// tessellations, for the torus at one resolution.
std::string benchPlotSvg(const std::vector<BenchRow>& rows, int width, int height);

}  // namespace gsb
