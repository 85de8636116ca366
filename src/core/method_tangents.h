// gsbump core: the CPU tangents of an attribute method, chosen by its registry row's
// `upload` (core/path.h). The one place that maps an upload kind to its generator, for the
// renderer's vertex data, the bench's tangent error and the tangent export alike.
#pragma once

#include <vector>

#include "core/mesh.h"
#include "core/path.h"
#include "core/status.h"
#include "core/tangent_frame.h"
#include "core/torus.h"

namespace gsb {

struct MethodTangents {
  bool perCorner = false;           // 3 per triangle in index order (de-indexed), else one per vertex
  std::vector<glm::vec4> tangents;  // xyz, w = handedness
  std::vector<glm::vec3> normals;   // per corner: the unit normal each frame is built around; empty where
                                    // the frame is built around the vertex normal as stored (per vertex, naive)
  std::vector<int> flags;           // FrameFlag bits, one per tangent (empty for the analytic frame)
};

// kCornerTangents: cornerTangents (formulation as given); kVertexTangents:
// smoothVertexTangents; kAnalyticTangents: torusAnalyticTangents (torus required);
// kCornerUpTangents: cornerUpTangents; kCornerMikkTangents: mikkTangents (around the
// stored vertex normals, no flags). kIndexedNoTangent, or kAnalyticTangents without a
// torus, is kUsage naming the method.
Result<MethodTangents> attributeTangents(const Method& method, const Mesh& mesh, Formulation formulation, const TorusParams* torus);

}  // namespace gsb
