#include "render/compute_setup.h"

#include <algorithm>
#include <utility>

#include <gsbump/core/shared_defs.h>

namespace gsb {

ComputeSetup::ComputeSetup(FilledBuffer vertices, FilledBuffer indices, std::size_t indexCount, BufferStore store)
    : triangles_(indexCount / 3),
      vertices_(std::move(vertices)),
      indices_(std::move(indices)),
      cornerVertices_(cornerCount(), sizeof(Vertex), nullptr, store),
      cornerFlags_(cornerCount(), sizeof(std::int32_t), nullptr, store) {}

void ComputeSetup::run(const Program& p, GLuint capture, std::size_t first, std::size_t count) const {
  const std::size_t begin = std::min(first, triangles_), end = begin + std::min(count, triangles_ - begin);
  const std::pair<GLuint, GLuint> bound[] = {{kBindingSetupVertices, vertices_.id()},
                                             {kBindingSetupIndices, indices_.id()},
                                             {kBindingCornerVertices, cornerVertices_.id()},
                                             {kBindingCornerFlags, cornerFlags_.id()},
                                             {kBindingComputeCapture, capture}};
  for (const auto& [binding, buffer] : bound)
    if (buffer) glBindBufferBase(GL_SHADER_STORAGE_BUFFER, binding, buffer);
  glUniform1ui(p.uniform("u_triangleCount"), GLuint(end));
  if (GLint loc = p.uniform("u_captureFirstTriangle"); loc >= 0) glUniform1ui(loc, GLuint(begin));
  const std::size_t perDispatch = std::size_t(kGroupSize) * kMaxGroups;
  for (std::size_t at = begin; at < end; at += perDispatch) {
    const std::size_t n = std::min(perDispatch, end - at);
    glUniform1ui(p.uniform("u_firstTriangle"), GLuint(at));
    glDispatchCompute(GLuint((n + kGroupSize - 1) / kGroupSize), 1, 1);
  }
  glMemoryBarrier(GL_VERTEX_ATTRIB_ARRAY_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT | GL_SHADER_STORAGE_BARRIER_BIT);
  for (const auto& [binding, buffer] : bound)
    if (buffer) glBindBufferBase(GL_SHADER_STORAGE_BUFFER, binding, 0);
}

std::vector<ComputedCorner> ComputeSetup::corners() const {
  const std::size_t n = cornerCount();
  std::vector<Vertex> v(n);
  std::vector<std::int32_t> f(n);
  if (n) {
    glGetNamedBufferSubData(cornerVertices_.id(), 0, GLsizeiptr(n * sizeof(Vertex)), v.data());
    glGetNamedBufferSubData(cornerFlags_.id(), 0, GLsizeiptr(n * sizeof(std::int32_t)), f.data());
  }
  std::vector<ComputedCorner> out(n);
  for (std::size_t k = 0; k < n; ++k) out[k] = {v[k], f[k]};
  return out;
}

}  // namespace gsb
