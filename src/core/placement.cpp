#include <gsbump/core/placement.h>

#include <cmath>

namespace gsb {

glm::vec3 placedPosition(glm::vec3 p, const glm::mat4& placement) {
  const glm::vec3 c0(placement[0]), c1(placement[1]), c2(placement[2]), c3(placement[3]);
  const glm::vec3 a = c0 * p.x;
  const glm::vec3 b = c1 * p.y;
  const glm::vec3 c = c2 * p.z;
  const glm::vec3 q = ((a + b) + c) + c3;
  return q;
}

glm::vec3 placedNormal(glm::vec3 n, const glm::mat3& normalMatrix) {
  const glm::vec3 a = normalMatrix[0] * n.x;
  const glm::vec3 b = normalMatrix[1] * n.y;
  const glm::vec3 c = normalMatrix[2] * n.z;
  const glm::vec3 q = (a + b) + c;
  return q;
}

glm::mat3 placementNormalMatrix(const glm::mat4& placement) {
  return glm::mat3(glm::transpose(glm::inverse(glm::dmat3(glm::dmat4(placement)))));
}

bool isIdentity(const glm::mat4& m) { return m == glm::mat4(1.0f); }

bool isValidPlacement(const glm::mat4& placement) {
  double largest = 0;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) {
      if (!std::isfinite(placement[c][r])) return false;
      if (c < 3 && r < 3) largest = std::max(largest, double(std::abs(placement[c][r])));
    }
  if (placement[0][3] != 0.0f || placement[1][3] != 0.0f || placement[2][3] != 0.0f || placement[3][3] != 1.0f) return false;
  const double det = glm::determinant(glm::dmat3(glm::dmat4(placement)));
  return std::isfinite(det) && largest > 0 && std::abs(det) > std::ldexp(largest * largest * largest, -40);
}

Mesh placeMesh(const Mesh& mesh, const glm::mat4& placement) {
  const glm::mat3 nm = placementNormalMatrix(placement);
  Mesh out;
  out.positions.reserve(mesh.positions.size());
  out.normals.reserve(mesh.normals.size());
  for (const glm::vec3& p : mesh.positions) out.positions.push_back(placedPosition(p, placement));
  for (const glm::vec3& n : mesh.normals) out.normals.push_back(placedNormal(n, nm));
  out.texcoords = mesh.texcoords;
  out.indices = mesh.indices;
  return out;
}

Mesh reversedWinding(const Mesh& mesh) {
  Mesh out = mesh;
  for (std::size_t t = 0; t + 2 < out.indices.size(); t += 3) std::swap(out.indices[t + 1], out.indices[t + 2]);
  return out;
}

}  // namespace gsb
