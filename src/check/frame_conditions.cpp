#include "check/frame_conditions.h"

#include <algorithm>
#include <cmath>
#include <map>

#include <gsbump/core/tangent_frame.h>
#include "verify/error_budget.h"

namespace gsb {
namespace {

constexpr double kPi = 3.14159265358979323846;

// `difference(mesh, tri, corner)` of every corner against its triangle's frame budget;
// draws sharing a mesh share the result.
template <class Difference>
std::vector<DrawCondition> perDraw(const Scene& surface, Difference difference) {
  std::map<int, DrawCondition> byMesh;
  std::vector<DrawCondition> out;
  for (const Draw& d : surface.draws) {
    if (!d.bump) {
      out.push_back({});
      continue;
    }
    auto it = byMesh.find(d.mesh);
    if (it == byMesh.end()) {
      const Mesh& m = surface.meshes[std::size_t(d.mesh)];
      DrawCondition c;
      std::vector<double> corner;
      for (std::size_t tri = 0; tri < m.triangleCount(); ++tri) {
        const double budget = formulationFrameAngle(triangleBudget(m, tri), Formulation::kRobust);
        for (int k = 0; k < 3; ++k) {
          const double diff = difference(m, tri, k);
          const double ratio = budget > 0 ? diff / budget : (diff > 0 ? INFINITY : 0.0);
          c.worst = std::max(c.worst, diff);
          if (!(ratio <= c.worstOverBudget)) c.worstOverBudget = ratio, c.worstTriangle = tri;
          if (!(diff <= budget)) c.holds = false;
        }
      }
      it = byMesh.emplace(d.mesh, c).first;
    }
    out.push_back(it->second);
  }
  return out;
}

}  // namespace

std::vector<DrawCondition> kilgardIsLengyel(const Scene& surface) {
  return perDraw(surface, [](const Mesh& m, std::size_t tri, int i) {
    const CornerD k[3] = {cornerOf(m, tri, 0), cornerOf(m, tri, 1), cornerOf(m, tri, 2)};
    const RobustTriangle<double> rt = robustTriangle<double>(k[0].p, k[1].p, k[2].p, k[0].uv, k[1].uv, k[2].uv);
    const glm::dvec3 nIn(m.normals[m.indices[3 * tri + std::size_t(i)]]);
    const RobustCorner<double> rc = robustTangent<double>(nIn, rt);
    const FrameRows<double> l = lengyelFrame<double>(rc.normal, rc.tangent);
    const FrameRows<double> kf = robustKilgardFrame<double>(nIn, rt).rows;
    return std::max({glm::length(kf.t - l.t), glm::length(kf.b - l.b), glm::length(kf.n - l.n)});
  });
}

std::vector<DrawCondition> smoothIsCorner(const Scene& surface) {
  std::map<int, std::pair<std::vector<glm::vec4>, std::vector<glm::vec4>>> tangents;  // per mesh: corner, smooth
  for (const Draw& d : surface.draws)
    if (d.bump && !tangents.count(d.mesh)) {
      const Mesh& m = surface.meshes[std::size_t(d.mesh)];
      tangents[d.mesh] = {cornerTangents(m), smoothVertexTangents(m)};
    }
  const Mesh* current = nullptr;
  const std::pair<std::vector<glm::vec4>, std::vector<glm::vec4>>* t = nullptr;
  return perDraw(surface, [&](const Mesh& m, std::size_t tri, int k) {
    if (&m != current) {
      current = &m;
      for (const auto& [mesh, v] : tangents)
        if (&surface.meshes[std::size_t(mesh)] == &m) t = &v;
    }
    const std::size_t c = 3 * tri + std::size_t(k);
    const glm::vec4 a = t->first[c], b = t->second[m.indices[c]];
    return a.w != b.w ? kPi : angleDegrees(glm::dvec3(a), glm::dvec3(b)) * kPi / 180.0;
  });
}

}  // namespace gsb
