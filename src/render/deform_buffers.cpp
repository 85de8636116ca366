#include "render/deform_buffers.h"

#include <cstring>
#include <vector>

#include <gsbump/core/shared_defs.h>

namespace gsb {
namespace {

glm::uvec4 bitsOf(glm::vec4 v) {
  glm::uvec4 u;
  std::memcpy(&u, &v, sizeof u);
  return u;
}

}  // namespace

DeformBuffers::DeformBuffers(const Deformer& d, std::size_t vertices)
    : sets_(int(d.influences.size())), targets_(int(d.targets.size())), vertices_(unsigned(vertices)) {
  // Layout: lib/deform.glsl's header.
  std::vector<glm::uvec4> data;
  data.reserve(2 * vertices * std::size_t(sets_) + 2 * vertices * std::size_t(targets_) + 1);
  for (std::size_t v = 0; v < vertices; ++v)
    for (const InfluenceSet& s : d.influences) {
      data.push_back(s.joints[v]);
      data.push_back(bitsOf(s.weights[v]));
    }
  morphBase_ = unsigned(data.size());
  for (const MorphTarget& t : d.targets) {
    hasPosition_.push_back(!t.positions.empty());
    hasNormal_.push_back(!t.normals.empty());
    for (const std::vector<glm::vec3>* a : {&t.positions, &t.normals})
      for (std::size_t v = 0; v < vertices; ++v) data.push_back(a->empty() ? glm::uvec4(0) : bitsOf(glm::vec4((*a)[v], 0.0f)));
  }
  if (data.empty()) data.emplace_back(0);
  glCreateBuffers(1, &mesh_);
  glNamedBufferStorage(mesh_, GLsizeiptr(data.size() * sizeof(glm::uvec4)), data.data(), 0);
  glCreateBuffers(1, &pose_);
}

DeformBuffers::~DeformBuffers() {
  glDeleteBuffers(1, &mesh_);
  glDeleteBuffers(1, &pose_);
}

void DeformBuffers::bind(const Program& p, const DrawPose& pose) const {
  std::vector<glm::vec4> data;
  data.reserve(8 * pose.joints.size() + std::size_t(targets_) + 1);
  for (std::size_t j = 0; j < pose.joints.size(); ++j) {
    for (int c = 0; c < 4; ++c) data.push_back(pose.joints[j][c]);
    for (int c = 0; c < 3; ++c) data.push_back(glm::vec4(pose.jointNormals[j][c], 0.0f));
    data.emplace_back(0.0f);
  }
  const unsigned targetBase = unsigned(data.size());
  for (int k = 0; k < targets_; ++k)
    data.emplace_back(std::size_t(k) < pose.weights.size() ? pose.weights[std::size_t(k)] : 0.0f,
                      hasPosition_[std::size_t(k)] ? 1.0f : 0.0f, hasNormal_[std::size_t(k)] ? 1.0f : 0.0f, 0.0f);
  if (data.empty()) data.emplace_back(0.0f);
  // A new store each time: draws already issued keep reading the pose they were given.
  glNamedBufferData(pose_, GLsizeiptr(data.size() * sizeof(glm::vec4)), data.data(), GL_STREAM_DRAW);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kBindingDeformMesh, mesh_);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kBindingDeformPose, pose_);
  glUniform1i(p.uniform("u_influenceSets"), pose.joints.empty() ? 0 : sets_);
  glUniform1i(p.uniform("u_morphTargets"), targets_);
  glUniform1ui(p.uniform("u_deformVertices"), vertices_);
  glUniform1ui(p.uniform("u_morphBase"), morphBase_);
  glUniform1ui(p.uniform("u_targetBase"), targetBase);
}

void DeformBuffers::bindNone(const Program& p) {
  glUniform1i(p.uniform("u_influenceSets"), 0);
  glUniform1i(p.uniform("u_morphTargets"), 0);
}

std::unique_ptr<DeformBuffers> deformBuffersFor(const Scene& scene, const Draw& d, bool onGpu) {
  const Deformer* def = onGpu ? deformerOf(scene, d) : nullptr;
  if (!def) return nullptr;
  return std::make_unique<DeformBuffers>(*def, scene.meshes[std::size_t(d.mesh)].vertexCount());
}

}  // namespace gsb
