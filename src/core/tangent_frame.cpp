#include <gsbump/core/tangent_frame.h>

#include <algorithm>
#include <cstring>
#include <numbers>

#include "core/view_checks.h"

namespace gsb {

CornerD cornerOf(const MeshView& view, std::size_t tri, int c) {
  const std::uint32_t v = view.index(3 * tri + std::size_t(c));
  return {glm::dvec3(view.position(v)), glm::normalize(glm::dvec3(view.normal(v))), glm::dvec2(view.texcoord(v))};
}

CornerD cornerOf(const Mesh& mesh, std::size_t tri, int c) { return cornerOf(viewOf(mesh), tri, c); }

namespace {

TriangleDerivatives<double> derivativesOf(const MeshView& view, std::size_t tri) {
  const CornerD a = cornerOf(view, tri, 0), b = cornerOf(view, tri, 1), c = cornerOf(view, tri, 2);
  return lengyelTriangle<double>(a.p, b.p, c.p, a.uv, b.uv, c.uv);
}

// cornerTangents on a view whose preconditions hold; out has 3 * triangleCount() entries,
// normals and flags (if not null) as many.
void cornerTangentsOf(const MeshView& view, Formulation f, glm::vec4* out, glm::vec3* normals, int* flags) {
  for (std::size_t tri = 0; tri < view.triangleCount(); ++tri) {
    if (f == Formulation::kNaive) {
      const TriangleDerivatives<double> d = derivativesOf(view, tri);
      for (int c = 0; c < 3; ++c) {
        const std::size_t k = 3 * tri + std::size_t(c);
        const glm::dvec3 n = cornerOf(view, tri, c).n;
        out[k] = glm::vec4(lengyelTangent<double>(n, d.sdir, d.tdir));
        if (normals) normals[k] = glm::vec3(n);
        if (flags) flags[k] = kFlagNone;
      }
      continue;
    }
    robustTriangleCorners(view, tri, &out[3 * tri], normals ? &normals[3 * tri] : nullptr, flags ? &flags[3 * tri] : nullptr);
  }
}

}  // namespace

std::string frameFlagNames(int flags) {
  std::string s;
  for (const FrameFlagName& f : kFrameFlagNames)
    if (flags & f.bit) {
      if (!s.empty()) s += '+';
      s += f.name;
    }
  return s.empty() ? "none" : s;
}

std::vector<glm::vec4> cornerTangents(const Mesh& mesh, Formulation f, std::vector<glm::vec3>* normals, std::vector<int>* flags) {
  std::vector<glm::vec4> out(mesh.indices.size());
  if (normals) normals->assign(mesh.indices.size(), glm::vec3(0));
  if (flags) flags->assign(mesh.indices.size(), kFlagNone);
  cornerTangentsOf(viewOf(mesh), f, out.data(), normals ? normals->data() : nullptr, flags ? flags->data() : nullptr);
  return out;
}

Status cornerTangents(const MeshView& view, std::span<glm::vec4> out, Formulation f, std::span<int> flags, std::span<glm::vec3> normals) {
  if (Status s = checkGeneratorArgs("cornerTangents", view, TangentsPer::kCorner, out.size(), flags.size(), normals.size()); !s) return s;
  cornerTangentsOf(view, f, out.data(), normals.empty() ? nullptr : normals.data(), flags.empty() ? nullptr : flags.data());
  return Status::ok();
}

void robustTriangleCorners(const Mesh& mesh, std::size_t tri, glm::vec4* tangents, glm::vec3* normals, int* flags) {
  robustTriangleCorners(viewOf(mesh), tri, tangents, normals, flags);
}

void robustTriangleCorners(const MeshView& view, std::size_t tri, glm::vec4* tangents, glm::vec3* normals, int* flags) {
  const std::uint32_t raw[3] = {view.index(3 * tri), view.index(3 * tri + 1), view.index(3 * tri + 2)};
  const RobustTriangle<double> rt = robustTriangle<double>(glm::dvec3(view.position(raw[0])), glm::dvec3(view.position(raw[1])),
                                                           glm::dvec3(view.position(raw[2])), glm::dvec2(view.texcoord(raw[0])),
                                                           glm::dvec2(view.texcoord(raw[1])), glm::dvec2(view.texcoord(raw[2])));
  for (int c = 0; c < 3; ++c) {
    const RobustCorner<double> rc = robustTangent<double>(glm::dvec3(view.normal(raw[c])), rt);
    tangents[c] = glm::vec4(rc.tangent);
    if (normals) normals[c] = glm::vec3(rc.normal);
    if (flags) flags[c] = rc.flags;
  }
}

namespace {

// Which vertices a smooth-tangent pass computes: slot(v) is 1 + v's index among them, or
// 0; vertex(i) is the i-th of them.
struct AllVertices {
  std::size_t slot(std::uint32_t v) const { return std::size_t(v) + 1; }
  std::uint32_t vertex(std::size_t i) const { return std::uint32_t(i); }
};
struct ListedVertices {
  const std::uint32_t* slotOf;
  const std::vector<std::uint32_t>* list;
  std::size_t slot(std::uint32_t v) const { return slotOf[v]; }
  std::uint32_t vertex(std::size_t i) const { return (*list)[i]; }
};

double norm1(glm::dvec3 v) { return std::abs(v.x) + std::abs(v.y) + std::abs(v.z); }

// smoothVertexTangents for `count` selected vertices (header: the fallback chain).
template <class Map>
void smoothTangentsImpl(const MeshView& view, std::size_t count, const Map& map, glm::vec4* out, int* flags, glm::vec3* normals) {
  // Per vertex: the sums of dP/ds and dP/dt and of their 1-norms, one cache line.
  struct Sums {
    glm::dvec3 s{0.0};
    double ls = 0;
    glm::dvec3 t{0.0};
    double lt = 0;
  };
  std::vector<Sums> acc(count);
  for (std::size_t tri = 0; tri < view.triangleCount(); ++tri) {
    const std::uint32_t k[3] = {view.index(3 * tri), view.index(3 * tri + 1), view.index(3 * tri + 2)};
    const std::size_t slots[3] = {map.slot(k[0]), map.slot(k[1]), map.slot(k[2])};
    if (!slots[0] && !slots[1] && !slots[2]) continue;
    const glm::dvec2 w0(view.texcoord(k[0])), w1(view.texcoord(k[1])), w2(view.texcoord(k[2]));
    if (uvDegenerate<double>(w0, w1, w2)) continue;
    const TriangleDerivatives<double> d = lengyelTriangle<double>(glm::dvec3(view.position(k[0])), glm::dvec3(view.position(k[1])),
                                                                  glm::dvec3(view.position(k[2])), w0, w1, w2);
    const double ls = norm1(d.sdir), lt = norm1(d.tdir);
    for (std::size_t slot : slots) {
      if (!slot) continue;
      Sums& a = acc[slot - 1];
      a.s += d.sdir;
      a.ls += ls;
      a.t += d.tdir;
      a.lt += lt;
    }
  }
  const double eps = kDegenerateEps, collapse2 = kCollapseEps * kCollapseEps;
  // A sum is usable when it did not cancel (to zero or nearly) relative to its terms
  // (1-norms: no square roots, and |sum|_1 <= sum of the terms' |.|_1).
  const auto usable = [&](glm::dvec3 sum, double len) { return norm1(sum) > eps * len; };
  const auto store = [&](std::uint32_t v, glm::dvec4 t, glm::dvec3 n, int f) {
    out[v] = glm::vec4(t);
    if (flags) flags[v] = f;
    if (normals) normals[v] = glm::vec3(n);
  };
  std::vector<std::size_t> redo;  // slots that need the fallback chain
  for (std::size_t i = 0; i < count; ++i) {
    const std::uint32_t v = map.vertex(i);
    const glm::vec3 nf = view.normal(v);
    // safeNormalize's test (largest component at least FLT_MIN, finite), without its work.
    const float m = std::max({std::abs(nf.x), std::abs(nf.y), std::abs(nf.z)});
    const Sums& a = acc[i];
    if (m >= kFloatMin && std::isfinite(m) && usable(a.s, a.ls)) {
      const glm::dvec3 n = glm::normalize(glm::dvec3(nf));  // as the classic code: bit-identical where it is well defined
      const glm::dvec3 tp = a.s - n * glm::dot(n, a.s);
      if (glm::dot(tp, tp) > collapse2 * glm::dot(a.s, a.s)) {
        // lengyelTangent(n, tan1, tan2), its projection computed once.
        const double w = glm::dot(glm::cross(n, a.s), a.t) < 0.0 ? -1.0 : 1.0;
        store(v, glm::dvec4(normalizeMirror<double>(tp), w), n, kFlagNone);
        continue;
      }
    }
    redo.push_back(i);
  }
  if (redo.empty()) return;
  // The fallback vertices only: the incident faces' normals and UV tests.
  std::vector<std::size_t> redoOf(count, 0);
  for (std::size_t r = 0; r < redo.size(); ++r) redoOf[redo[r]] = r + 1;
  std::vector<glm::dvec3> face(redo.size(), glm::dvec3(0));
  std::vector<std::size_t> incident(redo.size(), 0), degenerate(redo.size(), 0);
  for (std::size_t tri = 0; tri < view.triangleCount(); ++tri) {
    const std::uint32_t k[3] = {view.index(3 * tri), view.index(3 * tri + 1), view.index(3 * tri + 2)};
    std::size_t rs[3];
    for (int j = 0; j < 3; ++j) {
      const std::size_t slot = map.slot(k[j]);
      rs[j] = slot ? redoOf[slot - 1] : 0;
    }
    if (!rs[0] && !rs[1] && !rs[2]) continue;
    const CornerD a = cornerOf(view, tri, 0), b = cornerOf(view, tri, 1), c = cornerOf(view, tri, 2);
    const glm::dvec3 f = glm::cross(b.p - a.p, c.p - a.p);
    const bool deg = uvDegenerate<double>(a.uv, b.uv, c.uv);
    for (std::size_t r : rs) {
      if (!r) continue;
      face[r - 1] += f;
      ++incident[r - 1];
      degenerate[r - 1] += deg ? 1 : 0;
    }
  }
  for (std::size_t r = 0; r < redo.size(); ++r) {
    const std::size_t i = redo[r];
    const std::uint32_t v = map.vertex(i);
    const glm::dvec3 nIn(view.normal(v));
    int f = kFlagNone;
    glm::dvec3 n;
    if (safeNormalize<double>(nIn, n)) {
      n = glm::normalize(nIn);
    } else if (safeNormalize<double>(face[r], n)) {
      f |= kFlagFaceNormal;
    } else {
      store(v, glm::dvec4(1, 0, 0, 1), glm::dvec3(0, 0, 1), kFlagUnperturbed);
      continue;
    }
    const glm::dvec3 s = acc[i].s, t = acc[i].t;
    const bool sOk = usable(s, acc[i].ls);
    if (sOk) {
      const glm::dvec3 tp = s - n * glm::dot(n, s);
      if (glm::dot(tp, tp) > collapse2 * glm::dot(s, s)) {
        store(v, lengyelTangent<double>(n, s, t), n, f);
        continue;
      }
    }
    if (usable(t, acc[i].lt)) {
      const glm::dvec3 bp = t - n * glm::dot(n, t);
      if (glm::dot(bp, bp) > collapse2 * glm::dot(t, t)) {
        const double w = sOk && glm::dot(glm::cross(n, s), t) < 0 ? -1.0 : 1.0;
        store(v, glm::dvec4(glm::cross(normalizeMirror<double>(bp), n) * w, w), n, f | kFlagFromBitangent);
        continue;
      }
    }
    glm::dvec3 b1, b2;
    duffBasis<double>(n, b1, b2);
    if (incident[r] > 0 && degenerate[r] == incident[r]) f |= kFlagUvDegenerate;
    store(v, glm::dvec4(b1, 1.0), n, f | kFlagBasisFromNormal);
  }
}

}  // namespace

std::vector<glm::vec4> smoothVertexTangents(const Mesh& mesh, std::vector<int>* flags, std::vector<glm::vec3>* normals) {
  std::vector<glm::vec4> out(mesh.vertexCount());
  if (flags) flags->assign(mesh.vertexCount(), kFlagNone);
  if (normals) normals->assign(mesh.vertexCount(), glm::vec3(0));
  smoothTangentsImpl(viewOf(mesh), mesh.vertexCount(), AllVertices{}, out.data(), flags ? flags->data() : nullptr,
                     normals ? normals->data() : nullptr);
  return out;
}

Status smoothVertexTangents(const MeshView& view, std::span<glm::vec4> out, std::span<int> flags, std::span<glm::vec3> normals) {
  if (Status s = checkGeneratorArgs("smoothVertexTangents", view, TangentsPer::kVertex, out.size(), flags.size(), normals.size()); !s)
    return s;
  smoothTangentsImpl(view, view.vertexCount, AllVertices{}, out.data(), flags.empty() ? nullptr : flags.data(),
                     normals.empty() ? nullptr : normals.data());
  return Status::ok();
}

void smoothVertexTangentsOf(const Mesh& mesh, const std::vector<std::uint32_t>& vertices, std::uint32_t* slotScratch, glm::vec4* out,
                            int* flags, glm::vec3* normals) {
  smoothVertexTangentsOf(viewOf(mesh), vertices, slotScratch, out, flags, normals);
}

void smoothVertexTangentsOf(const MeshView& view, const std::vector<std::uint32_t>& vertices, std::uint32_t* slotScratch, glm::vec4* out,
                            int* flags, glm::vec3* normals) {
  std::memset(slotScratch, 0, sizeof(std::uint32_t) * view.vertexCount);
  for (std::size_t i = 0; i < vertices.size(); ++i) slotScratch[vertices[i]] = std::uint32_t(i + 1);
  smoothTangentsImpl(view, vertices.size(), ListedVertices{slotScratch, &vertices}, out, flags, normals);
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
      r.maxRowDifference = std::max({r.maxRowDifference, glm::length(kf.t - l.t), glm::length(kf.b - l.b), glm::length(kf.n - l.n)});
      r.maxTangentDeg = std::max(r.maxTangentDeg, at);
      r.maxBitangentDeg = std::max(r.maxBitangentDeg, ab);
      r.meanTangentDeg += at / double(corners);
      r.meanBitangentDeg += ab / double(corners);
    }
  }
  return r;
}

}  // namespace gsb
