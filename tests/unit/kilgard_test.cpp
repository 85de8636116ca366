// Kilgard's gradient frame against Lengyel's: equal on orthogonal UVs, apart by the shear angle otherwise.
#include <gtest/gtest.h>

#include <cmath>

#include "core/tangent_frame.h"

namespace gsb {
namespace {

TEST(Kilgard, EqualsLengyelOnOrthogonalUvs) {
  const glm::dvec3 n(0, 0, 1);
  const auto g = kilgardGradients<double>({0, 0, 0}, {2, 0, 0}, {0, 3, 0}, {0, 0}, {1, 0}, {0, 1});
  const FrameRows<double> k = kilgardFrame<double>(n, g.cn, g.dn);
  EXPECT_NEAR(k.t.x, 1.0, 1e-15);
  EXPECT_NEAR(k.b.y, 1.0, 1e-15);
}

TEST(Kilgard, MirroringNeedsNoDeterminant) {
  // normalize(C/det)*sign(det) = normalize(C): the mirrored chart still gives T along +dP/ds.
  const auto g = kilgardGradients<double>({0, 0, 0}, {2, 0, 0}, {0, 3, 0}, {0, 0}, {-1, 0}, {0, 1});
  const FrameRows<double> k = kilgardFrame<double>({0, 0, 1}, g.cn, g.dn);
  EXPECT_NEAR(k.t.x, -1.0, 1e-15);
  EXPECT_NEAR(k.b.y, 1.0, 1e-15);
}

TEST(Kilgard, ShearedUvsGiveTheGradientDirection) {
  // u = x + k*y: grad u = (1,k), so Kilgard's T is (1,k)/sqrt(1+k^2) while Lengyel's is
  // (1,0): they differ by atan(k) = 30.96 degrees for k = 0.6. B is grad v = (0,1) in both.
  const double k = 0.6;
  Mesh m = makeGrid(1, 1, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}, [&](float a, float b) { return glm::vec2(a + float(k) * b, b); });
  const ConventionDifference c = kilgardVersusLengyel(m);
  const double expected = std::atan(k) * 180.0 / 3.14159265358979323846;
  EXPECT_NEAR(c.maxTangentDeg, expected, 1e-5);  // float texcoords: k is 0.6f
  EXPECT_NEAR(c.meanTangentDeg, expected, 1e-5);
  EXPECT_NEAR(c.maxBitangentDeg, 0.0, 1e-5);
}

TEST(Kilgard, EdgeDifferenceFormEqualsTheAbsoluteSumForm) {
  // Kilgard's C = t0(P1-P2) + t1(P2-P0) + t2(P0-P1) is the edge form -(t2'*e1 - t1'*e2).
  const glm::dvec3 p0(0.3, -1.2, 0.7), p1(1.9, 0.4, -0.2), p2(-0.5, 2.2, 1.1);
  const glm::dvec2 w0(0.1, 0.9), w1(0.8, 0.3), w2(0.2, -0.4);
  const glm::dvec3 c = w0.y * (p1 - p2) + w1.y * (p2 - p0) + w2.y * (p0 - p1);
  const glm::dvec3 d = w0.x * (p1 - p2) + w1.x * (p2 - p0) + w2.x * (p0 - p1);
  const auto g = kilgardGradients<double>(p0, p1, p2, w0, w1, w2);
  EXPECT_LT(angleDegrees(g.cn, c), 1e-9);
  EXPECT_LT(angleDegrees(g.dn, d), 1e-9);
}

}  // namespace
}  // namespace gsb
