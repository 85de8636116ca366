// The stability battery on the CPU: the robust twins (Lengyel's and Kilgard's) take each
// case's expected fallback, in double (the cpu path) and in float (the geometry shader's
// arithmetic), and never produce a non-finite frame; the naive twins fail where they must.
#include <gtest/gtest.h>

#if defined(__x86_64__) || defined(__i386__)
#include <xmmintrin.h>
#endif

#include <cmath>
#include <random>

#include <gsbump/core/tangent_frame.h>
#include <gsbump/core/up_frame.h>
#include "verify/stability_battery.h"

namespace gsb {
namespace {

bool finite4(glm::vec4 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z) && std::isfinite(v.w); }

TEST(Stability, RobustCpuTakesTheExpectedFallbackEverywhere) {
  int cases = 0;
  for (const StabilityCase& c : stabilityBattery()) {
    if (c.rejected || c.upRule) continue;
    ++cases;
    ASSERT_TRUE(validateMesh(c.mesh, c.name).isOk()) << c.name;
    std::vector<glm::vec3> normals;
    std::vector<int> flags;
    const std::vector<glm::vec4> t = cornerTangents(c.mesh, Formulation::kRobust, &normals, &flags);
    for (std::size_t i = 0; i < t.size(); ++i) {
      EXPECT_EQ(flags[i], c.expectedFlags) << c.name << " corner " << i << ": " << frameFlagNames(flags[i]);
      EXPECT_TRUE(finite4(t[i])) << c.name;
      EXPECT_NEAR(glm::length(glm::vec3(t[i])), 1.0f, 1e-6f) << c.name;
      EXPECT_NEAR(glm::length(normals[i]), 1.0f, 1e-6f) << c.name;
      EXPECT_NEAR(glm::dot(glm::vec3(t[i]), normals[i]), 0.0f, 1e-6f) << c.name << ": T must be orthogonal to N";
    }
  }
  EXPECT_GT(cases, 25);
}

TEST(Stability, Float32TwinDecidesLikeTheDoubleOne) {
  // The geometry shader evaluates the robust twin in float: its decisions must be the
  // same as the cpu path's (double) on every case, or the two sides would disagree.
  for (const StabilityCase& c : stabilityBattery()) {
    if (c.rejected || c.upRule) continue;
    const Mesh& m = c.mesh;
    for (std::size_t tri = 0; tri < m.triangleCount(); ++tri) {
      const auto v = [&](int k) { return m.indices[3 * tri + std::size_t(k)]; };
      const RobustTriangle<float> rt = robustTriangle<float>(m.positions[v(0)], m.positions[v(1)], m.positions[v(2)], m.texcoords[v(0)],
                                                             m.texcoords[v(1)], m.texcoords[v(2)]);
      for (int k = 0; k < 3; ++k) {
        const RobustCorner<float> rc = robustTangent<float>(m.normals[v(k)], rt);
        EXPECT_EQ(rc.flags, c.expectedFlags) << c.name << ": " << frameFlagNames(rc.flags);
        EXPECT_TRUE(finite4(rc.tangent)) << c.name;
      }
    }
  }
}

TEST(Stability, RobustKilgardTwinTakesTheExpectedFallbackEverywhere) {
  // gs-kilgard's twin, in double and in float, on every case: the same flags as the
  // robust Lengyel frame (the battery's expectation), finite rows, and where it falls
  // back an orthonormal frame around a unit N.
  int cases = 0;
  for (const StabilityCase& c : stabilityBattery()) {
    if (c.rejected || c.upRule) continue;
    ++cases;
    const Mesh& m = c.mesh;
    for (std::size_t tri = 0; tri < m.triangleCount(); ++tri) {
      const auto v = [&](int k) { return m.indices[3 * tri + std::size_t(k)]; };
      const RobustTriangle<float> rf = robustTriangle<float>(m.positions[v(0)], m.positions[v(1)], m.positions[v(2)], m.texcoords[v(0)],
                                                             m.texcoords[v(1)], m.texcoords[v(2)]);
      const RobustTriangle<double> rd = robustTriangle<double>(glm::dvec3(m.positions[v(0)]), glm::dvec3(m.positions[v(1)]),
                                                               glm::dvec3(m.positions[v(2)]), glm::dvec2(m.texcoords[v(0)]),
                                                               glm::dvec2(m.texcoords[v(1)]), glm::dvec2(m.texcoords[v(2)]));
      for (int k = 0; k < 3; ++k) {
        const RobustKilgardCorner<float> kf = robustKilgardFrame<float>(m.normals[v(k)], rf);
        const RobustKilgardCorner<double> kd = robustKilgardFrame<double>(glm::dvec3(m.normals[v(k)]), rd);
        EXPECT_EQ(kf.flags, c.expectedFlags) << c.name << ": " << frameFlagNames(kf.flags);
        EXPECT_EQ(kd.flags, c.expectedFlags) << c.name << ": " << frameFlagNames(kd.flags);
        for (const glm::vec3& r : {kf.rows.t, kf.rows.b, kf.rows.n})
          EXPECT_TRUE(std::isfinite(r.x) && std::isfinite(r.y) && std::isfinite(r.z)) << c.name;
        EXPECT_NEAR(glm::length(kd.rows.n), 1.0, 1e-12) << c.name;
        EXPECT_GT(glm::length(kd.rows.t), 0.5) << c.name << ": no collapsed row";
        EXPECT_GT(glm::length(kd.rows.b), 0.5) << c.name << ": no collapsed row";
        if (kd.flags & (kFlagBasisFromNormal | kFlagUnperturbed)) {
          EXPECT_NEAR(glm::dot(kd.rows.t, kd.rows.b), 0.0, 1e-12) << c.name;
          EXPECT_GT(glm::dot(glm::cross(kd.rows.t, kd.rows.b), kd.rows.n), 0.999) << c.name;
        }
      }
    }
  }
  EXPECT_GT(cases, 25);
}

TEST(Stability, NaiveKilgardTwinFailsWhereTheGradientsVanish) {
  // As published: normalize(D) with D = s1 e2 - s2 e1 = 0 (a shared corner, texcoords
  // tiled so far their deltas round to 0) and normalize(N) with N = 0 are NaN.
  for (const char* name : {"uv-shared-corner", "tiled-uv-1e+06", "zero-normal"}) {
    bool found = false;
    for (const StabilityCase& c : stabilityBattery()) {
      if (c.name != name) continue;
      found = true;
      const Mesh& m = c.mesh;
      bool anyNaN = false;
      const KilgardGradients<float> g = kilgardGradients<float>(m.positions[0], m.positions[1], m.positions[2], m.texcoords[0],
                                                                m.texcoords[1], m.texcoords[2]);
      for (int k = 0; k < 3; ++k) {
        const FrameRows<float> f = kilgardFrame<float>(normalizeMirror<float>(m.normals[std::size_t(k)]), g.cn, g.dn);
        anyNaN = anyNaN || !std::isfinite(f.t.x + f.t.y + f.t.z + f.b.x + f.b.y + f.b.z);
      }
      EXPECT_TRUE(anyNaN) << name << ": Kilgard as published was expected to produce NaN here";
    }
    EXPECT_TRUE(found) << name;
  }
}

TEST(Stability, NaiveTwinFailsOnZeroDeterminantAndZeroNormals) {
  for (const char* name : {"uv-shared-corner", "uv-collinear", "zero-normal", "tiled-uv-1e+06"}) {
    bool found = false;
    for (const StabilityCase& c : stabilityBattery()) {
      if (c.name != name) continue;
      found = true;
      bool anyNaN = false;
      for (const glm::vec4& t : cornerTangents(c.mesh, Formulation::kNaive)) anyNaN = anyNaN || !finite4(t);
      EXPECT_TRUE(anyNaN) << name << ": the naive formulation was expected to produce NaN here";
    }
    EXPECT_TRUE(found) << name;
  }
}

TEST(Stability, NonFiniteInputIsRejectedNamingVertexAndAttribute) {
  int rejected = 0;
  for (const StabilityCase& c : stabilityBattery()) {
    if (!c.rejected) continue;
    ++rejected;
    const Status st = validateMesh(c.mesh, c.name);
    EXPECT_EQ(st.code, ErrorCode::kNonFinite) << c.name;
    EXPECT_EQ(st.exitCode(), 2);
    EXPECT_NE(st.message.find("vertex"), std::string::npos) << st.message;
  }
  EXPECT_EQ(rejected, 3);
}

TEST(Stability, TangentUpRuleWithNormalParallelToUp) {
  EXPECT_TRUE(std::isnan(upTangentNaive({0, 1, 0}).x)) << "the slide's rule divides by |cross(up, N)| = 0";
  int flags = 0;
  const glm::dvec3 t = upTangent<double>({0, 1, 0}, flags);
  EXPECT_EQ(flags, kFlagUpParallel);
  EXPECT_NEAR(glm::length(t), 1.0, 1e-15);
  EXPECT_NEAR(t.y, 0.0, 1e-15);
  // Away from up, the rule is the slide's: T is up projected into the tangent plane.
  flags = 0;
  const glm::dvec3 side = upTangent<double>({0, 0, 1}, flags);
  EXPECT_EQ(flags, kFlagNone);
  EXPECT_NEAR(side.y, 1.0, 1e-15);
}

TEST(Stability, DuffBasisIsOrthonormalForEveryNormal) {
  const unsigned seed = 99;
  std::mt19937 rng(seed);
  std::normal_distribution<double> g;
  std::vector<glm::dvec3> normals = {{0, 0, 1}, {0, 0, -1}, {1, 0, 0}, {0, -1, 0}, glm::normalize(glm::dvec3(0, 1e-9, -1))};
  for (int i = 0; i < 1000; ++i) normals.push_back(glm::normalize(glm::dvec3(g(rng), g(rng), g(rng))));
  for (const glm::dvec3& n : normals) {
    glm::dvec3 b1, b2;
    duffBasis<double>(n, b1, b2);
    ASSERT_NEAR(glm::length(b1), 1.0, 1e-12) << "seed " << seed;
    ASSERT_NEAR(glm::dot(b1, n), 0.0, 1e-12);
    ASSERT_NEAR(glm::dot(b2, n), 0.0, 1e-12);
    ASSERT_LT(glm::length(glm::cross(n, b1) - b2), 1e-12) << "(b1, b2, n) must be right-handed: w = +1";
  }
}

TEST(Stability, SafeNormalizeRefusesWhatHasNoDirection) {
  glm::vec3 out;
  EXPECT_FALSE(safeNormalize<float>(glm::vec3(0), out));
  EXPECT_FALSE(safeNormalize<float>(glm::vec3(1e-39f, 0, 0), out)) << "denormal: GPUs may flush it to zero";
  EXPECT_FALSE(safeNormalize<float>(glm::vec3(INFINITY, 0, 0), out));
  ASSERT_TRUE(safeNormalize<float>(glm::vec3(3e38f, 3e38f, 0), out)) << "huge but finite: scaling avoids overflow";
  EXPECT_NEAR(out.x, std::sqrt(0.5f), 1e-6f);
  ASSERT_TRUE(safeNormalize<float>(glm::vec3(0, 2e-38f, 0), out));
  EXPECT_EQ(out.y, 1.0f);
}

// Every component at FLT_MAX: scaled by 2^-64 (the old GLSL factor), the three squares
// would sum past FLT_MAX and the result would be the zero vector reported as a direction.
TEST(Stability, SafeNormalizeSurvivesThreeHugeComponents) {
  glm::vec3 out;
  const float big = 3.4e38f;
  ASSERT_TRUE(safeNormalize<float>(glm::vec3(big, -big, big), out));
  EXPECT_NEAR(glm::length(out), 1.0f, 1e-6f);
  EXPECT_NEAR(out.x, 1.0f / std::sqrt(3.0f), 1e-6f);
}

// After safeNormalize's scaling the largest component is at least 2^-50 = kNormalizeSmall,
// so the squares a GPU flushes to zero (subnormal ones) weigh less than a quarter ulp of
// dot(v, v): the result is the same float whether they are flushed or kept. Checked by
// evaluating it both ways on the CPU (SSE's flush-to-zero and denormals-are-zero bits),
// on vectors whose small components have subnormal squares.
TEST(Stability, SafeNormalizeGivesTheSameFloatWhetherSubnormalsFlushOrNot) {
#if defined(__x86_64__) || defined(__i386__)
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> mant(-1.0, 1.0);
  std::uniform_int_distribution<int> big(-126, -20), gap(10, 60);
  int subnormalSquares = 0;
  for (int i = 0; i < 20000; ++i) {
    const int e = big(rng);
    glm::vec3 v(float(std::ldexp(0.5 + 0.5 * std::abs(mant(rng)), e)), float(std::ldexp(mant(rng), e - gap(rng))),
                float(std::ldexp(mant(rng), e - gap(rng))));
    if (!(std::abs(v.y) >= kFloatMin) || !(std::abs(v.z) >= kFloatMin)) continue;  // inputs stay normal
    subnormalSquares += double(v.y) * v.y < double(kFloatMin) ? 1 : 0;
    glm::vec3 keep, flush;
    const bool okKeep = safeNormalize<float>(v, keep);
    const unsigned saved = _mm_getcsr();
    _mm_setcsr(saved | 0x8040u);
    const bool okFlush = safeNormalize<float>(v, flush);
    _mm_setcsr(saved);
    ASSERT_EQ(okKeep, okFlush);
    ASSERT_EQ(keep, flush) << v.x << " " << v.y << " " << v.z;
  }
  EXPECT_GT(subnormalSquares, 1000) << "the vectors must exercise the flush";
#else
  GTEST_SKIP() << "needs the SSE control register to flush subnormals";
#endif
}

}  // namespace
}  // namespace gsb

namespace gsb {
namespace {

TEST(Stability, ExactPowerOfTwoScalingMatchesFrexpAndLdexp) {
  // The bit-built scaling must give exactly what frexp/ldexp (the GLSL twin) give.
  const unsigned seed = 7;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> mant(0.5, 1.0);
  std::uniform_int_distribution<int> ex(-125, 127);
  for (int i = 0; i < 20000; ++i) {
    const float m = float(std::ldexp(mant(rng), ex(rng)));
    if (!(m >= kFloatMin) || !std::isfinite(m)) continue;
    int e = 0;
    std::frexp(m, &e);
    ASSERT_EQ(frexpExponent<float>(m), e) << m;
    ASSERT_EQ(frexpExponent<double>(double(m)), e) << m;
    const float small = m * 1e-7f;
    ASSERT_EQ(small * exactPow2<float>(-e), std::ldexp(small, -e)) << "seed " << seed << " m " << m;
    ASSERT_EQ(double(small) * exactPow2<double>(-e), std::ldexp(double(small), -e));
  }
  EXPECT_EQ(exactPow2<float>(-128), std::ldexp(1.0f, -128));  // below the normal range: two steps
}

}  // namespace
}  // namespace gsb
