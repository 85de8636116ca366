#include "check/authored_check.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <gsbump/core/tangent_frame.h>

namespace gsb {
namespace {

// The authored tangent as gs/cpu would see it: orthonormalised against the vertex normal.
glm::dvec3 orthonormal(glm::dvec3 t, glm::dvec3 n) {
  const double nl = glm::length(n);
  if (nl > 0) n /= nl;
  t -= n * glm::dot(n, t);
  const double l = glm::length(t);
  return l > 0 ? t / l : glm::dvec3(0.0);
}

double angleDeg(glm::dvec3 a, glm::dvec3 b) {
  const double la = glm::length(a), lb = glm::length(b);
  if (!(la > 0) || !(lb > 0)) return 180.0;
  return std::acos(std::clamp(glm::dot(a, b) / (la * lb), -1.0, 1.0)) * 180.0 / 3.14159265358979323846;
}

struct Accumulator {
  std::vector<double> angles;
  AuthoredComparison c;
  void add(double deg, bool sameHand, bool flagged) {
    angles.push_back(deg);
    if (flagged) ++c.flaggedCorners;
    else if (!sameHand) ++c.handednessMismatches;
  }
  AuthoredComparison finish() {
    c.corners = angles.size();
    if (!angles.empty()) {
      double sum = 0;
      for (double a : angles) sum += a, c.maxDeg = std::max(c.maxDeg, a);
      c.meanDeg = sum / double(angles.size());
      std::sort(angles.begin(), angles.end());
      c.p95Deg = angles[std::min(angles.size() - 1, std::size_t(0.95 * double(angles.size())))];
    }
    return c;
  }
};

constexpr int kUvFallback = kFlagUvDegenerate | kFlagAreaDegenerate;

}  // namespace

Result<std::vector<AuthoredComparison>> compareWithAuthored(Renderer& renderer, const Scene& scene, const io::LoadedAsset& asset,
                                                            Formulation formulation) {
  // sceneFromAsset makes one draw per instance, in instancesOf's order.
  const std::vector<io::LoadedInstance> instances = io::instancesOf(asset);
  if (scene.draws.size() != instances.size()) return makeError(ErrorCode::kInternal, "authored tangents: draws and instances differ");
  auto captured = renderer.captureFrames(scene, Path::kGs, {Fault::kNone, formulation});
  if (!captured.isOk()) return captured.status();
  Accumulator cpu, gs;
  cpu.c.method = "cpu", gs.c.method = "gs";
  for (std::size_t p = 0; p < scene.draws.size(); ++p) {
    const Draw& draw = scene.draws[p];
    const io::LoadedPart& part = asset.parts[std::size_t(instances[p].part)];
    if (!part.tangents || !draw.bump) continue;
    // The file's tangents placed as the frames are: xyz by the placement's 3x3 (a
    // tangent is a vector along the surface), w mirrored with it.
    Mesh scratch;
    const Mesh& m = surfaceMesh(scene, draw, scratch);
    const glm::dmat3 linear(glm::dmat4(draw.placement));
    const float mirror = glm::determinant(linear) < 0 ? -1.0f : 1.0f;
    std::vector<int> flags;
    const std::vector<glm::vec4> corner = cornerTangents(m, formulation, nullptr, &flags);
    const std::vector<CapturedCorner>& g = captured.value()[p];
    for (std::size_t c = 0; c < m.indices.size(); ++c) {
      const std::uint32_t v = m.indices[c];
      const glm::vec4 file = (*part.tangents)[v];
      const glm::vec4 a(glm::vec3(linear * glm::dvec3(file)), file.w * mirror);
      const glm::dvec3 ref = orthonormal(glm::dvec3(a), glm::dvec3(m.normals[v]));
      const bool flagged = flags.size() > c && (flags[c] & kUvFallback);
      cpu.add(angleDeg(glm::dvec3(corner[c]), ref), corner[c].w == a.w, flagged);
      if (c < g.size()) {
        const float w = glm::dot(glm::cross(g[c].n, g[c].t), g[c].b) < 0 ? -1.0f : 1.0f;
        gs.add(angleDeg(glm::dvec3(g[c].t), ref), w == a.w, (g[c].flags & kUvFallback) != 0);
      }
    }
  }
  return std::vector<AuthoredComparison>{cpu.finish(), gs.finish()};
}

std::string authoredLine(const AuthoredComparison& c) {
  char b[256];
  std::snprintf(b, sizeof b,
                "authored:%-4s vs file tangents: max %.3g mean %.3g p95 %.3g deg over %zu corners; handedness mismatches %zu (%zu "
                "UV-fallback corners left out)",
                c.method.c_str(), c.maxDeg, c.meanDeg, c.p95Deg, c.corners, c.handednessMismatches, c.flaggedCorners);
  return b;
}

}  // namespace gsb
