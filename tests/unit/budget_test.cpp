// The error budget: a float32 evaluation of the shader's frame code stays within it,
// and it grows where the derivation says it must.
#include <gtest/gtest.h>

#include <random>

#include <gsbump/core/tangent_frame.h>
#include "verify/error_budget.h"

namespace gsb {
namespace {

Mesh triangle(glm::vec3 p1, glm::vec3 p2, glm::vec2 w1, glm::vec2 w2) {
  Mesh m;
  m.positions = {{0, 0, 0}, p1, p2};
  m.texcoords = {{0, 0}, w1, w2};
  m.normals.assign(3, glm::normalize(glm::cross(p1, p2)));
  m.indices = {0, 1, 2};
  return m;
}

TEST(Budget, IsotropicRightTriangleHasNoCancellation) {
  const TriangleBudget b = triangleBudget(triangle({1, 0, 0}, {0, 1, 0}, {1, 0}, {0, 1}), 0);
  EXPECT_NEAR(b.alpha, 1.0, 1e-12);
  EXPECT_NEAR(b.sinGs, 1.0, 1e-12);
  EXPECT_NEAR(b.condition, 1.0, 1e-12);
}

TEST(Budget, SliverInUvMakesTheDeterminantSignFragile) {
  // A sliver in UV: the three texcoords are nearly collinear, det = 1e-3 from products of 1.
  const TriangleBudget b = triangleBudget(triangle({1, 0, 0}, {0, 1, 0}, {1, 1}, {1, 1.001f}), 0);
  EXPECT_GT(b.condition, 1e3);
  EXPECT_GT(b.detRelError, 1e3 * kUnitRoundoff);
  // Collinear texcoords: det = 0, no direction at all.
  const TriangleBudget z = triangleBudget(triangle({1, 0, 0}, {0, 1, 0}, {1, 0}, {2, 0}), 0);
  EXPECT_GE(z.detRelError, 1.0);
  EXPECT_EQ(z.frameAngle, 3.14159265358979323846);
}

TEST(Budget, NeedleInPositionCancelsInTheNumerator) {
  // dP/dt = e2 - e1 = (0, 1e-3, 0) is the difference of two unit-length edges.
  const TriangleBudget b = triangleBudget(triangle({1, 0, 0}, {1, 1e-3f, 0}, {1, 0}, {1, 1}), 0);
  EXPECT_GT(b.alpha, 1e3);
}

// The float32 twin of the shader's frame code against the double reference, on random
// triangles: the measured angle must stay under u*(3*alpha + kFrameOps)/sinGs.
TEST(Budget, Float32FrameStaysWithinTheDerivedBound) {
  const unsigned seed = 20261214;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> pos(-2.0f, 2.0f), uv(-1.0f, 1.0f);
  double worstRatio = 0;
  int tested = 0;
  for (int i = 0; i < 20000; ++i) {
    Mesh m;
    for (int c = 0; c < 3; ++c) {
      m.positions.push_back({pos(rng), pos(rng), pos(rng)});
      m.texcoords.push_back({uv(rng), uv(rng)});
    }
    const glm::vec3 fn = glm::cross(m.positions[1] - m.positions[0], m.positions[2] - m.positions[0]);
    if (glm::length(fn) < 1e-3f) continue;
    m.normals.assign(3, glm::normalize(fn));
    m.indices = {0, 1, 2};
    const TriangleBudget b = triangleBudget(m, 0);
    if (b.detRelError >= 1e-3 || b.sinGs < 1e-3) continue;  // fragile sign: outside the budget's domain
    const auto df = lengyelTriangle<float>(m.positions[0], m.positions[1], m.positions[2], m.texcoords[0], m.texcoords[1], m.texcoords[2]);
    const auto dd = lengyelTriangle<double>(glm::dvec3(m.positions[0]), glm::dvec3(m.positions[1]), glm::dvec3(m.positions[2]),
                                            glm::dvec2(m.texcoords[0]), glm::dvec2(m.texcoords[1]), glm::dvec2(m.texcoords[2]));
    const glm::vec3 nf = normalizeMirror<float>(m.normals[0]);
    const glm::dvec3 nd = glm::normalize(glm::dvec3(m.normals[0]));
    const glm::vec4 tf = lengyelTangent<float>(nf, df.sdir, df.tdir);
    const glm::dvec4 td = lengyelTangent<double>(nd, dd.sdir, dd.tdir);
    ASSERT_EQ(double(tf.w), td.w) << "seed " << seed << " triangle " << i;
    const double angle = angleDegrees(glm::dvec3(tf), glm::dvec3(td)) * 3.14159265358979323846 / 180.0;
    const double bound = kUnitRoundoff * (3 * b.alpha + kFrameOps) / b.sinGs;
    ASSERT_LE(angle, bound) << "seed " << seed << " triangle " << i << " alpha " << b.alpha;
    worstRatio = std::max(worstRatio, angle / bound);
    ++tested;
  }
  EXPECT_GT(tested, 10000);
  // The bound must not be vacuous: the worst triangle uses the share of it that
  // docs/equivalence.md (sec. 1) reports for this seed, 0.334 (three digits, so at least
  // 0.334 less half the last digit); a bound that grew looser would lower it.
  EXPECT_GE(worstRatio, 0.334 - 5e-4) << "the bound is looser than documented";
  std::printf("float32 frame error / budget, worst of %d triangles: %.3f\n", tested, worstRatio);
}

TEST(Budget, SceneToleranceIsFiniteForEveryScene) {
  for (const SceneInfo& i : sceneCatalog()) {
    auto s = buildScene(i.name, {});
    ASSERT_TRUE(s.isOk());
    const SceneBudget b = sceneBudget(s.value());
    EXPECT_TRUE(std::isfinite(b.channelTolerance)) << i.name;
    EXPECT_GT(b.channelTolerance, 0.0);
    EXPECT_LT(b.channelTolerance, 1e-2) << i.name << ": a tolerance this large would prove nothing";
  }
}

}  // namespace
}  // namespace gsb
