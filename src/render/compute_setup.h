// gsbump render: the compute method's setup of one draw (shaders/tangent_setup.comp).
//
// It holds the draw's indexed mesh as the gs paths upload it (Vertex records and triangle
// indices, as shader storage) and the three per-corner buffers the compute stage writes:
// the vertex buffer the draw binds as its vertex array (render/vertex_layout.h, the cpu
// path's layout), the index buffer 0..3T-1 (the cpu path's), and the FrameFlag bits of each
// corner. Nothing is read back to draw; `corners()` reads the buffers for tests.
//
// Preconditions: a current GL 4.5 context; indices a multiple of 3, each below the vertex count.
#pragma once

#include <cstdint>
#include <vector>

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
  ComputeSetup(const std::vector<Vertex>& vertices, const std::vector<std::uint32_t>& indices);
  ~ComputeSetup();
  ComputeSetup(const ComputeSetup&) = delete;
  ComputeSetup& operator=(const ComputeSetup&) = delete;

  // Runs `p` (a kComputeFrames program, current, its surface and capture uniforms set by
  // the caller) over every triangle, in dispatches of at most kMaxGroups groups, and
  // orders the writes before vertex, index and buffer reads. `capture`: a buffer of
  // corners() * the capture record's floats, bound when the program captures.
  void run(const Program& p, GLuint capture = 0) const;
  std::size_t triangles() const { return triangles_; }
  std::size_t cornerCount() const { return 3 * triangles_; }
  GLuint cornerVertices() const { return cornerVertices_; }
  GLuint cornerIndices() const { return cornerIndices_; }
  std::vector<ComputedCorner> corners() const;  // reads the buffers back (tests)

  static constexpr std::uint32_t kGroupSize = 64;  // local_size_x of tangent_setup.comp
  static constexpr std::uint32_t kMaxGroups = 65535;

 private:
  std::size_t triangles_ = 0;
  GLuint vertices_ = 0, indices_ = 0, cornerVertices_ = 0, cornerFlags_ = 0, cornerIndices_ = 0;
};

}  // namespace gsb
