// gsbump render: the compute method's setup of one draw (shaders/tangent_setup.comp).
//
// It holds the draw's indexed mesh as the gs paths upload it (Vertex records and triangle
// indices, as shader storage) and the two per-corner buffers the compute stage writes:
// the vertex buffer the draw binds as its vertex array and draws as arrays, 3T corners
// (render/vertex_layout.h, the cpu path's layout and draw), and the FrameFlag bits of each
// corner, both in the context's store (render/filled_buffer.h), never written by the CPU.
// Nothing is read back to draw; `corners()` reads the buffers for tests.
//
// Preconditions: a current GL 4.5 context; indices a multiple of 3, each below the vertex count.
#pragma once

#include <cstdint>
#include <vector>

#include "render/filled_buffer.h"
#include "render/program_cache.h"
#include "render/vertex_layout.h"

namespace gsb {

// One corner of the compute method's buffers as the draw sees it.
struct ComputedCorner {
  Vertex vertex;  // P, N (the unit normal the frame is built around), uv, tangent (w = handedness)
  int flags = 0;  // FrameFlag bits
};

class ComputeSetup {
 public:
  // `vertices` and `indices`: the indexed mesh's buffers, filled, of `indexCount` indices.
  ComputeSetup(FilledBuffer vertices, FilledBuffer indices, std::size_t indexCount, BufferStore store);
  ComputeSetup(const ComputeSetup&) = delete;
  ComputeSetup& operator=(const ComputeSetup&) = delete;

  // Runs `p` (a kComputeFrames program, current, its surface and capture uniforms set by
  // the caller) over the triangles [first, first + count) (clamped to the mesh; by default
  // every one), in dispatches of at most kMaxGroups groups, and orders the writes before
  // vertex and buffer reads. `capture`: when the program captures, a buffer of at least
  // 3 * count * the capture record's floats, whose first record is triangle `first`'s
  // first corner (so a capture can be taken in chunks of a small buffer).
  void run(const Program& p, GLuint capture = 0, std::size_t first = 0, std::size_t count = SIZE_MAX) const;
  std::size_t triangles() const { return triangles_; }
  std::size_t cornerCount() const { return 3 * triangles_; }
  GLuint cornerVertices() const { return cornerVertices_.id(); }
  std::vector<ComputedCorner> corners() const;  // reads the buffers back (tests)

  static constexpr std::uint32_t kGroupSize = 64;  // local_size_x of tangent_setup.comp
  static constexpr std::uint32_t kMaxGroups = 65535;

 private:
  std::size_t triangles_ = 0;
  FilledBuffer vertices_, indices_, cornerVertices_, cornerFlags_;
};

}  // namespace gsb
