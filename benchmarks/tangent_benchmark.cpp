// CPU tangent generation on indexed tori of 1e3 to 1e6 triangles, single-threaded (the
// *Threads rows aside).
// Counters: ns_per_tri (time per iteration / triangles), bytes (input + output +
// working memory), staging (working memory beyond input and output) and rss_delta (the
// process's peak resident set while the benchmark ran, minus its resident set before:
// the peak is reset through /proc/self/clear_refs; 0 where that is not available).
//
// The fast generators (core/fast_tangents.h) run twice: writing into output (and
// workspace) buffers allocated once, which is the generator's own cost, and returning a
// freshly allocated std::vector per call ("Alloc"), which is how the reference
// generators above are called (so that part of their time is the allocation, zeroing
// and first-touch page faults of the output).
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <memory>

#include <gsbump/core/fast_tangents.h>
#include <gsbump/core/mesh_view.h>
#include <gsbump/core/mikktspace.h>
#include <gsbump/core/tangent_frame.h>
#include <gsbump/core/torus.h>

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
// Resident-set figures of this process in bytes from /proc/self/status ("VmRSS:",
// "VmHWM:"), or -1.
long long procStatusBytes(const char* key) {
  std::FILE* f = std::fopen("/proc/self/status", "r");
  if (!f) return -1;
  char line[256];
  long long kb = -1;
  const std::size_t n = std::strlen(key);
  while (std::fgets(line, sizeof line, f))
    if (std::strncmp(line, key, n) == 0) kb = std::atoll(line + n);
  std::fclose(f);
  return kb < 0 ? -1 : kb * 1024;
}

// Resets the peak resident set (Linux: writing 5 to clear_refs) and returns the
// current one, or -1 where either is unavailable.
long long resetPeakRss() {
  std::FILE* f = std::fopen("/proc/self/clear_refs", "w");
  if (!f) return -1;
  const bool ok = std::fputs("5", f) >= 0;
  if (std::fclose(f) != 0 || !ok) return -1;
  return procStatusBytes("VmRSS:");
}

void memoryCounters(benchmark::State& state, long long rssBefore, std::size_t stagingBytes) {
  const long long peak = procStatusBytes("VmHWM:");
  state.counters["rss_delta"] = rssBefore < 0 || peak < 0 ? 0.0 : double(peak - rssBefore);
  state.counters["staging"] = double(stagingBytes);
}

void counters(benchmark::State& state, const gsb::Mesh& m, std::size_t outBytes) {
  const double tris = double(m.triangleCount());
  state.SetItemsProcessed(std::int64_t(state.iterations()) * std::int64_t(m.triangleCount()));
  state.counters["triangles"] = tris;
  state.counters["ns_per_tri"] = benchmark::Counter(tris * 1e-9,
                                                    benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  const std::size_t in = m.positions.size() * (sizeof(glm::vec3) * 2 + sizeof(glm::vec2)) + m.indices.size() * sizeof(std::uint32_t);
  state.counters["bytes"] = double(in + outBytes);
}

// Runs `generate(mesh)` per iteration; `extraBytes` is working memory beyond the output.
template <class Generate>
void run(benchmark::State& state, Generate generate, std::size_t extraBytesPerVertex = 0, std::size_t fixedExtraBytes = 0) {
  const gsb::Mesh& m = torusMesh(int(state.range(0)));
  std::size_t out = 0;
  const long long rss = resetPeakRss();
  for (auto _ : state) {
    std::vector<glm::vec4> t = generate(m);
    out = t.size() * sizeof(glm::vec4) + m.positions.size() * extraBytesPerVertex + fixedExtraBytes;
    benchmark::DoNotOptimize(t.data());
  }
  counters(state, m, out);
  memoryCounters(state, rss, m.positions.size() * extraBytesPerVertex + fixedExtraBytes);
}

// Output storage allocated once and not zeroed (the generators overwrite every entry).
std::unique_ptr<glm::vec4[]> uninitialised(std::size_t n) { return std::unique_ptr<glm::vec4[]>(new glm::vec4[n]); }

void BM_CornerTangentsRobust(benchmark::State& state) {
  run(state, [](const gsb::Mesh& m) { return gsb::cornerTangents(m, gsb::Formulation::kRobust); });
}

void BM_CornerTangentsNaive(benchmark::State& state) {
  run(state, [](const gsb::Mesh& m) { return gsb::cornerTangents(m, gsb::Formulation::kNaive); });
}

void BM_SmoothVertexTangents(benchmark::State& state) {
  // tan1 and tan2 accumulators: two dvec3 per vertex.
  run(
      state, [](const gsb::Mesh& m) { return gsb::smoothVertexTangents(m); }, 2 * sizeof(glm::dvec3));
}

// Fast per-corner into a reused output buffer (touched once before timing): the
// generator's own cost. The label
// names the compilation that ran (avx512, avx2 or portable).
void fastCorner(benchmark::State& state, gsb::FastIsa isa) {
  const gsb::Mesh& m = torusMesh(int(state.range(0)));
  const long long rss = resetPeakRss();
  auto out = uninitialised(m.indices.size());
  const std::span<glm::vec4> o(out.get(), m.indices.size());
  gsb::FastTangentStats st = gsb::fastCornerTangents(m, o, {}, isa);  // first touch of the buffer, untimed
  for (auto _ : state) {
    st = gsb::fastCornerTangents(m, o, {}, isa);
    benchmark::DoNotOptimize(out.get());
    benchmark::ClobberMemory();
  }
  counters(state, m, o.size_bytes() + gsb::fastCornerStagingBytes());
  memoryCounters(state, rss, gsb::fastCornerStagingBytes());
  state.counters["fallbacks"] = double(st.fallbackCount);
  state.SetLabel(gsb::fastTangentIsa(isa));
}

void BM_FastCornerTangents(benchmark::State& state) { fastCorner(state, gsb::FastIsa::kAuto); }
// The baseline (SSE2) compilation of the same kernel, for comparison.
void BM_FastCornerTangentsPortable(benchmark::State& state) { fastCorner(state, gsb::FastIsa::kPortable); }

// The same with the FrameFlag output (one int per corner), as the cpu path asks for it.
void BM_FastCornerTangentsFlags(benchmark::State& state) {
  const gsb::Mesh& m = torusMesh(int(state.range(0)));
  const long long rss = resetPeakRss();
  auto out = uninitialised(m.indices.size());
  std::unique_ptr<int[]> flags(new int[m.indices.size()]);
  const std::span<glm::vec4> o(out.get(), m.indices.size());
  const std::span<int> f(flags.get(), m.indices.size());
  gsb::fastCornerTangents(m, o, f);  // first touch of the buffers, untimed
  for (auto _ : state) {
    gsb::fastCornerTangents(m, o, f);
    benchmark::DoNotOptimize(out.get());
    benchmark::DoNotOptimize(flags.get());
    benchmark::ClobberMemory();
  }
  counters(state, m, o.size_bytes() + f.size_bytes() + gsb::fastCornerStagingBytes());
  memoryCounters(state, rss, gsb::fastCornerStagingBytes());
}

// fastCornerTangentsParallel on range(1) threads, timed in wall-clock time (the rows'
// ns_per_tri is real time per triangle here): the 1-thread row is the baseline of the
// speedup.
void BM_FastCornerTangentsThreads(benchmark::State& state) {
  const gsb::Mesh& m = torusMesh(int(state.range(0)));
  const unsigned threads = unsigned(state.range(1));
  auto out = uninitialised(m.indices.size());
  const std::span<glm::vec4> o(out.get(), m.indices.size());
  gsb::fastCornerTangentsParallel(m, o, {}, threads);  // first touch of the buffer, untimed
  for (auto _ : state) {
    gsb::fastCornerTangentsParallel(m, o, {}, threads);
    benchmark::DoNotOptimize(out.get());
    benchmark::ClobberMemory();
  }
  counters(state, m, o.size_bytes() + threads * gsb::fastCornerStagingBytes());
  state.counters["threads"] = double(threads);
  state.SetLabel(gsb::fastTangentIsa());
}

// Fast per-corner returning a new std::vector per call, like the references above.
void BM_FastCornerTangentsAlloc(benchmark::State& state) {
  run(
      state, [](const gsb::Mesh& m) { return gsb::fastCornerTangents(m); }, 0, gsb::fastCornerStagingBytes());
}

// Fast per-vertex into a reused output buffer and workspace.
void fastVertex(benchmark::State& state, gsb::FastIsa isa) {
  const gsb::Mesh& m = torusMesh(int(state.range(0)));
  const long long rss = resetPeakRss();
  auto out = uninitialised(m.vertexCount());
  const std::span<glm::vec4> o(out.get(), m.vertexCount());
  gsb::FastVertexWorkspace work;
  gsb::FastTangentStats st = gsb::fastVertexTangents(m, o, work, isa);  // first touch, untimed
  for (auto _ : state) {
    st = gsb::fastVertexTangents(m, o, work, isa);
    benchmark::DoNotOptimize(out.get());
    benchmark::ClobberMemory();
  }
  const std::size_t staging = work.bytes() + gsb::fastVertexStagingBytes();
  counters(state, m, o.size_bytes() + staging);
  memoryCounters(state, rss, staging);
  state.counters["fallbacks"] = double(st.fallbackCount);
  state.SetLabel(gsb::fastTangentIsa(isa));
}

void BM_FastVertexTangents(benchmark::State& state) { fastVertex(state, gsb::FastIsa::kAuto); }
void BM_FastVertexTangentsPortable(benchmark::State& state) { fastVertex(state, gsb::FastIsa::kPortable); }

// Fast per-vertex returning a new std::vector (and a new workspace) per call.
void BM_FastVertexTangentsAlloc(benchmark::State& state) {
  // The workspace: 8 floats and one count per vertex, plus the block staging.
  run(
      state, [](const gsb::Mesh& m) { return gsb::fastVertexTangents(m); }, 8 * sizeof(float) + sizeof(std::uint32_t),
      gsb::fastVertexStagingBytes());
}

// MikkTSpace per corner (core/mikktspace.h) into a reused output buffer and workspace,
// beside BM_FastVertexTangents in the same run. staging = the workspace's bytes.
void BM_MikkTangents(benchmark::State& state) {
  const gsb::Mesh& m = torusMesh(int(state.range(0)));
  const long long rss = resetPeakRss();
  auto out = uninitialised(m.indices.size());
  const std::span<glm::vec4> o(out.get(), m.indices.size());
  gsb::MikkWorkspace work;
  gsb::MikkStats st = gsb::mikkTangents(m, o, work);  // first touch, untimed
  for (auto _ : state) {
    st = gsb::mikkTangents(m, o, work);
    benchmark::DoNotOptimize(out.get());
    benchmark::ClobberMemory();
  }
  counters(state, m, o.size_bytes() + work.bytes());
  memoryCounters(state, rss, work.bytes());
  state.counters["groups"] = double(st.groups);
}

// The same through a MeshView of one interleaved buffer (position, normal, texcoord: stride
// 32 bytes) with the Mesh's 32-bit indices: the caller's own layout, read in place.
void BM_MikkTangentsInterleaved(benchmark::State& state) {
  const gsb::Mesh& m = torusMesh(int(state.range(0)));
  std::vector<float> inter;
  inter.reserve(8 * m.vertexCount());
  for (std::size_t v = 0; v < m.vertexCount(); ++v) {
    const glm::vec3 p = m.positions[v], n = m.normals[v];
    const glm::vec2 t = m.texcoords[v];
    inter.insert(inter.end(), {p.x, p.y, p.z, n.x, n.y, n.z, t.x, t.y});
  }
  gsb::MeshView view = gsb::viewOf(m);
  view.positions = inter.data(), view.normals = inter.data() + 3, view.texcoords = inter.data() + 6;
  view.positionStride = view.normalStride = view.texcoordStride = 8 * sizeof(float);
  auto out = uninitialised(m.indices.size());
  const std::span<glm::vec4> o(out.get(), m.indices.size());
  gsb::MikkWorkspace work;
  if (!gsb::mikkTangents(view, o, work).isOk()) return state.SkipWithError("mikkTangents refused the view");  // first touch, untimed
  for (auto _ : state) {
    benchmark::DoNotOptimize(gsb::mikkTangents(view, o, work).isOk());
    benchmark::ClobberMemory();
  }
  counters(state, m, o.size_bytes() + work.bytes());
  state.counters["staging"] = double(work.bytes());
}

// mikkTangents on range(1) threads, timed in wall-clock time (ns_per_tri is real time per
// triangle here): the 1-thread row is the baseline of the speedup.
void BM_MikkTangentsThreads(benchmark::State& state) {
  const gsb::Mesh& m = torusMesh(int(state.range(0)));
  const unsigned threads = unsigned(state.range(1));
  auto out = uninitialised(m.indices.size());
  const std::span<glm::vec4> o(out.get(), m.indices.size());
  gsb::MikkWorkspace work;
  gsb::mikkTangents(m, o, work, {}, {}, {}, threads);  // first touch, untimed
  for (auto _ : state) {
    gsb::mikkTangents(m, o, work, {}, {}, {}, threads);
    benchmark::DoNotOptimize(out.get());
    benchmark::ClobberMemory();
  }
  counters(state, m, o.size_bytes() + work.bytes());
  state.counters["threads"] = double(threads);
}

}  // namespace

BENCHMARK(BM_CornerTangentsRobust)->Arg(1024)->Arg(10000)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CornerTangentsNaive)->Arg(1024)->Arg(10000)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SmoothVertexTangents)->Arg(1024)->Arg(10000)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FastCornerTangents)->Arg(1024)->Arg(10000)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FastCornerTangentsFlags)->Arg(1024)->Arg(10000)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond);
// 16,384 triangles (128 blocks) is the smallest torus that fastCornerTangentsParallel
// splits into two ranges: the smoke test runs those rows.
BENCHMARK(BM_FastCornerTangentsThreads)
    ->Args({16384, 1})
    ->Args({16384, 2})
    ->Args({1000000, 1})
    ->Args({1000000, 2})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FastCornerTangentsAlloc)->Arg(1024)->Arg(10000)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FastCornerTangentsPortable)->Arg(1024)->Arg(10000)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FastVertexTangents)->Arg(1024)->Arg(10000)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FastVertexTangentsPortable)->Arg(1024)->Arg(10000)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FastVertexTangentsAlloc)->Arg(1024)->Arg(10000)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond);

BENCHMARK(BM_MikkTangents)->Arg(1024)->Arg(10000)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MikkTangentsInterleaved)->Arg(1024)->Arg(1000000)->Unit(benchmark::kMillisecond);
// 16,384 triangles is also the smallest torus on which both parallel steps of
// mikkTangents take two ranges.
BENCHMARK(BM_MikkTangentsThreads)
    ->Args({16384, 1})
    ->Args({16384, 2})
    ->Args({1000000, 1})
    ->Args({1000000, 2})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
