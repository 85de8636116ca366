#include "verify/error_budget.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_inverse.hpp>

#include <gsbump/core/fast_tangents.h>
#include <gsbump/core/frame_kernel.h>
#include <gsbump/core/tangent_frame.h>
#include <gsbump/core/up_frame.h>

namespace gsb {
namespace {

double cancellation(double a, glm::dvec3 x, double b, glm::dvec3 y) {
  // Ratio of (|a||x| + |b||y|) to |a*x - b*y|.
  const double num = std::abs(a) * glm::length(x) + std::abs(b) * glm::length(y);
  const double den = glm::length(a * x - b * y);
  return den > 0 ? num / den : INFINITY;
}

// Closest point of triangle (a,b,c) to p (Ericson, Real-Time Collision Detection 5.1.5).
glm::dvec3 closestOnTriangle(glm::dvec3 p, glm::dvec3 a, glm::dvec3 b, glm::dvec3 c) {
  const glm::dvec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const glm::dvec3 bp = p - b;
  const double d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + ab * (d1 / (d1 - d3));
  const glm::dvec3 cp = p - c;
  const double d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + ac * (d2 / (d2 - d6));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  const double denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

// How much longer a corner's tangent-space vector to `point` can be than the
// interpolated one at any pixel of the triangle: max_i |point - P_i| over a lower bound
// of the interpolated length. Interpolating an affine function is exact, so with one
// frame per triangle the interpolated vector is point - P(b), at least the distance from
// the point to the triangle. Corner frames that differ (smooth normals) rotate the
// corner vectors apart by at most `spread` radians, which shortens the sum by at most
// spread * max_i |point - P_i|.
double lengthRatio(const CornerD c[3], glm::dvec3 point) {
  const double dist = glm::length(point - closestOnTriangle(point, c[0].p, c[1].p, c[2].p));
  double longest = 0, spread = 0;
  for (int i = 0; i < 3; ++i) {
    longest = std::max(longest, glm::length(point - c[i].p));
    for (int j = 0; j < i; ++j) spread = std::max(spread, 2.0 * angleDegrees(c[i].n, c[j].n) * 3.14159265358979323846 / 180.0);
  }
  const double shortest = dist - spread * longest;
  return shortest > 0 ? longest / shortest : INFINITY;
}

}  // namespace

TriangleBudget triangleBudget(const Mesh& mesh, std::size_t tri, FrameConvention convention) {
  const CornerD c[3] = {cornerOf(mesh, tri, 0), cornerOf(mesh, tri, 1), cornerOf(mesh, tri, 2)};
  const glm::dvec3 e1 = c[1].p - c[0].p, e2 = c[2].p - c[0].p;
  const double s1 = c[1].uv.x - c[0].uv.x, t1 = c[1].uv.y - c[0].uv.y;
  const double s2 = c[2].uv.x - c[0].uv.x, t2 = c[2].uv.y - c[0].uv.y;
  TriangleBudget b;
  b.alpha = std::max(cancellation(t2, e1, t1, e2), cancellation(s1, e2, s2, e1));
  const TriangleDerivatives<double> d = lengyelTriangle<double>(c[0].p, c[1].p, c[2].p, c[0].uv, c[1].uv, c[2].uv);
  // Gram-Schmidt (Lengyel) and the cross products with N (Kilgard) amplify a direction
  // error by 1/sin of the angle between dP/ds or dP/dt and the corner normal.
  const glm::dvec3 sHat = glm::normalize(d.sdir), tHat = glm::normalize(d.tdir);
  b.sinGs = 1;
  for (const CornerD& k : c) {
    b.sinS = std::min(b.sinS, glm::length(glm::cross(sHat, k.n)));
    b.sinT = std::min(b.sinT, glm::length(glm::cross(tHat, k.n)));
  }
  b.sinGs = std::min(b.sinS, b.sinT);
  const double det = s1 * t2 - s2 * t1;
  b.detRelError = det == 0.0 ? INFINITY : kUnitRoundoff * (3.0 * (std::abs(s1 * t2) + std::abs(s2 * t1)) / std::abs(det) + 1.0);
  b.frameAngle = b.detRelError >= 1.0 ? 3.14159265358979323846 : kUnitRoundoff * ((3 * b.alpha + kFrameOps) / b.sinGs + kCpuFrameUlps);
  b.condition = uvJacobianCondition(mesh, tri);
  {
    const RobustTriangle<double> rt = robustTriangle<double>(c[0].p, c[1].p, c[2].p, c[0].uv, c[1].uv, c[2].uv);
    b.fallback = (rt.flags & (kFlagUvDegenerate | kFlagAreaDegenerate)) != 0;
    b.fallbackAngle = kFallbackUlps * kUnitRoundoff;
  }
  conventionBudgetOf(convention).refine(b, mesh, tri);
  return b;
}

double pairFrameAngle(const TriangleBudget& tb) {
  return tb.frameAngle >= 3.14159265358979323846 ? tb.frameAngle : tb.frameAngle + tb.cpuGenerator;
}

double formulationFrameAngle(const TriangleBudget& tb, Formulation formulation) {
  return formulation == Formulation::kRobust && tb.fallback ? tb.fallbackAngle : tb.frameAngle;
}

double pairFrameAngle(const TriangleBudget& tb, Formulation formulation) {
  const double a = formulationFrameAngle(tb, formulation);
  return a >= 3.14159265358979323846 ? a : a + tb.cpuGenerator;
}

double cornerFrameBudget(const TriangleBudget& tb, int flags, FrameConvention convention) {
  if (flags & (kFlagBasisFromNormal | kFlagUnperturbed)) return kFallbackUlps * kUnitRoundoff;
  return conventionBudgetOf(convention).corner(tb, flags);
}

namespace {

// Lengyel's convention: the cpu path's generator term, and a corner's own sine (T from dP/ds,
// or B from dP/dt where it fell back to the bitangent).
void refineLengyel(TriangleBudget& b, const Mesh& mesh, std::size_t tri) {
  glm::vec4 tangents[3];
  int flags[3];
  robustTriangleCorners(mesh, tri, tangents, nullptr, flags);
  if ((flags[0] | flags[1] | flags[2]) == kFlagNone)
    for (int k = 0; k < 3; ++k) b.cpuGenerator = std::max(b.cpuGenerator, fastCornerTangentBound(mesh, tri, k));
}
double cornerLengyel(const TriangleBudget& tb, int flags) {
  if (tb.detRelError >= 1.0) return tb.frameAngle;
  const double sine = (flags & kFlagFromBitangent) ? tb.sinT : tb.sinS;
  return kUnitRoundoff * ((3 * tb.alpha + kFrameOps) / sine + kCpuFrameUlps);
}

// Kilgard's convention: both directions matter, the triangle's frameAngle for every corner. The
// same common terms stand for the conventions without a frame kernel (analytic, derivative),
// whose budgets other code derives (they build no frame from a triangle).
void refineNone(TriangleBudget&, const Mesh&, std::size_t) {}
double cornerTriangleAngle(const TriangleBudget& tb, int) { return tb.frameAngle; }

// The up convention: dtheta_up from the smallest sine between the axis and a corner normal,
// for the frame and for the fallback (w is +1 by rule there, not det's sign).
void refineUp(TriangleBudget& b, const Mesh& mesh, std::size_t tri) {
  const CornerD c[3] = {cornerOf(mesh, tri, 0), cornerOf(mesh, tri, 1), cornerOf(mesh, tri, 2)};
  const glm::dvec3 e1 = c[1].p - c[0].p, e2 = c[2].p - c[0].p;
  for (const CornerD& k : c) {
    // The normal robustNormal builds around: the vertex normal, else the face normal
    // (neither: the identity frame, whose budget is kFallbackUlps).
    const glm::dvec3 nk = glm::dot(k.n, k.n) > 0 ? k.n : glm::cross(e1, e2);
    const double n2 = glm::dot(nk, nk);
    if (!(n2 > 0)) continue;
    const glm::dvec3 n = nk / std::sqrt(n2);
    const glm::dvec3 up(kUpAxis[0], kUpAxis[1], kUpAxis[2]), second(kUpSecondAxis[0], kUpSecondAxis[1], kUpSecondAxis[2]);
    const double s = glm::length(glm::cross(up, n));
    b.sinUp = std::min(b.sinUp, s > kCollapseEps ? s : glm::length(glm::cross(second, n)));
  }
  const double upAngle = kUnitRoundoff * (kUpNormalUlps / b.sinUp + kUpFrameOps + kCpuFrameUlps);
  if (b.detRelError < 1.0) b.frameAngle = upAngle;
  b.fallbackAngle = upAngle;
}
double cornerUp(const TriangleBudget& tb, int flags) {
  return (flags & (kFlagUvDegenerate | kFlagAreaDegenerate)) ? tb.fallbackAngle : tb.frameAngle;
}

constexpr std::array<ConventionBudget, 3> kConventionBudgets = {{
    {FrameConvention::kLengyel, &refineLengyel, &cornerLengyel},
    {FrameConvention::kKilgard, &refineNone, &cornerTriangleAngle},
    {FrameConvention::kUp, &refineUp, &cornerUp},
}};
static_assert(kConventionBudgets.size() == kFrameKernels.size(), "every frame kernel (core/frame_kernel.h) needs its budget row");

}  // namespace

const ConventionBudget& conventionBudgetOf(FrameConvention c) {
  static constexpr ConventionBudget kCommonOnly{FrameConvention::kAnalytic, &refineNone, &cornerTriangleAngle};
  for (const ConventionBudget& r : kConventionBudgets)
    if (r.convention == c) return r;
  return kCommonOnly;
}

TriangleShadingBudget triangleShadingBudget(const Scene& scene, const Draw& draw, std::size_t tri, FrameConvention convention) {
  const Mesh& mesh = scene.meshes[std::size_t(draw.mesh)];
  const Material& mat = scene.materials[std::size_t(draw.material)];
  const glm::dmat4 toObject = glm::inverse(glm::dmat4(draw.model));
  const bool specular = (scene.features & kFeatureSpecular) != 0;
  const double spec = specular ? std::max({mat.specular.r, mat.specular.g, mat.specular.b}) : 0.0;
  const double p = specular ? double(mat.shininess) : 0.0;
  TriangleShadingBudget b;
  b.frame = triangleBudget(mesh, tri, convention);
  // Without bump mapping every path shades the normal alone, in a frame made from it by
  // the fixed rule of the fallback (no texcoords enter).
  if (!draw.bump) b.frame = TriangleBudget{.frameAngle = kFallbackUlps * kUnitRoundoff};
  b.gainLight = 1.0 + spec + spec * p;
  b.gainView = spec * p;
  const CornerD c[3] = {cornerOf(mesh, tri, 0), cornerOf(mesh, tri, 1), cornerOf(mesh, tri, 2)};
  const double base = pairFrameAngle(b.frame) + (kDotUlps + kInterpUlps) * kUnitRoundoff;
  b.vectorError = base;
  const glm::dvec3 eye = glm::dvec3(toObject * glm::dvec4(glm::dvec3(scene.camera.eye), 1.0));
  b.epsView = base * lengthRatio(c, eye);
  double channel = 0;
  for (std::size_t k = 0; k < scene.lights.size(); ++k) {
    const Light& light = scene.lights[k];
    const glm::dvec3 lp = glm::dvec3(toObject * glm::dvec4(glm::dvec3(light.position), 1.0));
    b.epsLight[k] = base * lengthRatio(c, lp);
    const double lc = std::max({light.color.r, light.color.g, light.color.b});
    // d(shade)/dl <= base + spec + spec*p and d(shade)/dv <= spec*p (docs/equivalence.md);
    // the factor 2 is the normalisation of l and v.
    channel += lc * 2.0 * (b.epsLight[k] * b.gainLight + b.epsView * b.gainView);
    // Two independent pow evaluations (one per path), at x = 1 where log2's error counts most.
    if (specular) channel += lc * 2.0 * spec * powRelativeError(1.0, p);
  }
  b.channelTolerance = channel + 2.0 * kShadeUlps * kUnitRoundoff;
  return b;
}

double screenSliverFactor(const glm::dvec4 clip[3], int width, int height) {
  glm::dvec2 p[3];
  for (int i = 0; i < 3; ++i) {
    if (!(clip[i].w > 0)) return INFINITY;
    p[i] = glm::dvec2((clip[i].x / clip[i].w + 1) * 0.5 * width, (clip[i].y / clip[i].w + 1) * 0.5 * height);
  }
  const glm::dvec2 a = p[1] - p[0], b = p[2] - p[0], c = p[2] - p[1];
  const double area2 = std::abs(a.x * b.y - a.y * b.x);
  const double longest2 = std::max({glm::dot(a, a), glm::dot(b, b), glm::dot(c, c)});
  return area2 > 0 ? std::max(1.0, longest2 / area2) : INFINITY;
}

double powRelativeError(double x, double y) {
  const double e = std::abs(y * std::log2(std::max(x, 1e-300)));
  return std::log(2.0) * y * kLog2AbsError + (3.0 + 2.0 * e) * kUnitRoundoff;
}

double pixelShadingBound(const PixelInputs& in, const PixelPerturbation& d) {
  // Products of perturbed unit vectors: |a'.b' - a.b| <= da + db + da*db.
  const auto dotErr = [](double a, double b) { return a + b + a * b; };
  double total = d.base * in.ambient;
  for (int k = 0; k < in.lights; ++k) {
    const std::size_t i = std::size_t(k);
    const double nl = std::max(glm::dot(in.n, in.l[i]), 0.0);
    const double dNl = dotErr(d.n, d.l[i]);
    double p = 0, dP = 0;
    if (in.specular > 0) {
      const glm::dvec3 sum = in.l[i] + in.v;
      const double len = glm::length(sum);
      const double dH = len > 0 ? std::min(2.0, 2.0 * (d.l[i] + d.v) / len) : 2.0;
      const double nh = len > 0 ? std::max(glm::dot(in.n, sum / len), 0.0) : 0.0;
      const double dNh = dotErr(d.n, dH);
      const double x = std::min(1.0, nh + dNh);  // the largest n.h inside the perturbation
      p = std::pow(nh, in.shininess);
      // Mean value theorem on x^p: |dP| <= p * x^(p-1) * dNh (p >= 1), never more than 1.
      dP = std::min(1.0, in.shininess * std::pow(x, in.shininess - 1.0) * dNh);
    }
    // |nl' * t' - nl * t| <= dNl * |t'| + nl * |t' - t|, t = base + s * P.
    const double t = in.base + in.specular * p, dT = d.base + in.specular * dP;
    // Each GPU evaluation of pow may be off by its own allowed error (at the largest x).
    const double powErr = in.specular > 0 ? in.powEvaluations * in.specular * std::min(1.0, p + dP) *
                                                powRelativeError(std::max(p, 1e-300), in.shininess)
                                          : 0.0;
    total += in.lightColor[i] * (dNl * (t + dT) + nl * (dT + powErr) + dNl * powErr);
  }
  return total;
}

SceneBudget sceneBudget(const Scene& scene, FrameConvention convention) {
  SceneBudget out;
  for (const Draw& draw : scene.draws) {
    const Mesh& mesh = scene.meshes[std::size_t(draw.mesh)];
    for (std::size_t tri = 0; tri < mesh.triangleCount(); ++tri) {
      const TriangleShadingBudget tb = triangleShadingBudget(scene, draw, tri, convention);
      out.maxFrameAngle = std::max(out.maxFrameAngle, tb.frame.frameAngle);
      out.channelTolerance = std::max(out.channelTolerance, tb.channelTolerance);
    }
  }
  return out;
}

}  // namespace gsb
