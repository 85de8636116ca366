// CPU tangent generation on indexed tori of 1e3 to 1e6 triangles, single-threaded.
// Counters: ns_per_tri (time per iteration / triangles) and bytes (input + output).
#include <benchmark/benchmark.h>

#include <cmath>
#include <map>

#include "core/tangent_frame.h"
#include "core/torus.h"

namespace {

// An indexed torus with about `triangles` triangles (tessS = 2 tessT).
const gsb::Mesh& torusMesh(int triangles) {
  static std::map<int, gsb::Mesh> cache;
  auto it = cache.find(triangles);
  if (it != cache.end()) return it->second;
  gsb::TorusParams p;
  p.tessT = std::max(2, int(std::lround(std::sqrt(triangles / 4.0))));
  p.tessS = 2 * p.tessT;
  return cache.emplace(triangles, gsb::makeTorus(p)).first->second;
}

// ns_per_tri prints with an 's' suffix (Google Benchmark's unit for inverted rates); the
// number is nanoseconds per triangle.
void counters(benchmark::State& state, const gsb::Mesh& m, std::size_t outBytes) {
  const double tris = double(m.triangleCount());
  state.SetItemsProcessed(std::int64_t(state.iterations()) * std::int64_t(m.triangleCount()));
  state.counters["triangles"] = tris;
  state.counters["ns_per_tri"] = benchmark::Counter(tris * 1e-9, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  const std::size_t in = m.positions.size() * (sizeof(glm::vec3) * 2 + sizeof(glm::vec2)) + m.indices.size() * sizeof(std::uint32_t);
  state.counters["bytes"] = double(in + outBytes);
}

// Runs `generate(mesh)` per iteration; `extraBytes` is working memory beyond the output.
template <class Generate>
void run(benchmark::State& state, Generate generate, std::size_t extraBytesPerVertex = 0) {
  const gsb::Mesh& m = torusMesh(int(state.range(0)));
  std::size_t out = 0;
  for (auto _ : state) {
    std::vector<glm::vec4> t = generate(m);
    out = t.size() * sizeof(glm::vec4) + m.positions.size() * extraBytesPerVertex;
    benchmark::DoNotOptimize(t.data());
  }
  counters(state, m, out);
}

void BM_CornerTangentsRobust(benchmark::State& state) {
  run(state, [](const gsb::Mesh& m) { return gsb::cornerTangents(m, gsb::Formulation::kRobust); });
}

void BM_CornerTangentsNaive(benchmark::State& state) {
  run(state, [](const gsb::Mesh& m) { return gsb::cornerTangents(m, gsb::Formulation::kNaive); });
}

void BM_SmoothVertexTangents(benchmark::State& state) {
  // tan1 and tan2 accumulators: two dvec3 per vertex.
  run(state, [](const gsb::Mesh& m) { return gsb::smoothVertexTangents(m); }, 2 * sizeof(glm::dvec3));
}

}  // namespace

BENCHMARK(BM_CornerTangentsRobust)->Arg(1024)->Arg(10000)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CornerTangentsNaive)->Arg(1024)->Arg(10000)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SmoothVertexTangents)->Arg(1024)->Arg(10000)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
