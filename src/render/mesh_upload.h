// gsbump render: what each method uploads, the vertex stage's inputs, and the GL buffers and
// vertex array that draw them.
//
// meshFor builds a draw's MeshUpload from the method's registry row (core/path.h): the
// scene's own mesh for the gs paths (their vertex stage displaces and places it), else the
// surface the CPU displaced and placed, flat or with the method's CPU tangents. GpuMesh
// writes an upload into its buffers in place (render/filled_buffer.h) and draws it, or
// draws a buffer another owns (the compute method's, render/compute_pass.h).
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <span>

#include <gsbump/core/path.h>
#include <gsbump/core/shared_defs.h>
#include <gsbump/core/status.h>
#include "render/filled_buffer.h"
#include "render/renderer.h"
#include "render/vertex_layout.h"
#include "scene/scene.h"

namespace gsb {

// One mesh as the path's vertex stage wants it: `vertexCount` records that `write` puts
// straight into the vertex buffer (FilledBuffer), and the triangle indices, or none where
// the mesh is de-indexed (corner k is vertex k, drawn as arrays). `held` keeps alive what
// `write` and `indices` read beyond the scene: a CPU-displaced or placed surface, the
// method's tangents.
struct MeshUpload {
  std::size_t vertexCount = 0;
  std::function<void(Vertex* out, std::size_t begin, std::size_t end)> write;
  std::span<const std::uint32_t> indices;
  bool deindexed = false;
  std::shared_ptr<const void> held;
};

// Visibility pass: de-indexed, the tangent slot carries (one-hot barycentric, triangle).
MeshUpload visibilityMesh(const Mesh& m);

// Whether the path's vertex stage displaces and places the scene's own mesh (the gs
// paths), or the path uploads the surface the CPU displaced and placed (surfaceMesh).
bool gpuSurface(Path path, const Draw& draw);

// What the method's registry row allows of `setup`: a naive formulation, a fault.
Status setupAllowed(Path path, const SetupOptions& setup);

// The scene's own mesh, indexed, without tangents: what the gs paths' vertex stage and the
// compute method's setup read (they displace and place it themselves).
MeshUpload ownMesh(const Scene& scene, const Draw& draw);

// Whether the path's setup reads the height map on the GPU (the gs paths' vertex stage, the
// compute method's setup).
bool displacesOnGpu(Path path);

// The draw's upload on `path`: the scene's own mesh (gpuSurface), the flat frame of a draw
// without bump mapping, or the surface with the method's CPU tangents (its row's upload).
MeshUpload meshFor(const Scene& scene, const Draw& draw, Path path, Formulation formulation);

// The mesh's vertex buffer, written in place.
FilledBuffer vertexBuffer(const MeshUpload& up, BufferStore store);
FilledBuffer indexBuffer(std::span<const std::uint32_t> indices, BufferStore store);

class GpuMesh {
 public:
  // Indexed where `up` has indices, else drawn as arrays (corner k is vertex k).
  GpuMesh(const MeshUpload& up, bool withTangent)
      : count_(GLsizei(up.deindexed ? up.vertexCount : up.indices.size())), store_(contextBufferStore()), vbo_(vertexBuffer(up, store_)) {
    if (!up.deindexed) ibo_.emplace(indexBuffer(up.indices, store_));
    setLayout(vbo_->id(), ibo_ ? ibo_->id() : 0, withTangent);
  }
  // Draws `vbo` (Vertex records, `count` of them, as arrays), a buffer it does not own: the
  // compute method's, written by its setup (render/compute_setup.h).
  GpuMesh(GLuint vbo, std::size_t count, bool withTangent) : count_(GLsizei(count)) { setLayout(vbo, 0, withTangent); }
  ~GpuMesh() { glDeleteVertexArrays(1, &vao_); }
  GpuMesh(const GpuMesh&) = delete;
  GpuMesh& operator=(const GpuMesh&) = delete;
  void draw() const { drawTriangles(0, std::size_t(count_) / 3); }
  void drawTriangles(std::size_t first, std::size_t count) const {
    glBindVertexArray(vao_);
    if (indexed_)
      glDrawElements(GL_TRIANGLES, GLsizei(3 * count), GL_UNSIGNED_INT, reinterpret_cast<const void*>(3 * first * sizeof(std::uint32_t)));
    else glDrawArrays(GL_TRIANGLES, GLint(3 * first), GLsizei(3 * count));
  }

 private:
  void setLayout(GLuint vbo, GLuint ibo, bool withTangent) {
    glCreateVertexArrays(1, &vao_);
    const GLuint vao = vao_;
    glVertexArrayVertexBuffer(vao, 0, vbo, 0, sizeof(Vertex));
    indexed_ = ibo != 0;
    if (indexed_) glVertexArrayElementBuffer(vao, ibo);
    const auto attrib = [&](GLuint loc, GLint n, std::size_t offset, bool on) {
      if (on) {
        glEnableVertexArrayAttrib(vao, loc);
        glVertexArrayAttribFormat(vao, loc, n, GL_FLOAT, GL_FALSE, GLuint(offset));
        glVertexArrayAttribBinding(vao, loc, 0);
      } else {
        glDisableVertexArrayAttrib(vao, loc);
      }
    };
    attrib(kAttribPosition, 3, offsetof(Vertex, position), true);
    attrib(kAttribNormal, 3, offsetof(Vertex, normal), true);
    attrib(kAttribTexcoord, 2, offsetof(Vertex, texcoord), true);
    attrib(kAttribTangent, 4, offsetof(Vertex, tangent), withTangent);
  }
  GLsizei count_;
  BufferStore store_ = BufferStore::kMapped;
  std::optional<FilledBuffer> vbo_, ibo_;  // none where the buffers are another's (compute)
  GLuint vao_ = 0;
  bool indexed_ = false;
};

}  // namespace gsb
