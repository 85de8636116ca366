#include "render/compute_setup.h"

#include <algorithm>

#include "core/shared_defs.h"

namespace gsb {

ComputeSetup::ComputeSetup(const std::vector<Vertex>& vertices, const std::vector<std::uint32_t>& indices)
    : triangles_(indices.size() / 3) {
  GLuint b[5];
  glCreateBuffers(5, b);
  vertices_ = b[0], indices_ = b[1], cornerVertices_ = b[2], cornerFlags_ = b[3], cornerIndices_ = b[4];
  // A zero-sized store cannot be bound; an empty draw keeps one element of each.
  const std::size_t corners = std::max<std::size_t>(cornerCount(), 1);
  glNamedBufferStorage(vertices_, GLsizeiptr(std::max<std::size_t>(vertices.size(), 1) * sizeof(Vertex)),
                       vertices.empty() ? nullptr : vertices.data(), 0);
  glNamedBufferStorage(indices_, GLsizeiptr(std::max<std::size_t>(indices.size(), 1) * sizeof(std::uint32_t)),
                       indices.empty() ? nullptr : indices.data(), 0);
  glNamedBufferStorage(cornerVertices_, GLsizeiptr(corners * sizeof(Vertex)), nullptr, 0);
  glNamedBufferStorage(cornerFlags_, GLsizeiptr(corners * sizeof(std::int32_t)), nullptr, 0);
  glNamedBufferStorage(cornerIndices_, GLsizeiptr(corners * sizeof(std::uint32_t)), nullptr, 0);
}

ComputeSetup::~ComputeSetup() {
  const GLuint b[5] = {vertices_, indices_, cornerVertices_, cornerFlags_, cornerIndices_};
  glDeleteBuffers(5, b);
}

void ComputeSetup::run(const Program& p, GLuint capture) const {
  const std::pair<GLuint, GLuint> bound[] = {{kBindingSetupVertices, vertices_},        {kBindingSetupIndices, indices_},
                                             {kBindingCornerVertices, cornerVertices_}, {kBindingCornerFlags, cornerFlags_},
                                             {kBindingCornerIndices, cornerIndices_},   {kBindingComputeCapture, capture}};
  for (const auto& [binding, buffer] : bound)
    if (buffer) glBindBufferBase(GL_SHADER_STORAGE_BUFFER, binding, buffer);
  glUniform1ui(p.uniform("u_triangleCount"), GLuint(triangles_));
  const std::size_t perDispatch = std::size_t(kGroupSize) * kMaxGroups;
  for (std::size_t first = 0; first < triangles_; first += perDispatch) {
    const std::size_t count = std::min(perDispatch, triangles_ - first);
    glUniform1ui(p.uniform("u_firstTriangle"), GLuint(first));
    glDispatchCompute(GLuint((count + kGroupSize - 1) / kGroupSize), 1, 1);
  }
  glMemoryBarrier(GL_VERTEX_ATTRIB_ARRAY_BARRIER_BIT | GL_ELEMENT_ARRAY_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT |
                  GL_SHADER_STORAGE_BARRIER_BIT);
  for (const auto& [binding, buffer] : bound)
    if (buffer) glBindBufferBase(GL_SHADER_STORAGE_BUFFER, binding, 0);
}

std::vector<ComputedCorner> ComputeSetup::corners() const {
  const std::size_t n = cornerCount();
  std::vector<Vertex> v(n);
  std::vector<std::int32_t> f(n);
  if (n) {
    glGetNamedBufferSubData(cornerVertices_, 0, GLsizeiptr(n * sizeof(Vertex)), v.data());
    glGetNamedBufferSubData(cornerFlags_, 0, GLsizeiptr(n * sizeof(std::int32_t)), f.data());
  }
  std::vector<ComputedCorner> out(n);
  for (std::size_t k = 0; k < n; ++k) out[k] = {v[k], f[k]};
  return out;
}

}  // namespace gsb
