#include "check/comparison_reference.h"

#include <algorithm>
#include <cmath>

#include <gsbump/core/method_tangents.h>
#include <gsbump/core/mikktspace.h>

namespace gsb {
namespace {

constexpr int kNoDirection = kFlagBasisFromNormal | kFlagUnperturbed;

bool finite(glm::vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

std::vector<CornerFrame> capturedCorners(const std::vector<CapturedCorner>& g) {
  std::vector<CornerFrame> out(g.size());
  for (std::size_t c = 0; c < g.size(); ++c) {
    const bool ok = finite(g[c].t) && finite(g[c].b) && finite(g[c].n) && !(g[c].flags & kNoDirection);
    out[c] = {g[c].t, glm::dot(glm::cross(g[c].n, g[c].t), g[c].b) < 0 ? -1.0f : 1.0f, ok};
  }
  return out;
}

std::vector<CornerFrame> mikkCorners(const Mesh& m) {
  std::vector<std::uint8_t> flags;
  const std::vector<glm::vec4> t = mikkTangents(m, &flags);
  std::vector<CornerFrame> out(t.size());
  for (std::size_t c = 0; c < t.size(); ++c)
    out[c] = {glm::vec3(t[c]), t[c].w < 0 ? -1.0f : 1.0f, finite(glm::vec3(t[c])) && !(flags[c] & kMikkDefault)};
  return out;
}

std::vector<CornerFrame> generatedCorners(const Method& method, const Mesh& m, Formulation formulation, const TorusParams* torus) {
  if (method.upload == Upload::kCornerMikkTangents) return mikkCorners(m);  // with its default-frame flags
  Result<MethodTangents> t = attributeTangents(method, m, formulation, torus);
  if (!t.isOk()) unsupportedCombination("compare: no corner frames for " + std::string(method.name) + ": " + t.status().message);
  std::vector<CornerFrame> out(m.indices.size());
  for (std::size_t c = 0; c < m.indices.size(); ++c) {
    const std::size_t k = t->perCorner ? c : m.indices[c];
    const glm::vec4 v = t->tangents[k];
    const bool ok = finite(glm::vec3(v)) && !(k < t->flags.size() && (t->flags[k] & kNoDirection));
    out[c] = {glm::vec3(v), v.w < 0 ? -1.0f : 1.0f, ok};
  }
  return out;
}

}  // namespace

MethodCorners methodCorners(const Method& m, const Scene& surface, Formulation formulation,
                            const std::vector<std::vector<CapturedCorner>>* captured, const Scene& scene) {
  if (!hasCornerFrames(m)) unsupportedCombination("compare: method " + std::string(m.name) + " has no corner frames");
  MethodCorners out(surface.draws.size());
  for (std::size_t d = 0; d < surface.draws.size(); ++d) {
    const Draw& draw = surface.draws[d];
    if (!draw.bump) continue;
    const Mesh& mesh = surface.meshes[std::size_t(draw.mesh)];
    if (m.capture) {
      if (!captured || d >= captured->size()) unsupportedCombination("compare: " + std::string(m.name) + "'s frames were not captured");
      out[d] = capturedCorners((*captured)[d]);
    } else if (m.upload == Upload::kCarriedMikkTangents && d < scene.draws.size()) {
      const Draw& sd = scene.draws[d];
      const MethodTangents t = carriedMikkTangents(scene.meshes[std::size_t(sd.mesh)], deformerOf(scene, sd), sd.pose.get(), sd.placement);
      // As the vertex stage takes them: made orthogonal to the deformed normal (lengyelFrame).
      const Mesh& posed = surface.meshes[std::size_t(draw.mesh)];
      out[d].resize(t.tangents.size());
      for (std::size_t c = 0; c < t.tangents.size(); ++c) {
        const glm::vec4 v = t.tangents[c];
        const glm::dvec3 n = glm::normalize(glm::dvec3(posed.normals[posed.indices[c]]));
        const glm::vec3 along(glm::dvec3(v) - n * glm::dot(n, glm::dvec3(v)));
        out[d][c] = {along, v.w < 0 ? -1.0f : 1.0f, finite(along) && glm::length(along) > 0 && !(t.flags[c] & kFlagMikkDefault)};
      }
    } else {
      // The analytic frame is the torus's, mesh 0's (Scene::torus).
      const TorusParams* torus = surface.torus && draw.mesh == 0 ? &*surface.torus : nullptr;
      out[d] = generatedCorners(m, mesh, formulation, torus);
    }
  }
  return out;
}

CornerAgreement compareCorners(const MethodCorners& a, const MethodCorners& ref) {
  CornerAgreement r;
  std::vector<double> angles;
  for (std::size_t d = 0; d < a.size() && d < ref.size(); ++d) {
    const std::size_t n = std::min(a[d].size(), ref[d].size());
    r.corners += n;
    for (std::size_t c = 0; c < n; ++c) {
      const CornerFrame &x = a[d][c], &y = ref[d][c];
      if (!x.direction || !y.direction) {
        ++r.noDirection;
        continue;
      }
      ++r.compared;
      if (x.w != y.w) ++r.otherSign;
      angles.push_back(angleDegrees(glm::dvec3(x.t), glm::dvec3(y.t)));
    }
  }
  if (angles.empty()) return r;
  std::sort(angles.begin(), angles.end());
  const auto at = [&](double q) { return angles[std::min(angles.size() - 1, std::size_t(q * double(angles.size())))]; };
  r.medianDeg = at(0.5), r.p99Deg = at(0.99), r.maxDeg = angles.back();
  return r;
}

}  // namespace gsb
