// The compute method against cpu on one torus: setup and frame time, in interleaved rounds.
//
//   gsbump_compute_bench [--tess S,T] [--size N] [--rounds R] [--frames F] [--backend egl|osmesa]
//
// Each round prepares cpu and then compute (in alternating order), reads each pass's
// setup time (Renderer::prepare's setupMs: CPU work and upload, glFinish to glFinish;
// compute's also the dispatches alone, computeMs, glFinish to glFinish), then
// draws F frames of each, interleaved (alternating which is first), and keeps each method's median frame. Printed:
// the median over rounds of every figure and of the per-round ratio compute / cpu, with
// a distribution-free 95% interval for the median (order statistics of the rounds).
// Bad arguments: one line on stderr, exit 2.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "platform/context.h"
#include "render/renderer.h"
#include "scene/scene.h"
#include "torus_bench_args.h"

namespace {

using gsb::Path;

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// The rank interval [x_(k), x_(n+1-k)] that covers the median with probability >= 95%
// (binomial(n, 1/2) tails); the whole range where n is too small for that.
struct Interval {
  double low, high;
};
Interval medianInterval(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const int n = int(v.size());
  int k = 0;  // largest k with P(B < k) <= 0.025, B ~ binomial(n, 1/2)
  double tail = 0, term = std::pow(0.5, n);
  for (int j = 0; j < n; ++j) {
    if (tail + term > 0.025) break;
    tail += term;
    k = j + 1;
    term *= double(n - j) / double(j + 1);
  }
  if (k < 1) return {v.front(), v.back()};
  return {v[std::size_t(k - 1)], v[std::size_t(n - k)]};
}

[[noreturn]] void usage(const std::string& what) { gsb::benchUsage("gsbump_compute_bench", what); }

void print(const char* what, const std::vector<double>& v, const char* unit) {
  const Interval i = medianInterval(v);
  std::printf("%-28s median %9.3f %s  95%% [%9.3f, %9.3f]  (%zu rounds)\n", what, median(v), unit, i.low, i.high, v.size());
}

}  // namespace

int main(int argc, char** argv) {
  const gsb::TorusBenchArgs args = gsb::parseTorusBenchArgs(argc, argv, "gsbump_compute_bench", {}, true);
  const int tessS = args.tessS, tessT = args.tessT, size = args.size, rounds = args.rounds, frames = args.frames;
  const gsb::TorusBench bench = gsb::openTorusBench(args, "gsbump_compute_bench");
  gsb::Renderer* const renderer = bench.renderer.get();
  const gsb::Scene& scene = bench.scene;
  std::printf("%s; torus %dx%d: %zu triangles at %dx%d, %d rounds of %d frames\n", renderer->info().renderer.c_str(), tessS, tessT,
              scene.meshes[0].triangleCount(), size, size, rounds, frames);
  std::vector<double> cpuSetup, computeSetup, computeDispatch, cpuFrame, computeFrame, frameRatio;
  for (int r = 0; r < rounds; ++r) {
    std::unique_ptr<gsb::PreparedPass> cpu, compute;
    for (int k = 0; k < 2; ++k) {  // alternate which is prepared first
      const bool cpuNow = (k == 0) == (r % 2 == 0);
      auto p = renderer->prepare(scene, cpuNow ? Path::kCpu : Path::kCompute, size, size);
      if (!p.isOk()) usage(p.status().message);
      (cpuNow ? cpu : compute) = std::move(p.value());
    }
    cpuSetup.push_back(cpu->setupMs), computeSetup.push_back(compute->setupMs), computeDispatch.push_back(compute->computeMs);
    cpu->timedDraw(), compute->timedDraw();  // warm-up
    std::vector<double> a, b;
    for (int f = 0; f < frames; ++f) {  // alternate which is drawn first
      if (f % 2) b.push_back(compute->timedDraw()), a.push_back(cpu->timedDraw());
      else a.push_back(cpu->timedDraw()), b.push_back(compute->timedDraw());
    }
    cpuFrame.push_back(median(a)), computeFrame.push_back(median(b)), frameRatio.push_back(median(b) / median(a));
  }
  print("cpu setup (prepare)", cpuSetup, "ms");
  print("compute setup (prepare)", computeSetup, "ms");
  print("compute dispatch (finish)", computeDispatch, "ms");
  print("cpu frame", cpuFrame, "ms");
  print("compute frame", computeFrame, "ms");
  print("compute / cpu frame", frameRatio, "x");
  return 0;
}
