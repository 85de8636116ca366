#include "core/tangent_frame.h"

#include <algorithm>
#include <numbers>

namespace gsb {

CornerD cornerOf(const Mesh& mesh, std::size_t tri, int c) {
  const std::uint32_t v = mesh.indices[3 * tri + std::size_t(c)];
  return {glm::dvec3(mesh.positions[v]), glm::normalize(glm::dvec3(mesh.normals[v])), glm::dvec2(mesh.texcoords[v])};
}

namespace {

TriangleDerivatives<double> derivativesOf(const Mesh& mesh, std::size_t tri) {
  const CornerD a = cornerOf(mesh, tri, 0), b = cornerOf(mesh, tri, 1), c = cornerOf(mesh, tri, 2);
  return lengyelTriangle<double>(a.p, b.p, c.p, a.uv, b.uv, c.uv);
}

}  // namespace

std::string frameFlagNames(int flags) {
  static const char* names[] = {"uv-degenerate", "area-degenerate", "face-normal", "from-bitangent", "basis-from-normal", "unperturbed",
                                "from-tangent"};
  std::string s;
  for (int i = 0; i < 7; ++i)
    if (flags & (1 << i)) {
      if (!s.empty()) s += '+';
      s += names[i];
    }
  return s.empty() ? "none" : s;
}

std::vector<glm::vec4> cornerTangents(const Mesh& mesh, Formulation f, std::vector<glm::vec3>* normals, std::vector<int>* flags) {
  std::vector<glm::vec4> out(mesh.indices.size());
  if (normals) normals->assign(mesh.indices.size(), glm::vec3(0));
  if (flags) flags->assign(mesh.indices.size(), kFlagNone);
  for (std::size_t tri = 0; tri < mesh.triangleCount(); ++tri) {
    if (f == Formulation::kNaive) {
      const TriangleDerivatives<double> d = derivativesOf(mesh, tri);
      for (int c = 0; c < 3; ++c) {
        const glm::dvec3 n = cornerOf(mesh, tri, c).n;
        out[3 * tri + std::size_t(c)] = glm::vec4(lengyelTangent<double>(n, d.sdir, d.tdir));
        if (normals) (*normals)[3 * tri + std::size_t(c)] = glm::vec3(n);
      }
      continue;
    }
    robustTriangleCorners(mesh, tri, &out[3 * tri], normals ? &(*normals)[3 * tri] : nullptr, flags ? &(*flags)[3 * tri] : nullptr);
  }
  return out;
}

void robustTriangleCorners(const Mesh& mesh, std::size_t tri, glm::vec4* tangents, glm::vec3* normals, int* flags) {
  const auto raw = [&](int c) { return mesh.indices[3 * tri + std::size_t(c)]; };
  const RobustTriangle<double> rt = robustTriangle<double>(
      glm::dvec3(mesh.positions[raw(0)]), glm::dvec3(mesh.positions[raw(1)]), glm::dvec3(mesh.positions[raw(2)]),
      glm::dvec2(mesh.texcoords[raw(0)]), glm::dvec2(mesh.texcoords[raw(1)]), glm::dvec2(mesh.texcoords[raw(2)]));
  for (int c = 0; c < 3; ++c) {
    const RobustCorner<double> rc = robustTangent<double>(glm::dvec3(mesh.normals[raw(c)]), rt);
    tangents[c] = glm::vec4(rc.tangent);
    if (normals) normals[c] = glm::vec3(rc.normal);
    if (flags) flags[c] = rc.flags;
  }
}

std::vector<glm::vec4> smoothVertexTangents(const Mesh& mesh) {
  std::vector<glm::dvec3> tan1(mesh.vertexCount(), glm::dvec3(0)), tan2(mesh.vertexCount(), glm::dvec3(0));
  for (std::size_t tri = 0; tri < mesh.triangleCount(); ++tri) {
    const TriangleDerivatives<double> d = derivativesOf(mesh, tri);
    for (int c = 0; c < 3; ++c) {
      const std::uint32_t v = mesh.indices[3 * tri + std::size_t(c)];
      tan1[v] += d.sdir;
      tan2[v] += d.tdir;
    }
  }
  std::vector<glm::vec4> out(mesh.vertexCount());
  for (std::size_t v = 0; v < mesh.vertexCount(); ++v) {
    const glm::dvec3 n = glm::normalize(glm::dvec3(mesh.normals[v]));
    out[v] = glm::vec4(lengyelTangent<double>(n, tan1[v], tan2[v]));
  }
  return out;
}

double uvJacobianCondition(const Mesh& mesh, std::size_t tri) {
  const CornerD a = cornerOf(mesh, tri, 0), b = cornerOf(mesh, tri, 1), c = cornerOf(mesh, tri, 2);
  const double s1 = b.uv.x - a.uv.x, t1 = b.uv.y - a.uv.y, s2 = c.uv.x - a.uv.x, t2 = c.uv.y - a.uv.y;
  // Singular values of a 2x2 matrix: sigma_max * sigma_min = |det|,
  // sigma_max^2 + sigma_min^2 = ||J||_F^2.
  const double det = std::abs(s1 * t2 - s2 * t1);
  const double f2 = s1 * s1 + s2 * s2 + t1 * t1 + t2 * t2;
  if (det == 0.0) return INFINITY;
  const double disc = std::sqrt(std::max(0.0, f2 * f2 - 4 * det * det));
  const double smax = std::sqrt((f2 + disc) / 2), smin = det / smax;
  return smax / smin;
}

double angleDegrees(glm::dvec3 a, glm::dvec3 b) {
  // atan2 of |a x b| and a.b: accurate for small angles, unlike acos.
  return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b)) * 180.0 / std::numbers::pi;
}

ConventionDifference kilgardVersusLengyel(const Mesh& mesh) {
  ConventionDifference r;
  const std::size_t corners = mesh.indices.size();
  // The robust frames of both (the gs and gs-kilgard defaults): Lengyel's and Kilgard's
  // own frames wherever those are defined, and the same fallback frame elsewhere.
  for (std::size_t tri = 0; tri < mesh.triangleCount(); ++tri) {
    const CornerD k[3] = {cornerOf(mesh, tri, 0), cornerOf(mesh, tri, 1), cornerOf(mesh, tri, 2)};
    const RobustTriangle<double> rt = robustTriangle<double>(k[0].p, k[1].p, k[2].p, k[0].uv, k[1].uv, k[2].uv);
    for (int i = 0; i < 3; ++i) {
      const glm::dvec3 nIn(mesh.normals[mesh.indices[3 * tri + std::size_t(i)]]);
      const RobustCorner<double> rc = robustTangent<double>(nIn, rt);
      const FrameRows<double> l = lengyelFrame<double>(rc.normal, rc.tangent);
      const FrameRows<double> kf = robustKilgardFrame<double>(nIn, rt).rows;
      const double at = angleDegrees(l.t, kf.t), ab = angleDegrees(l.b, kf.b);
      r.maxTangentDeg = std::max(r.maxTangentDeg, at);
      r.maxBitangentDeg = std::max(r.maxBitangentDeg, ab);
      r.meanTangentDeg += at / double(corners);
      r.meanBitangentDeg += ab / double(corners);
    }
  }
  return r;
}

}  // namespace gsb
