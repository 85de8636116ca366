// gsbump check: what it costs to keep frames right while the mesh moves, and what the
// engine's way costs in accuracy (docs/results.md, "A moving mesh").
//
// The mesh: a tube along +Y (radius 0.25, length 2), 2 x around x along triangles, with
// texcoord u along the tube (so the tangent follows the bend, the case a carried tangent
// gets wrong: the blended joints do not follow the stretch of the blend zone), skinned
// to two joints (the upper one hinged at y = 1, the weights blended linearly over
// y in [0.6, 1.4]), brick normal map. Each round poses it at a new bend angle (0 to 120
// degrees, cycling over 12 rounds) and draws one frame through each method, in an order
// rotated by the round, in one process:
//   gs            the prepared pass drawn again: the vertex stage skins (a new pose is a
//                 few joint matrices uploaded), the geometry stage re-derives the frames
//   compute       the same pass: its setup dispatches again for the new pose, then draws
//   cpu           deform on the CPU, re-derive the per-corner frames, upload, draw
//                 (a new pass each round; the scene's textures, which every method shares,
//                 are not counted: setupMs - sharedMs + the frame)
//   mikk-carried  deform on the CPU, carry the bind pose's MikkTSpace tangents (computed
//                 once, outside the timing, as an engine bakes them), upload, draw
//   gs-static     the baseline: the tube at rest drawn by gs as a static mesh (no
//                 deformation in its vertex stage); gs / gs-static is what skinning in
//                 the vertex stage costs
// Frame times get 95% intervals over rounds and the ratios are taken per round
// (check/bench_ratios.h's method). Separately, on the CPU alone, the carried tangents
// against MikkTSpace re-derived on the posed tube, per bend angle (10 to 120 degrees):
// the angle between the two tangents made orthogonal to the posed normal, per corner.
#pragma once

#include <string>
#include <vector>

#include "check/bench.h"

namespace gsb {

struct MotionRow {
  std::string method;
  std::size_t triangles = 0;
  MedianInterval frameMs;
};

struct MotionRatio {
  std::string a, b;
  MedianInterval ratio;  // of t_a[r] / t_b[r]
};

struct MotionErrorRow {
  double bendDeg = 0;
  std::size_t corners = 0, otherSign = 0;
  double medianDeg = 0, p99Deg = 0, maxDeg = 0;
};

struct MotionBenchResult {
  std::size_t triangles = 0, errorTriangles = 0;
  int width = 0, height = 0, rounds = 0;
  std::vector<MotionRow> rows;
  std::vector<MotionRatio> ratios;
  std::vector<MotionErrorRow> errors;
  LoadAverage loadStart, loadEnd;
};

// The bent tube as a scene (kFeatureDeform): `around` x `along` cells, bent by `degrees`.
Scene skinnedTubeScene(int around, int along, double degrees);
// The tube's pose at `degrees` (joint 0 fixed, joint 1 turned about +Z through (0, 1, 0)).
std::shared_ptr<const DrawPose> tubePose(double degrees);

// quick: 16K triangles at 128x128, else 1M at 256x256 (geometry-bound).
Result<MotionBenchResult> runMotionBench(Renderer& renderer, const BenchOptions& options);
std::string motionTable(const MotionBenchResult& r);
std::string motionCsv(const MotionBenchResult& r);       // frame times and ratios
std::string motionErrorCsv(const MotionBenchResult& r);  // carried tangent error by bend angle
// Log-log: the carried tangents' p99 and max error against the bend angle.
std::string motionErrorPlotSvg(const MotionBenchResult& r);

}  // namespace gsb
