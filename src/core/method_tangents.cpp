#include "core/method_tangents.h"

#include "core/mikktspace.h"
#include "core/tangent_frame.h"
#include "core/up_frame.h"

namespace gsb {

Result<MethodTangents> attributeTangents(const Method& method, const Mesh& mesh, Formulation formulation, const TorusParams* torus) {
  MethodTangents t;
  switch (method.upload) {
    case Upload::kCornerTangents:
      t.perCorner = true;
      t.tangents = cornerTangents(mesh, formulation, &t.normals, &t.flags);
      if (formulation == Formulation::kNaive) t.normals.clear();  // built around the vertex normal as stored
      return t;
    case Upload::kCornerUpTangents:
      t.perCorner = true;
      t.tangents = cornerUpTangents(mesh, &t.normals, &t.flags);
      return t;
    case Upload::kCornerMikkTangents: {
      t.perCorner = true;
      t.tangents.resize(mesh.indices.size());
      MikkWorkspace work;
      mikkTangents(mesh, t.tangents, work);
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
