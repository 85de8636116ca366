#include <gsbump/core/up_frame.h>

namespace gsb {

glm::dvec3 upTangentNaive(glm::dvec3 n) {
  const glm::dvec3 t0(kUpAxis[0], kUpAxis[1], kUpAxis[2]);
  const glm::dvec3 b = normalizeMirror<double>(glm::cross(t0, n));
  return normalizeMirror<double>(glm::cross(n, b));
}

std::vector<glm::vec4> cornerUpTangents(const Mesh& mesh, std::vector<glm::vec3>* normals, std::vector<int>* flags) {
  std::vector<glm::vec4> out(mesh.indices.size());
  if (normals) normals->assign(mesh.indices.size(), glm::vec3(0));
  if (flags) flags->assign(mesh.indices.size(), kFlagNone);
  for (std::size_t tri = 0; tri < mesh.triangleCount(); ++tri) {
    const auto raw = [&](int c) { return mesh.indices[3 * tri + std::size_t(c)]; };
    const RobustTriangle<double> rt = robustTriangle<double>(glm::dvec3(mesh.positions[raw(0)]), glm::dvec3(mesh.positions[raw(1)]),
                                                             glm::dvec3(mesh.positions[raw(2)]), glm::dvec2(mesh.texcoords[raw(0)]),
                                                             glm::dvec2(mesh.texcoords[raw(1)]), glm::dvec2(mesh.texcoords[raw(2)]));
    for (int c = 0; c < 3; ++c) {
      const std::size_t k = 3 * tri + std::size_t(c);
      const RobustCorner<double> uc = upFrame<double>(glm::dvec3(mesh.normals[raw(c)]), rt);
      out[k] = glm::vec4(uc.tangent);
      if (normals) (*normals)[k] = glm::vec3(uc.normal);
      if (flags) (*flags)[k] = uc.flags;
    }
  }
  return out;
}

}  // namespace gsb
