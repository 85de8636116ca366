#include <gsbump/core/up_frame.h>

#include "core/view_checks.h"

namespace gsb {

glm::dvec3 upTangentNaive(glm::dvec3 n) {
  const glm::dvec3 t0(kUpAxis[0], kUpAxis[1], kUpAxis[2]);
  const glm::dvec3 b = normalizeMirror<double>(glm::cross(t0, n));
  return normalizeMirror<double>(glm::cross(n, b));
}

namespace {

// cornerUpTangents on a view whose preconditions hold; out has 3 * triangleCount()
// entries, normals and flags (if not null) as many.
void cornerUpTangentsOf(const MeshView& view, glm::vec4* out, glm::vec3* normals, int* flags) {
  for (std::size_t tri = 0; tri < view.triangleCount(); ++tri) {
    const std::uint32_t raw[3] = {view.index(3 * tri), view.index(3 * tri + 1), view.index(3 * tri + 2)};
    const RobustTriangle<double> rt = robustTriangle<double>(glm::dvec3(view.position(raw[0])), glm::dvec3(view.position(raw[1])),
                                                             glm::dvec3(view.position(raw[2])), glm::dvec2(view.texcoord(raw[0])),
                                                             glm::dvec2(view.texcoord(raw[1])), glm::dvec2(view.texcoord(raw[2])));
    for (int c = 0; c < 3; ++c) {
      const std::size_t k = 3 * tri + std::size_t(c);
      const RobustCorner<double> uc = upFrame<double>(glm::dvec3(view.normal(raw[c])), rt);
      out[k] = glm::vec4(uc.tangent);
      if (normals) normals[k] = glm::vec3(uc.normal);
      if (flags) flags[k] = uc.flags;
    }
  }
}

}  // namespace

std::vector<glm::vec4> cornerUpTangents(const Mesh& mesh, std::vector<glm::vec3>* normals, std::vector<int>* flags) {
  std::vector<glm::vec4> out(mesh.indices.size());
  if (normals) normals->assign(mesh.indices.size(), glm::vec3(0));
  if (flags) flags->assign(mesh.indices.size(), kFlagNone);
  cornerUpTangentsOf(viewOf(mesh), out.data(), normals ? normals->data() : nullptr, flags ? flags->data() : nullptr);
  return out;
}

Status cornerUpTangents(const MeshView& view, std::span<glm::vec4> out, std::span<int> flags, std::span<glm::vec3> normals) {
  if (Status s = checkGeneratorArgs("cornerUpTangents", view, TangentsPer::kCorner, out.size(), flags.size(), normals.size()); !s) return s;
  cornerUpTangentsOf(view, out.data(), normals.empty() ? nullptr : normals.data(), flags.empty() ? nullptr : flags.data());
  return Status::ok();
}

}  // namespace gsb
