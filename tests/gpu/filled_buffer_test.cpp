// FilledBuffer (render/filled_buffer.h): what a buffer written in place holds, read back
// by GL, is byte for byte the records the renderer uploaded before as a vector (the cpu
// method's de-indexed corners: P, N, uv and tangent of corner k, built here by the same
// rule), in both stores and on one and two threads; a mesh large enough that two threads
// split it (kThreadedBytes) is among them. A writer that skips one corner, the one where
// the second thread begins, is seen by the same comparison.
#include <gtest/gtest.h>

#include <cstring>

#include <gsbump/core/method_tangents.h>
#include "gpu_fixture.h"
#include "render/filled_buffer.h"
#include "render/vertex_layout.h"

namespace gsb {
namespace {

class FilledBufferTest : public GpuTest {};

// The cpu method's corner records, as a vector (the upload before FilledBuffer).
std::vector<Vertex> cornerRecords(const Mesh& m, const MethodTangents& mt) {
  std::vector<Vertex> out;
  for (std::size_t k = 0; k < m.indices.size(); ++k) {
    const std::uint32_t v = m.indices[k];
    out.push_back({m.positions[v], mt.normals.empty() ? m.normals[v] : mt.normals[k], m.texcoords[v], mt.tangents[k]});
  }
  return out;
}

std::vector<Vertex> readBack(const FilledBuffer& b, std::size_t count) {
  std::vector<Vertex> out(count);
  glGetNamedBufferSubData(b.id(), 0, GLsizeiptr(count * sizeof(Vertex)), out.data());
  return out;
}

// Records whose bytes differ, and the first of them.
struct ByteDiff {
  std::size_t differing = 0, first = 0;
};
ByteDiff diff(const std::vector<Vertex>& a, const std::vector<Vertex>& b) {
  ByteDiff d;
  for (std::size_t k = 0; k < a.size() && k < b.size(); ++k)
    if (std::memcmp(&a[k], &b[k], sizeof(Vertex)) != 0 && !d.differing++) d.first = k;
  return d;
}

TEST_F(FilledBufferTest, HoldsTheCornerRecordsInEveryStoreAndOnEitherThreadCount) {
  for (glm::ivec2 tess : {glm::ivec2(12, 6), glm::ivec2(256, 128)}) {
    SceneOptions o;
    o.tess = tess;
    const Scene s = scene("torus", o);
    const Mesh& m = s.meshes[0];
    const MethodTangents mt = attributeTangents(method(Path::kCpu), m, Formulation::kRobust, nullptr).value();
    const std::vector<Vertex> expected = cornerRecords(m, mt);
    if (tess.x == 256) {
      ASSERT_GE(expected.size() * sizeof(Vertex), FilledBuffer::kThreadedBytes) << "the large mesh must be split";
    }
    for (BufferStore store : {BufferStore::kMapped, contextBufferStore()})
      for (unsigned threads : {1u, 2u}) {
        const FilledBuffer b = filledBuffer<Vertex>(
            expected.size(), [&](std::size_t k) { return expected[k]; }, store, threads);
        const ByteDiff d = diff(readBack(b, expected.size()), expected);
        EXPECT_EQ(d.differing, 0u) << "tess " << tess.x << ", store " << int(store) << ", " << threads << " threads: first at " << d.first;
      }
  }
}

TEST_F(FilledBufferTest, AWriterThatSkipsTheSecondThreadsFirstCornerIsSeen) {
  SceneOptions o;
  o.tess = glm::ivec2(256, 128);
  const Scene s = scene("torus", o);
  const Mesh& m = s.meshes[0];
  const MethodTangents mt = attributeTangents(method(Path::kCpu), m, Formulation::kRobust, nullptr).value();
  const std::vector<Vertex> expected = cornerRecords(m, mt);
  const std::size_t skipped = expected.size() / 2;  // where the second thread's range begins
  for (BufferStore store : {BufferStore::kMapped, contextBufferStore()}) {
    const FilledBuffer b(
        expected.size(), sizeof(Vertex),
        [&](void* out, std::size_t begin, std::size_t end) {
          Vertex* v = static_cast<Vertex*>(out);
          for (std::size_t k = begin; k < end; ++k)
            if (k != skipped) v[k] = expected[k];
            else v[k] = Vertex{};  // a corner left as if never written
        },
        store, 2);
    const ByteDiff d = diff(readBack(b, expected.size()), expected);
    EXPECT_EQ(d.differing, 1u) << "store " << int(store);
    EXPECT_EQ(d.first, skipped) << "store " << int(store);
  }
}

}  // namespace
}  // namespace gsb
