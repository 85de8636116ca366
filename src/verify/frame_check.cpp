#include "verify/frame_check.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <gsbump/core/frame_kernel.h>
#include "verify/error_budget.h"
#include "verify/shading.h"

namespace gsb {

std::vector<ReferenceCorner> referenceCorners(const Scene& scene, const Draw& draw, FrameConvention convention, Formulation formulation) {
  const FrameKernel* kernel = frameKernelOf(convention);
  if (kernel == nullptr) unsupportedCombination("referenceCorners: no frame kernel for this convention");
  const Mesh& mesh = scene.meshes[std::size_t(draw.mesh)];
  const ObjectSpacePoints pts = objectSpacePoints(scene, draw);
  const int lights = int(scene.lights.size());
  std::vector<ReferenceCorner> out(mesh.indices.size());
  for (std::size_t tri = 0; tri < mesh.triangleCount(); ++tri) {
    const CornerD c[3] = {cornerOf(mesh, tri, 0), cornerOf(mesh, tri, 1), cornerOf(mesh, tri, 2)};
    // Mirrors tangent_setup.geom: the convention's kernel, once per triangle, then per corner.
    const KernelTriangle<double> kt = kernel->triangle<double>(formulation, c[0].p, c[1].p, c[2].p, c[0].uv, c[1].uv, c[2].uv);
    for (int i = 0; i < 3; ++i) {
      ReferenceCorner& r = out[3 * tri + std::size_t(i)];
      const glm::dvec3 stored(mesh.normals[mesh.indices[3 * tri + std::size_t(i)]]);
      FrameRows<double> f;
      if (!draw.bump) {  // drawn by the flat variant on every path, whatever the convention
        const FlatCorner<double> fc = flatFrame<double>(stored, glm::dvec3(mesh.normals[mesh.indices[3 * tri]]));
        f = lengyelFrame<double>(fc.normal, fc.tangent);
      } else {
        const KernelCorner<double> kc = kernel->corner<double>(stored, kt);
        f = kc.rows;
        r.flags = kc.flags;
      }
      r.t = f.t, r.b = f.b, r.n = f.n;
      const glm::dvec3 toEye = glm::dvec3(pts.eye) - c[i].p;
      r.viewTs = toTangentSpace(f, toEye);
      r.viewLength = glm::length(toEye);
      for (int k = 0; k < lights; ++k) {
        const glm::dvec3 toLight = glm::dvec3(pts.lights[std::size_t(k)]) - c[i].p;
        r.lightTs[std::size_t(k)] = toTangentSpace(f, toLight);
        r.lightLength[std::size_t(k)] = glm::length(toLight);
      }
    }
  }
  return out;
}

namespace {

bool finite(glm::vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

double handedness(glm::dvec3 t, glm::dvec3 b, glm::dvec3 n) { return glm::dot(glm::cross(t, b), n) < 0 ? -1.0 : 1.0; }

AngleStats stats(std::vector<double>& v) {
  AngleStats s;
  if (v.empty()) return s;
  for (double x : v) s.maxDeg = std::max(s.maxDeg, x), s.meanDeg += x / double(v.size());
  const std::size_t k = std::min(v.size() - 1, std::size_t(std::ceil(0.99 * double(v.size()))) - 1);
  std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(k), v.end());
  s.p99Deg = v[k];
  return s;
}

}  // namespace

FrameCheckReport checkFrames(const Scene& scene, FrameConvention convention, const std::vector<std::vector<CapturedCorner>>& captured,
                             Formulation formulation) {
  FrameCheckReport r;
  std::vector<double> at, ab, an, al, av;
  std::vector<WorstTriangle> tris;
  const int lights = int(scene.lights.size());
  for (std::size_t di = 0; di < scene.draws.size() && di < captured.size(); ++di) {
    const Draw& draw = scene.draws[di];
    if (!draw.bump) continue;  // drawn without tangent setup on every path
    const Mesh& mesh = scene.meshes[std::size_t(draw.mesh)];
    const std::vector<ReferenceCorner> ref = referenceCorners(scene, draw, convention, formulation);
    const std::vector<CapturedCorner>& cap = captured[di];
    if (cap.size() != ref.size()) {
      r.nonFinite += ref.size();
      r.firstFailure = "draw " + std::to_string(di) + ": captured " + std::to_string(cap.size()) + " corners, expected " +
                       std::to_string(ref.size());
      continue;
    }
    for (std::size_t tri = 0; tri < mesh.triangleCount(); ++tri) {
      const TriangleBudget tb = triangleBudget(mesh, tri, convention);
      WorstTriangle w{int(di), tri, 0, 0, tb.condition, tb.alpha};
      for (int c = 0; c < 3; ++c) {
        const std::size_t i = 3 * tri + std::size_t(c);
        const CapturedCorner& g = cap[i];
        const ReferenceCorner& e = ref[i];
        ++r.corners;
        bool ok = finite(g.t) && finite(g.b) && finite(g.n) && finite(g.viewTs);
        for (int k = 0; k < lights; ++k) ok = ok && finite(g.lightTs[std::size_t(k)]);
        if (!ok) {
          ++r.nonFinite;
          w.errorOverBudget = INFINITY;
          if (r.firstFailure.empty())
            r.firstFailure = "draw " + std::to_string(di) + " triangle " + std::to_string(tri) + " corner " + std::to_string(c) +
                             ": non-finite frame";
          continue;
        }
        if (g.flags != kFlagNone) {
          ++r.fallbackCorners[g.flags];
          if (r.fallbackTriangles.size() < 16 &&
              (r.fallbackTriangles.empty() || r.fallbackTriangles.back().triangle != tri || r.fallbackTriangles.back().draw != int(di)))
            r.fallbackTriangles.push_back({int(di), tri, g.flags});
        }
        if (g.flags != e.flags) {
          ++r.flagMismatches;
          if (r.firstFailure.empty())
            r.firstFailure = "draw " + std::to_string(di) + " triangle " + std::to_string(tri) + " corner " + std::to_string(c) +
                             ": gpu took " + frameFlagNames(g.flags) + ", cpu " + frameFlagNames(e.flags);
        }
        const glm::dvec3 t(g.t), b(g.b), n(g.n);
        const double fb = cornerFrameBudget(tb, e.flags, convention);
        if (!(fb < 2.0)) {  // no bound: two unit vectors differ by at most 2
          ++r.unbudgeted;
          continue;
        }
        if (handedness(t, b, n) != handedness(e.t, e.b, e.n)) ++r.handednessMismatches;
        const double angT = angleDegrees(t, e.t), angB = angleDegrees(b, e.b), angN = angleDegrees(n, e.n);
        at.push_back(angT), ab.push_back(angB), an.push_back(angN);
        av.push_back(angleDegrees(glm::dvec3(g.viewTs), e.viewTs));
        for (int k = 0; k < lights; ++k) al.push_back(angleDegrees(glm::dvec3(g.lightTs[std::size_t(k)]), e.lightTs[std::size_t(k)]));
        // Error over budget for each vector; the worst names the failure.
        const double vb = fb + (kDotUlps + 1) * kUnitRoundoff;
        struct Item {
          const char* what;
          double err, bound, deg;
        };
        std::vector<Item> items = {{"tangent", glm::length(t - e.t), fb, angT},
                                   {"bitangent", glm::length(b - e.b), fb, angB},
                                   {"normal", glm::length(n - e.n), fb, angN},
                                   {"view vector", glm::length(glm::dvec3(g.viewTs) - e.viewTs), vb * e.viewLength, av.back()}};
        for (int k = 0; k < lights; ++k)
          items.push_back({"light vector", glm::length(glm::dvec3(g.lightTs[std::size_t(k)]) - e.lightTs[std::size_t(k)]),
                           vb * e.lightLength[std::size_t(k)], al[al.size() - std::size_t(lights) + std::size_t(k)]});
        double cornerRatio = 0;
        const Item* worstItem = nullptr;
        for (const Item& it : items) {
          const double ratio = it.err / it.bound;
          if (ratio > cornerRatio) cornerRatio = ratio, worstItem = &it;
        }
        w.errorOverBudget = std::max(w.errorOverBudget, cornerRatio);
        w.tangentDeg = std::max(w.tangentDeg, angT);
        r.maxErrorOverBudget = std::max(r.maxErrorOverBudget, cornerRatio);
        if (cornerRatio > 1.0) {
          ++r.cornersOverBudget;
          if (r.firstFailure.empty() && worstItem) {
            char buf[256];
            std::snprintf(buf, sizeof buf, "draw %zu triangle %zu corner %d: %s off by %.3g (%.3f deg), budget %.3g", di, tri, c,
                          worstItem->what, worstItem->err, worstItem->deg, worstItem->bound);
            r.firstFailure = buf;
          }
        }
      }
      tris.push_back(w);
    }
  }
  r.tangent = stats(at), r.bitangent = stats(ab), r.normal = stats(an), r.light = stats(al), r.view = stats(av);
  const std::size_t keep = std::min<std::size_t>(5, tris.size());
  std::partial_sort(tris.begin(), tris.begin() + std::ptrdiff_t(keep), tris.end(),
                    [](const WorstTriangle& a, const WorstTriangle& b) { return a.errorOverBudget > b.errorOverBudget; });
  r.worst.assign(tris.begin(), tris.begin() + std::ptrdiff_t(keep));
  return r;
}

}  // namespace gsb
