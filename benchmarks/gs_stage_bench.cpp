// The geometry stage's interface variants (render/program_cache.h GsStageBits) and a
// vertex order for Mesa's draw module, against gs on one torus, in interleaved rounds.
//
//   gsbump_gs_stage_bench [--tess S,T] [--size N] [--rounds R] [--frames F] [--backend egl|osmesa]
//
// Passes: gs; gs with each interface variant; gs on the mesh with its vertices renumbered in
// first-use order (firstUseOrder below: the same triangles in the same order, so the same
// frames and pixels); gs on the triangles in Morton order (mortonOrder below: the same
// triangles, each with its corners in the same order, so the same frames in another order,
// and the same pixels where no two triangles' fragments have equal depth); cpu and
// cpu-smooth on these orders.
// Before timing, every gs variant's pixels (morton order's included) are compared with gs's, bit for bit: a variant
// that differs is reported and the bench exits 1 (the frames themselves are compared in
// tests/gpu/gs_stage_variant_test.cpp). Each pass's pipeline statistics for one frame
// (ARB_pipeline_statistics_query, where the driver has it) are printed beside the vertex
// stage's invocations that a model of Mesa's draw-module vertex cache predicts
// (drawModuleFetches below).
// Each round draws F frames of every pass, the passes in an order rotated by one per round,
// and keeps each pass's median frame; printed are the median over rounds of each pass's
// frame and of its per-round ratio to gs, cpu and cpu-smooth, with the distribution-free
// 95% interval of verify/median_interval.h. Bad arguments: one line on stderr, exit 2.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "platform/context.h"
#include "render/renderer.h"
#include "scene/scene.h"
#include "torus_bench_args.h"
#include "verify/median_interval.h"

namespace {

using gsb::Path;

// ARB_pipeline_statistics_query (GL 4.6 core); the loader is 4.5 core, so the values
// are spelled out here as the extension defines them.
constexpr GLenum kVertexShaderInvocations = 0x82F0, kGeometryShaderInvocations = 0x887F, kGeometryShaderPrimitivesEmitted = 0x82F3,
                 kClippingInputPrimitives = 0x82F6, kFragmentShaderInvocations = 0x82F4;

[[noreturn]] void usage(const std::string& what) { gsb::benchUsage("gsbump_gs_stage_bench", what); }

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// The vertices renumbered in the order the triangles first use them; the triangles, their
// order and every vertex's attributes are unchanged. Consecutive triangles then mostly use
// consecutive vertex numbers, which the draw module's cache (below) maps to distinct slots.
gsb::Mesh firstUseOrder(const gsb::Mesh& m) {
  std::vector<std::uint32_t> newOf(m.vertexCount(), UINT32_MAX);
  gsb::Mesh out;
  out.indices.reserve(m.indices.size());
  for (std::uint32_t old : m.indices) {
    if (newOf[old] == UINT32_MAX) {
      newOf[old] = std::uint32_t(out.positions.size());
      out.positions.push_back(m.positions[old]), out.normals.push_back(m.normals[old]), out.texcoords.push_back(m.texcoords[old]);
    }
    out.indices.push_back(newOf[old]);
  }
  for (std::size_t v = 0; v < m.vertexCount(); ++v)  // vertices no triangle uses keep their place at the end
    if (newOf[v] == UINT32_MAX)
      out.positions.push_back(m.positions[v]), out.normals.push_back(m.normals[v]), out.texcoords.push_back(m.texcoords[v]);
  return out;
}

// The triangles in the Morton (Z-curve) order of their centroids, 10 bits per axis of the
// mesh's bounding box, each keeping its corner order, then firstUseOrder: runs of
// consecutive triangles cover compact patches, so a segment of the draw module (below)
// meets each of its vertices about twice instead of once per row strip.
gsb::Mesh mortonOrder(const gsb::Mesh& m) {
  glm::vec3 lo(INFINITY), hi(-INFINITY);
  for (const glm::vec3& p : m.positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
  const auto spread = [](std::uint64_t v) {  // 10 bits to every third of 30
    std::uint64_t r = 0;
    for (int b = 0; b < 10; ++b) r |= ((v >> b) & 1u) << (3 * b);
    return r;
  };
  std::vector<std::pair<std::uint64_t, std::size_t>> key(m.triangleCount());
  for (std::size_t t = 0; t < key.size(); ++t) {
    const glm::vec3 c = (m.positions[m.indices[3 * t]] + m.positions[m.indices[3 * t + 1]] + m.positions[m.indices[3 * t + 2]]) / 3.0f;
    const glm::vec3 q = glm::clamp((c - lo) / glm::max(hi - lo, glm::vec3(1e-30f)), 0.0f, 1.0f) * 1023.0f;
    key[t] = {spread(std::uint64_t(q.x)) | (spread(std::uint64_t(q.y)) << 1) | (spread(std::uint64_t(q.z)) << 2), t};
  }
  std::sort(key.begin(), key.end());
  gsb::Mesh sorted = m;
  for (std::size_t t = 0; t < key.size(); ++t)
    for (int c = 0; c < 3; ++c) sorted.indices[3 * t + std::size_t(c)] = m.indices[3 * key[t].second + std::size_t(c)];
  return firstUseOrder(sorted);
}

// How many vertices Mesa's draw module (src/gallium/auxiliary/draw/draw_pt_vsplit.c) shades
// for an indexed triangle list: it splits the indices into segments of at most 1024
// (1023 for triangles) and, within a segment, keeps a direct-mapped cache of 256 entries
// keyed by index % 256, shading each index that misses it. A model, checked against the
// driver's own count (GL_VERTEX_SHADER_INVOCATIONS) where it has the query.
std::size_t drawModuleFetches(const std::vector<std::uint32_t>& indices) {
  constexpr std::size_t kSegment = 1023, kMap = 256;
  std::size_t fetches = 0;
  for (std::size_t start = 0; start < indices.size(); start += kSegment) {
    std::vector<std::uint32_t> slot(kMap, UINT32_MAX);
    for (std::size_t i = start; i < std::min(indices.size(), start + kSegment); ++i)
      if (slot[indices[i] % kMap] != indices[i]) slot[indices[i] % kMap] = indices[i], ++fetches;
  }
  return fetches;
}

bool hasExtension(const char* name) {
  GLint n = 0;
  glGetIntegerv(GL_NUM_EXTENSIONS, &n);
  for (GLint i = 0; i < n; ++i)
    if (std::strcmp(reinterpret_cast<const char*>(glGetStringi(GL_EXTENSIONS, GLuint(i))), name) == 0) return true;
  return false;
}

struct Statistics {
  GLuint64 vs = 0, gs = 0, gsEmitted = 0, clipIn = 0, fs = 0;
};
Statistics statisticsOfOneFrame(const gsb::PreparedPass& pass) {
  const GLenum targets[] = {kVertexShaderInvocations, kGeometryShaderInvocations, kGeometryShaderPrimitivesEmitted,
                            kClippingInputPrimitives, kFragmentShaderInvocations};
  GLuint q[5];
  glGenQueries(5, q);
  glFinish();
  // One query per target may be active at a time, and each target is its own: all five at once.
  for (int i = 0; i < 5; ++i) glBeginQuery(targets[i], q[i]);
  pass.draw();
  for (int i = 4; i >= 0; --i) glEndQuery(targets[i]);
  GLuint64 v[5];
  for (int i = 0; i < 5; ++i) glGetQueryObjectui64v(q[i], GL_QUERY_RESULT, &v[i]);
  glDeleteQueries(5, q);
  return {v[0], v[1], v[2], v[3], v[4]};
}

void print(const std::string& what, const std::vector<double>& v, const char* unit) {
  const gsb::MedianInterval i = gsb::medianInterval(v);
  if (i.bounded) std::printf("%-52s %9.4f %s  95%% [%9.4f, %9.4f]  (%zu rounds)\n", what.c_str(), i.median, unit, i.low, i.high, i.n);
  else std::printf("%-52s %9.4f %s  (no 95%% interval from %zu rounds)\n", what.c_str(), i.median, unit, i.n);
}

struct PassSpec {
  std::string name;
  Path path;
  std::uint32_t gsStage;
  int order;  // 0: the mesh's own, 1: firstUseOrder, 2: mortonOrder
};

}  // namespace

int main(int argc, char** argv) {
  gsb::TorusBenchArgs defaults;
  defaults.frames = 3;
  const gsb::TorusBenchArgs args = gsb::parseTorusBenchArgs(argc, argv, "gsbump_gs_stage_bench", defaults, true);
  const int tessS = args.tessS, tessT = args.tessT, size = args.size, rounds = args.rounds, frames = args.frames;
  const gsb::TorusBench bench = gsb::openTorusBench(args, "gsbump_gs_stage_bench");
  gsb::Renderer* const renderer = bench.renderer.get();
  const gsb::Scene& scene = bench.scene;
  gsb::Scene renumbered = scene, morton = scene;
  renumbered.meshes[0] = firstUseOrder(scene.meshes[0]);
  morton.meshes[0] = mortonOrder(scene.meshes[0]);
  const gsb::Mesh& mesh = scene.meshes[0];
  std::printf("%s; torus %dx%d: %zu triangles, %zu vertices at %dx%d, %d rounds of %d frames\n", renderer->info().renderer.c_str(), tessS,
              tessT, mesh.triangleCount(), mesh.vertexCount(), size, size, rounds, frames);

  using namespace gsb;
  const std::vector<PassSpec> specs = {
      {"gs", Path::kGs, 0, 0},
      {"gs packed-outputs", Path::kGs, kGsPackedOutputs, 0},
      {"gs packed-inputs", Path::kGs, kGsPackedInputs, 0},
      {"gs packed-inputs,clip-in-gs", Path::kGs, kGsPackedInputs | kGsClipInGs, 0},
      {"gs packed-outputs,packed-inputs,clip-in-gs", Path::kGs, kGsStageAll, 0},
      {"gs first-use vertex order", Path::kGs, 0, 1},
      {"gs morton triangle order", Path::kGs, 0, 2},
      {"gs morton order, all three bits", Path::kGs, kGsStageAll, 2},
      {"cpu", Path::kCpu, 0, 0},
      {"cpu morton order", Path::kCpu, 0, 2},
      {"cpu-smooth", Path::kCpuSmooth, 0, 0},
      {"cpu-smooth first-use vertex order", Path::kCpuSmooth, 0, 1},
      {"cpu-smooth morton order", Path::kCpuSmooth, 0, 2},
  };
  const gsb::Scene* sceneOf[] = {&scene, &renumbered, &morton};
  const std::size_t kGs = 0, kCpuPass = 8, kCpuSmoothPass = 10;
  std::vector<std::unique_ptr<PreparedPass>> passes;
  for (const PassSpec& s : specs) {
    SetupOptions o;
    o.gsStage = s.gsStage;
    auto p = renderer->prepare(*sceneOf[s.order], s.path, size, size, o);
    if (!p.isOk()) usage(s.name + ": " + p.status().message);
    passes.push_back(std::move(p.value()));
  }

  // The gs variants' pixels against gs's, bit for bit.
  passes[kGs]->draw();
  const ImageF reference = passes[kGs]->read();
  bool identical = true;
  for (std::size_t i = 1; i < specs.size(); ++i) {
    if (specs[i].path != Path::kGs) continue;
    passes[i]->draw();
    const ImageF img = passes[i]->read();
    std::size_t differ = 0;
    for (std::size_t k = 0; k < img.data.size(); ++k) differ += std::memcmp(&img.data[k], &reference.data[k], sizeof(float)) != 0;
    std::printf("pixels of %-42s %s\n", specs[i].name.c_str(),
                differ ? (std::to_string(differ) + " floats differ from gs's").c_str() : "bit-identical to gs's");
    identical = identical && differ == 0;
  }

  const bool stats = hasExtension("GL_ARB_pipeline_statistics_query");
  std::printf("%-52s %10s %10s %10s %10s %10s %12s\n", "pipeline statistics, one frame", "vs", "model vs", "gs", "gs prims", "clip in",
              "fs");
  for (std::size_t i = 0; i < specs.size(); ++i) {
    const Mesh& m = sceneOf[specs[i].order]->meshes[0];
    const std::size_t model = specs[i].path == Path::kCpu ? m.indices.size() : drawModuleFetches(m.indices);  // cpu: one vertex per corner
    if (!stats) {
      std::printf("%-52s %10s %10zu (no ARB_pipeline_statistics_query)\n", specs[i].name.c_str(), "-", model);
      continue;
    }
    const Statistics st = statisticsOfOneFrame(*passes[i]);
    std::printf("%-52s %10llu %10zu %10llu %10llu %10llu %12llu\n", specs[i].name.c_str(), (unsigned long long)st.vs, model,
                (unsigned long long)st.gs, (unsigned long long)st.gsEmitted, (unsigned long long)st.clipIn, (unsigned long long)st.fs);
  }

  for (auto& p : passes) p->timedDraw();  // warm-up
  std::vector<std::vector<double>> frame(specs.size());
  for (int r = 0; r < rounds; ++r) {
    std::vector<std::vector<double>> t(specs.size());
    for (int f = 0; f < frames; ++f)
      for (std::size_t k = 0; k < specs.size(); ++k) {
        const std::size_t i = (k + std::size_t(r)) % specs.size();
        t[i].push_back(passes[i]->timedDraw());
      }
    for (std::size_t i = 0; i < specs.size(); ++i) frame[i].push_back(median(t[i]));
  }
  const auto ratio = [&](std::size_t a, std::size_t b) {
    std::vector<double> v;
    for (int r = 0; r < rounds; ++r) v.push_back(frame[a][std::size_t(r)] / frame[b][std::size_t(r)]);
    return v;
  };
  for (std::size_t i = 0; i < specs.size(); ++i) print(specs[i].name + " frame", frame[i], "ms");
  for (std::size_t i = 1; i < specs.size(); ++i)
    if (specs[i].path == Path::kGs) print(specs[i].name + " / gs", ratio(i, kGs), "x");
  print("cpu morton / cpu", ratio(kCpuPass + 1, kCpuPass), "x");
  print("cpu-smooth first-use / cpu-smooth", ratio(kCpuSmoothPass + 1, kCpuSmoothPass), "x");
  print("cpu-smooth morton / cpu-smooth", ratio(kCpuSmoothPass + 2, kCpuSmoothPass), "x");
  for (std::size_t i = 0; i < specs.size(); ++i)
    if (specs[i].path == Path::kGs) {
      print(specs[i].name + " / cpu", ratio(i, kCpuPass), "x");
      print(specs[i].name + " / cpu-smooth", ratio(i, kCpuSmoothPass), "x");
    }
  return identical ? 0 : 1;
}
