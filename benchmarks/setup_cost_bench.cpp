// Where a pass's setup goes on one torus: the pieces of the cpu method's upload, the
// renderer's present upload against the one it replaced, and the whole prepare of cpu,
// compute and gs, in rounds.
//
//   gsbump_setup_bench [--tess S,T] [--size N] [--rounds R] [--backend egl|osmesa]
//
// Each round times, in this order, every piece with fresh memory (each freed before the
// next): the cpu method's tangents (attributeTangents); the fresh memory of the vertex
// buffer's size first written in 4 KiB pages and in 2 MiB pages (adviseHugePages); the
// upload the renderer made before (a std::vector<Vertex> by push_back, an index vector
// 0..3T-1, both copied by glNamedBufferStorage with data); a store without data alone
// (what the driver does before any data arrives); the present upload (FilledBuffer:
// kMapped, and where the context has it kPinned, on 1 and on 2 threads, which first
// alternating by round); then Renderer::prepare of cpu, compute and gs, in an order
// rotated by round (setupMs, sharedMs, computeMs). GL pieces are
// glFinish to glFinish. Printed: the median over rounds with a distribution-free 95%
// interval (verify/median_interval.h), and whether mapping a store twice returns the same
// address, without and with GL_MAP_INVALIDATE_BUFFER_BIT (llvmpipe maps its storage in
// place; a reallocation would show as another address). Bad arguments: one line on
// stderr, exit 2.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <gsbump/core/method_tangents.h>
#include "platform/context.h"
#include "render/filled_buffer.h"
#include "render/renderer.h"
#include "render/vertex_layout.h"
#include "scene/scene.h"
#include "torus_bench_args.h"
#include "verify/median_interval.h"

namespace {

using gsb::Path;

[[noreturn]] void usage(const std::string& what) { gsb::benchUsage("gsbump_setup_bench", what); }

double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// Wall milliseconds of f, glFinish before and after.
double timed(const std::function<void()>& f) {
  glFinish();
  const auto t0 = std::chrono::steady_clock::now();
  f();
  glFinish();
  return msSince(t0);
}

// Fresh memory of `bytes`, written once (memset), in 4 KiB pages or advised for 2 MiB ones.
double firstTouch(std::size_t bytes, bool huge) {
  const std::size_t align = std::size_t(2) << 20, rounded = (bytes + align - 1) / align * align;
  const auto t0 = std::chrono::steady_clock::now();
  void* p = std::aligned_alloc(align, rounded);
  if (!p) usage("out of memory");
  if (huge) gsb::adviseHugePages(p, rounded);
  std::memset(p, 1, bytes);
  const double ms = msSince(t0);
  std::free(p);
  return ms;
}

}  // namespace

int main(int argc, char** argv) {
  gsb::TorusBenchArgs defaults;
  defaults.rounds = 11;
  const gsb::TorusBenchArgs args = gsb::parseTorusBenchArgs(argc, argv, "gsbump_setup_bench", defaults, false);
  const int tessS = args.tessS, tessT = args.tessT, size = args.size, rounds = args.rounds;
  const gsb::TorusBench bench = gsb::openTorusBench(args, "gsbump_setup_bench");
  gsb::Renderer& renderer = *bench.renderer;
  const double sceneMs = bench.sceneMs;
  const gsb::Scene& scene = bench.scene;
  const gsb::Mesh& mesh = scene.meshes[0];
  const std::size_t corners = mesh.indices.size(), vertexBytes = corners * sizeof(gsb::Vertex);
  const bool pinned = gsb::contextBufferStore() == gsb::BufferStore::kPinned;
  std::printf("%s; torus %dx%d: %zu triangles, vertex buffer %.1f MB; %d rounds; scene build %.1f ms (before any prepare)\n",
              renderer.info().renderer.c_str(), tessS, tessT, mesh.triangleCount(), double(vertexBytes) / 1e6, rounds, sceneMs);

  // Whether a map returns the store's own memory: two maps of one store, the second
  // without and with GL_MAP_INVALIDATE_BUFFER_BIT.
  {
    GLuint b = 0;
    glCreateBuffers(1, &b);
    glNamedBufferStorage(b, GLsizeiptr(vertexBytes), nullptr, GL_MAP_WRITE_BIT);
    void* first = glMapNamedBufferRange(b, 0, GLsizeiptr(vertexBytes), GL_MAP_WRITE_BIT);
    glUnmapNamedBuffer(b);
    void* again = glMapNamedBufferRange(b, 0, GLsizeiptr(vertexBytes), GL_MAP_WRITE_BIT);
    glUnmapNamedBuffer(b);
    void* invalidated = glMapNamedBufferRange(b, 0, GLsizeiptr(vertexBytes), GL_MAP_WRITE_BIT | GL_MAP_INVALIDATE_BUFFER_BIT);
    glUnmapNamedBuffer(b);
    glDeleteBuffers(1, &b);
    std::printf("map twice: %s address; with GL_MAP_INVALIDATE_BUFFER_BIT: %s address; GL_AMD_pinned_memory: %s\n",
                first == again ? "the same" : "another", first == invalidated ? "the same" : "another", pinned ? "yes" : "no");
  }

  std::map<std::string, std::vector<double>> ms;
  std::vector<std::string> order;
  const auto add = [&](const std::string& what, double v) {
    if (!ms.count(what)) order.push_back(what);
    ms[what].push_back(v);
  };
  const gsb::Method& cpu = gsb::method(Path::kCpu);
  for (int r = 0; r < rounds; ++r) {
    gsb::MethodTangents mt;
    add("cpu tangents (attributeTangents)", timed([&] {
          auto t = gsb::attributeTangents(cpu, mesh, gsb::Formulation::kRobust, nullptr);
          mt = std::move(t.value());
        }));
    add("fresh memory, 4 KiB pages", firstTouch(vertexBytes, false));
    add("fresh memory, 2 MiB pages", firstTouch(vertexBytes, true));
    const auto corner = [&](std::size_t k) {
      const std::uint32_t v = mesh.indices[k];
      return gsb::Vertex{mesh.positions[v], mt.normals.empty() ? mesh.normals[v] : mt.normals[k], mesh.texcoords[v], mt.tangents[k]};
    };
    {  // the upload before: vectors, then copied by the driver
      std::vector<gsb::Vertex> vertices;
      std::vector<std::uint32_t> indices;
      add("before: vertex vector", timed([&] {
            vertices.reserve(corners);
            for (std::size_t k = 0; k < corners; ++k) vertices.push_back(corner(k));
          }));
      add("before: index vector 0..3T-1", timed([&] {
            for (std::size_t c = 0; c < corners; ++c) indices.push_back(std::uint32_t(c));
          }));
      GLuint b[2] = {0, 0};
      glCreateBuffers(2, b);
      add("before: vertex store with data", timed([&] { glNamedBufferStorage(b[0], GLsizeiptr(vertexBytes), vertices.data(), 0); }));
      add("before: index store with data",
          timed([&] { glNamedBufferStorage(b[1], GLsizeiptr(corners * sizeof(std::uint32_t)), indices.data(), 0); }));
      glDeleteBuffers(2, b);
    }
    {
      GLuint b = 0;
      glCreateBuffers(1, &b);
      add("store without data (driver zero-fill)", timed([&] { glNamedBufferStorage(b, GLsizeiptr(vertexBytes), nullptr, 0); }));
      glDeleteBuffers(1, &b);
    }
    const auto upload = [&](gsb::BufferStore store, unsigned threads) {
      return timed([&] { gsb::filledBuffer<gsb::Vertex>(corners, corner, store, threads); });  // freed within: glFinish-bounded either way
    };
    for (unsigned threads : {1u + unsigned(r % 2), 2u - unsigned(r % 2)}) {
      const std::string on = threads == 1 ? ", 1 thread" : ", 2 threads";
      add("now: mapped" + on, upload(gsb::BufferStore::kMapped, threads));
      if (pinned) add("now: pinned" + on, upload(gsb::BufferStore::kPinned, threads));
    }
    const Path paths[3] = {Path::kCpu, Path::kCompute, Path::kGs};
    for (int k = 0; k < 3; ++k) {
      const Path p = paths[(k + r) % 3];
      auto pass = renderer.prepare(scene, p, size, size);
      if (!pass.isOk()) usage(pass.status().message);
      const std::string name(gsb::method(p).name);
      add(name + " prepare: setupMs", pass.value()->setupMs);
      add(name + " prepare: sharedMs", pass.value()->sharedMs);
      add(name + " prepare: own (setupMs - sharedMs)", pass.value()->setupMs - pass.value()->sharedMs);
      if (p == Path::kCompute) add(name + " prepare: computeMs (dispatch)", pass.value()->computeMs);
    }
  }
  for (const std::string& what : order) {
    const gsb::MedianInterval i = gsb::medianInterval(ms[what]);
    std::printf("%-42s median %9.3f ms  95%% [%9.3f, %9.3f]  (%zu rounds)\n", what.c_str(), i.median, i.low, i.high, i.n);
  }
  return 0;
}
