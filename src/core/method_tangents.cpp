#include "core/method_tangents.h"

#include "core/fast_tangents.h"
#include "core/mikktspace.h"
#include "core/tangent_frame.h"
#include "core/up_frame.h"

namespace gsb {

void cornerNormalsOf(const Mesh& mesh, const std::vector<int>& flags, std::vector<glm::vec3>& normals) {
  // The normal robustTangent builds around: the vertex normal made unit by safeNormalize
  // in double (once per vertex, the same call the reference makes per corner), rounded to
  // float; the reference's own per-triangle code where a corner took the face normal or
  // no normal at all.
  std::vector<glm::vec3> unit(mesh.vertexCount(), glm::vec3(0));
  for (std::size_t v = 0; v < unit.size(); ++v) {
    glm::dvec3 n;
    if (safeNormalize<double>(glm::dvec3(mesh.normals[v]), n)) unit[v] = glm::vec3(n);
  }
  normals.resize(mesh.indices.size());
  for (std::size_t k = 0; k < mesh.indices.size(); ++k) normals[k] = unit[mesh.indices[k]];
  for (std::size_t tri = 0; tri < mesh.triangleCount(); ++tri) {
    const std::size_t k = 3 * tri;
    if (!((flags[k] | flags[k + 1] | flags[k + 2]) & (kFlagFaceNormal | kFlagUnperturbed))) continue;
    glm::vec4 t[3];
    robustTriangleCorners(mesh, tri, t, &normals[k], nullptr);
  }
}

Result<MethodTangents> attributeTangents(const Method& method, const Mesh& mesh, Formulation formulation, const TorusParams* torus,
                                         CornerNormals cornerNormals) {
  MethodTangents t;
  switch (method.upload) {
    case Upload::kCornerTangents:
      t.perCorner = true;
      if (formulation == Formulation::kNaive) {  // Lengyel as published: the double reference only
        t.tangents = cornerTangents(mesh, formulation, nullptr, &t.flags);
        return t;  // built around the vertex normal as stored
      }
      t.tangents.resize(mesh.indices.size());
      t.flags.resize(mesh.indices.size());
      fastCornerTangents(mesh, t.tangents, t.flags);
      if (cornerNormals == CornerNormals::kWanted) cornerNormalsOf(mesh, t.flags, t.normals);
      return t;
    case Upload::kCornerUpTangents:
      t.perCorner = true;
      t.tangents = cornerUpTangents(mesh, &t.normals, &t.flags);
      return t;
    case Upload::kCornerMikkTangents: {
      t.perCorner = true;
      t.tangents.resize(mesh.indices.size());
      std::vector<std::uint8_t> mikk(mesh.indices.size());
      MikkWorkspace work;
      mikkTangents(mesh, t.tangents, work, mikk);
      t.flags.resize(mikk.size());
      for (std::size_t k = 0; k < mikk.size(); ++k) t.flags[k] = (mikk[k] & kMikkDefault) ? kFlagMikkDefault : kFlagNone;
      return t;
    }
    case Upload::kVertexTangents: t.tangents = smoothVertexTangents(mesh, &t.flags); return t;
    case Upload::kAnalyticTangents:
      if (!torus) break;
      t.tangents = torusAnalyticTangents(*torus);
      return t;
    case Upload::kIndexedNoTangent: break;
  }
  return makeError(ErrorCode::kUsage, "method '" + std::string(method.name) + "' has no CPU tangents for this mesh");
}

}  // namespace gsb
