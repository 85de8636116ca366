#include "check/frame_conditions.h"

#include <algorithm>
#include <cmath>
#include <map>

#include <gsbump/core/tangent_frame.h>

#include "verify/error_budget.h"

namespace gsb {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Adds one corner's difference against its triangle's frame budget.
void add(DrawCondition& c, double diff, double budget, std::size_t tri) {
  const double ratio = budget > 0 ? diff / budget : (diff > 0 ? INFINITY : 0.0);
  c.worst = std::max(c.worst, diff);
  if (!(ratio <= c.worstOverBudget)) c.worstOverBudget = ratio, c.worstTriangle = tri;
  if (!(diff <= budget)) c.holds = false;
}

// Both conditions over one mesh, corner by corner, in one pass over its triangles.
std::pair<DrawCondition, DrawCondition> meshConditions(const Mesh& m) {
  DrawCondition kilgard, smooth;
  const std::vector<glm::vec4> corner = cornerTangents(m), vertex = smoothVertexTangents(m);
  for (std::size_t tri = 0; tri < m.triangleCount(); ++tri) {
    const double budget = formulationFrameAngle(triangleBudget(m, tri), Formulation::kRobust);
    const CornerD k[3] = {cornerOf(m, tri, 0), cornerOf(m, tri, 1), cornerOf(m, tri, 2)};
    const RobustTriangle<double> rt = robustTriangle<double>(k[0].p, k[1].p, k[2].p, k[0].uv, k[1].uv, k[2].uv);
    for (int i = 0; i < 3; ++i) {
      const std::size_t c = 3 * tri + std::size_t(i);
      const glm::dvec3 nIn(m.normals[m.indices[c]]);
      const RobustCorner<double> rc = robustTangent<double>(nIn, rt);
      const FrameRows<double> l = lengyelFrame<double>(rc.normal, rc.tangent);
      const FrameRows<double> kf = robustKilgardFrame<double>(nIn, rt).rows;
      add(kilgard, std::max({glm::length(kf.t - l.t), glm::length(kf.b - l.b), glm::length(kf.n - l.n)}), budget, tri);
      const glm::vec4 a = corner[c], b = vertex[m.indices[c]];
      add(smooth, a.w != b.w ? kPi : angleDegrees(glm::dvec3(a), glm::dvec3(b)) * kPi / 180.0, budget, tri);
    }
  }
  return {kilgard, smooth};
}

}  // namespace

DrawConditions drawConditions(const Scene& surface) {
  std::map<int, std::pair<DrawCondition, DrawCondition>> byMesh;  // draws sharing a mesh share its result
  DrawConditions out;
  for (const Draw& d : surface.draws) {
    if (!d.bump) {  // every path draws it with the same flat frame: both hold
      out.kilgardIsLengyel.push_back({}), out.smoothIsCorner.push_back({});
      continue;
    }
    auto it = byMesh.find(d.mesh);
    if (it == byMesh.end()) it = byMesh.emplace(d.mesh, meshConditions(surface.meshes[std::size_t(d.mesh)])).first;
    out.kilgardIsLengyel.push_back(it->second.first), out.smoothIsCorner.push_back(it->second.second);
  }
  return out;
}

}  // namespace gsb
