// The torus's analytic frame against finite differences and against its texture chart.
#include <gtest/gtest.h>

#include <gsbump/core/tangent_frame.h>
#include <gsbump/core/torus.h>

namespace gsb {
namespace {

TEST(Torus, DerivativesMatchCentralDifferences) {
  // Central differences have truncation error h^2/6 |P'''| ~ h^2/6 (2 pi)^3 |P'| relative,
  // 4e-9 for h = 1e-5, and rounding error eps/h ~ 2e-11: 1e-8 relative holds with margin.
  const TorusParams p;
  const double h = 1e-5;
  for (double s : {0.0, 0.13, 0.5, 0.77}) {
    for (double t : {0.0, 0.21, 0.5, 0.9}) {
      const glm::dvec3 fs = (torusPosition(p, s + h, t) - torusPosition(p, s - h, t)) / (2 * h);
      const glm::dvec3 ft = (torusPosition(p, s, t + h) - torusPosition(p, s, t - h)) / (2 * h);
      EXPECT_LT(glm::length(fs - torusDerivativeS(p, s, t)), 1e-8 * glm::length(fs)) << "s=" << s << " t=" << t;
      EXPECT_LT(glm::length(ft - torusDerivativeT(p, s, t)), 1e-8 * glm::length(ft)) << "s=" << s << " t=" << t;
      const glm::dvec3 n = glm::normalize(glm::cross(torusDerivativeS(p, s, t), torusDerivativeT(p, s, t)));
      EXPECT_LT(glm::length(n - torusNormal(p, s, t)), 1e-12) << "normal must be outward cross(dP/ds, dP/dt)";
    }
  }
}

TEST(Torus, CgTutorialChartIsMirrored) {
  // (u,v) = (-6s, 2t): differentiating with respect to the coordinates actually used
  // gives T = -dP/ds/|dP/ds| and handedness -1 everywhere.
  TorusParams p;
  p.uScale = -6;
  for (double s : {0.0, 0.3, 0.6}) {
    const AnalyticFrame f = torusFrame(p, s, 0.4);
    EXPECT_EQ(f.w, -1.0);
    EXPECT_LT(glm::length(f.t + glm::normalize(torusDerivativeS(p, s, 0.4))), 1e-12);
    EXPECT_LT(glm::length(f.b - f.w * glm::cross(f.n, f.t)), 1e-12);
  }
  p.uScale = 6;
  EXPECT_EQ(torusFrame(p, 0.3, 0.4).w, 1.0);
}

TEST(Torus, LengyelTrianglesApproachTheAnalyticFrame) {
  // Per-triangle frames are a first-order approximation: the corner tangent deviates
  // from the analytic one by at most about one facet angle (2*pi/tess).
  double previous = INFINITY;
  for (int tess : {16, 64}) {
    TorusParams p;
    p.tessS = 2 * tess, p.tessT = tess;
    const Mesh m = makeTorus(p);
    const std::vector<glm::vec4> corner = cornerTangents(m), analytic = torusAnalyticTangents(p);
    double worst = 0;
    for (std::size_t c = 0; c < m.indices.size(); ++c) {
      const glm::vec4 a = corner[c], b = analytic[m.indices[c]];
      ASSERT_EQ(a.w, -1.0f);
      ASSERT_EQ(b.w, -1.0f);
      worst = std::max(worst, angleDegrees(glm::dvec3(a), glm::dvec3(b)));
    }
    EXPECT_LT(worst, 360.0 / tess) << "tess " << tess;
    EXPECT_GT(worst, 0.0);
    // Approach: a finer torus deviates less.
    EXPECT_LT(worst, previous) << "tess " << tess;
    previous = worst;
  }
}

TEST(Torus, MeshCountsAndWinding) {
  TorusParams p;
  p.tessS = 8, p.tessT = 4;
  const Mesh m = makeTorus(p);
  EXPECT_EQ(m.vertexCount(), 9u * 5u);
  EXPECT_EQ(m.triangleCount(), 2u * 8u * 4u);
  for (std::size_t t = 0; t < m.triangleCount(); ++t) {
    const CornerD a = cornerOf(m, t, 0), b = cornerOf(m, t, 1), c = cornerOf(m, t, 2);
    EXPECT_GT(glm::dot(glm::cross(b.p - a.p, c.p - a.p), a.n + b.n + c.n), 0.0) << "triangle " << t << " is not CCW";
  }
}

}  // namespace
}  // namespace gsb
