// Kilgard's gradient frame against Lengyel's: equal on orthogonal UVs, apart by the shear angle otherwise.
// Its robust form (robustKilgardFrame): the naive rows on good input, finite frames and
// documented, flagged fallbacks on degenerate and extreme input, in double and in float.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <gsbump/core/tangent_frame.h>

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

TEST(Kilgard, SmoothNormalsPartTheRowsButNotTheirDirections) {
  // One quad of a 32-sided cylinder, u around (a rectangular chart) and v along the axis,
  // with the cylinder's smooth normals: the vertex normal is tilted by half the 11.25°
  // sector from the face's, so Kilgard's B = C x N has length cos(5.625°) while its
  // direction is still the axis, as Lengyel's is. The directions agree (0°); the rows
  // do not (1 - cos 5.625° = 4.8e-3), and the row difference is what tells them apart.
  const double half = 3.14159265358979323846 / 32;
  Mesh m;
  for (int a = 0; a < 2; ++a)
    for (int k = 0; k < 2; ++k) {
      const double phi = (a - 0.5) * 2 * half;
      m.positions.push_back(glm::vec3(float(std::cos(phi)), float(k), float(-std::sin(phi))));
      m.normals.push_back(glm::vec3(float(std::cos(phi)), 0.0f, float(-std::sin(phi))));
      m.texcoords.push_back(glm::vec2(float(a), float(k)));
    }
  m.indices = {0, 2, 3, 0, 3, 1};
  const ConventionDifference c = kilgardVersusLengyel(m);
  EXPECT_LT(std::max(c.maxTangentDeg, c.maxBitangentDeg), 1e-4);
  EXPECT_NEAR(c.maxRowDifference, 1 - std::cos(half), 1e-6);
  // A flat quad with the face's normals: equal rows as well as directions.
  const Mesh flat = makeGrid(1, 1, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}, [](float a, float b) { return glm::vec2(a, b); });
  EXPECT_LT(kilgardVersusLengyel(flat).maxRowDifference, 1e-6);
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

// ------------------------------------------------------------ robust Kilgard

template <class T>
bool finiteRows(const FrameRows<T>& f) {
  for (const Vec3<T>& v : {f.t, f.b, f.n})
    if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z)) return false;
  return true;
}

// Robust Kilgard rows and flags of every corner of a mesh, in T (double: the cpu-side twin;
// float: the geometry shader's arithmetic).
template <class T>
std::vector<RobustKilgardCorner<T>> robustKilgardCorners(const Mesh& m) {
  std::vector<RobustKilgardCorner<T>> out;
  for (std::size_t tri = 0; tri < m.triangleCount(); ++tri) {
    const auto v = [&](int k) { return m.indices[3 * tri + std::size_t(k)]; };
    const auto P = [&](int k) { return Vec3<T>(m.positions[v(k)]); };
    const auto W = [&](int k) { return Vec2<T>(m.texcoords[v(k)]); };
    const RobustTriangle<T> rt = robustTriangle<T>(P(0), P(1), P(2), W(0), W(1), W(2));
    for (int k = 0; k < 3; ++k) out.push_back(robustKilgardFrame<T>(Vec3<T>(m.normals[v(k)]), rt));
  }
  return out;
}

// A fallback frame (basis-from-normal, unperturbed) is orthonormal and right-handed.
template <class T>
void expectOrthonormalRightHanded(const FrameRows<T>& f, double tol, const std::string& what) {
  EXPECT_NEAR(double(glm::length(f.t)), 1.0, tol) << what;
  EXPECT_NEAR(double(glm::length(f.b)), 1.0, tol) << what;
  EXPECT_NEAR(double(glm::length(f.n)), 1.0, tol) << what;
  EXPECT_NEAR(double(glm::dot(f.t, f.b)), 0.0, tol) << what;
  EXPECT_NEAR(double(glm::dot(f.t, f.n)), 0.0, tol) << what;
  EXPECT_GT(double(glm::dot(glm::cross(f.t, f.b), f.n)), 0.5) << what;
}

Mesh oneTriangle(glm::vec3 p0, glm::vec3 p1, glm::vec3 p2, glm::vec2 w0, glm::vec2 w1, glm::vec2 w2, glm::vec3 n) {
  Mesh m;
  m.positions = {p0, p1, p2};
  m.texcoords = {w0, w1, w2};
  m.normals.assign(3, n);
  m.indices = {0, 1, 2};
  return m;
}

TEST(KilgardRobust, EqualsTheNaiveRowsOnGoodInput) {
  // Random well-shaped triangles with tilted normals: the robust rows are Kilgard's to the
  // bit in double (scaling by +-1 and by powers of two is exact), and no fallback is taken.
  const unsigned seed = 5;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  int checked = 0;
  for (int i = 0; i < 2000; ++i) {
    const glm::dvec3 p0(u(rng), u(rng), u(rng)), p1(u(rng), u(rng), u(rng)), p2(u(rng), u(rng), u(rng));
    const glm::dvec2 w0(u(rng), u(rng)), w1(u(rng), u(rng)), w2(u(rng), u(rng));
    const glm::dvec3 face = glm::normalize(glm::cross(p1 - p0, p2 - p0));
    const glm::dvec3 n = glm::normalize(face + 0.3 * glm::dvec3(u(rng), u(rng), u(rng)));
    const RobustTriangle<double> rt = robustTriangle<double>(p0, p1, p2, w0, w1, w2);
    const RobustKilgardCorner<double> kc = robustKilgardFrame<double>(n, rt);
    if (kc.flags != kFlagNone) continue;  // a random triangle may be degenerate or have dP/ds along N
    ++checked;
    const KilgardGradients<double> g = kilgardGradients<double>(p0, p1, p2, w0, w1, w2);
    const FrameRows<double> k = kilgardFrame<double>(glm::normalize(n), g.cn, g.dn);
    ASSERT_EQ(kc.rows.t, k.t) << "seed " << seed << " triangle " << i;
    ASSERT_EQ(kc.rows.b, k.b) << "seed " << seed << " triangle " << i;
    ASSERT_EQ(kc.rows.n, k.n) << "seed " << seed << " triangle " << i;
  }
  EXPECT_GT(checked, 1800);
}

TEST(KilgardRobust, LargeUvDegenerateRegionGivesFiniteFlaggedFrames) {
  // A 16x16 grid whose u is clamped at 0.5 (a texture that stops half way): the right half
  // has s1 = s2 = 0, so Kilgard's D = s1 e2 - s2 e1 is the zero vector and normalize(D)
  // is NaN as published. Robust: those triangles are uv-degenerate + basis-from-normal,
  // the others keep Kilgard's frame.
  Mesh m = makeGrid(16, 16, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}, [](float a, float b) { return glm::vec2(std::min(a, 0.5f), b); });
  int degenerate = 0, naiveNaN = 0;
  const std::vector<RobustKilgardCorner<double>> d = robustKilgardCorners<double>(m);
  const std::vector<RobustKilgardCorner<float>> f = robustKilgardCorners<float>(m);
  for (std::size_t i = 0; i < d.size(); ++i) {
    ASSERT_TRUE(finiteRows(d[i].rows)) << "corner " << i;
    ASSERT_TRUE(finiteRows(f[i].rows)) << "corner " << i;
    EXPECT_EQ(f[i].flags, d[i].flags) << "corner " << i << ": the float twin must decide like the double one";
    const std::size_t tri = i / 3;
    const glm::vec2 w0 = m.texcoords[m.indices[3 * tri]], w1 = m.texcoords[m.indices[3 * tri + 1]],
                    w2 = m.texcoords[m.indices[3 * tri + 2]];
    const bool flat = w0.x == w1.x && w1.x == w2.x;
    if (flat) {
      ++degenerate;
      EXPECT_EQ(d[i].flags, kFlagUvDegenerate | kFlagBasisFromNormal) << frameFlagNames(d[i].flags);
      expectOrthonormalRightHanded(d[i].rows, 1e-12, "corner " + std::to_string(i));
      const KilgardGradients<double> g = kilgardGradients<double>(glm::dvec3(m.positions[m.indices[3 * tri]]),
                                                                  glm::dvec3(m.positions[m.indices[3 * tri + 1]]),
                                                                  glm::dvec3(m.positions[m.indices[3 * tri + 2]]), glm::dvec2(w0),
                                                                  glm::dvec2(w1), glm::dvec2(w2));
      naiveNaN += std::isfinite(g.dn.x) ? 0 : 1;
    } else {
      EXPECT_EQ(d[i].flags, kFlagNone) << "corner " << i;
      EXPECT_NEAR(d[i].rows.t.x, 1.0, 1e-12);  // u runs along x: Kilgard's T = grad u direction
      EXPECT_NEAR(d[i].rows.b.y, 1.0, 1e-12);
    }
  }
  EXPECT_GT(degenerate, 700);  // well over a third of the 1536 corners
  EXPECT_EQ(naiveNaN, degenerate) << "as published, every such corner is NaN";
}

TEST(KilgardRobust, AllEqualTexcoordsGiveTheBasisAroundTheNormal) {
  // Every texcoord the same point: C = D = 0. Every corner takes uv-degenerate +
  // basis-from-normal, with the frame gs takes there (Duff et al. around N).
  Mesh m = makeGrid(4, 4, {0, 0, 0}, {1, 0, 0}, {0, 0.5f, 0.8f}, [](float, float) { return glm::vec2(0.25f, 0.75f); });
  const std::vector<RobustKilgardCorner<double>> d = robustKilgardCorners<double>(m);
  const std::vector<RobustKilgardCorner<float>> f = robustKilgardCorners<float>(m);
  std::vector<int> lengyelFlags;
  const std::vector<glm::vec4> lengyel = cornerTangents(m, Formulation::kRobust, nullptr, &lengyelFlags);
  for (std::size_t i = 0; i < d.size(); ++i) {
    EXPECT_EQ(d[i].flags, kFlagUvDegenerate | kFlagBasisFromNormal) << frameFlagNames(d[i].flags);
    EXPECT_EQ(f[i].flags, d[i].flags);
    EXPECT_EQ(lengyelFlags[i], d[i].flags) << "gs and gs-kilgard flag the same corners";
    expectOrthonormalRightHanded(d[i].rows, 1e-12, "double");
    expectOrthonormalRightHanded(f[i].rows, 1e-6, "float");
    EXPECT_LT(glm::length(glm::dvec3(lengyel[i]) - d[i].rows.t), 1e-7) << "the same fallback tangent as gs";
  }
}

TEST(KilgardRobust, NeedlesFallBackBelowTheAreaThreshold) {
  // sin of the smallest angle 1/aspect: above 2^-18 Kilgard's frame, below it
  // area-degenerate + basis-from-normal; finite in both precisions.
  for (double aspect : {1e3, 1e5, 1e7, 1e9}) {
    const Mesh m = oneTriangle({0, 0, 0}, {1, 0, 0}, {0.5f, float(1.0 / aspect), 0}, {0, 0}, {1, 0}, {0.5f, 1}, {0, 0, 1});
    const int expected = 1.0 / aspect > kDegenerateEps ? kFlagNone : (kFlagAreaDegenerate | kFlagBasisFromNormal);
    const std::vector<RobustKilgardCorner<double>> d = robustKilgardCorners<double>(m);
    const std::vector<RobustKilgardCorner<float>> f = robustKilgardCorners<float>(m);
    for (int c = 0; c < 3; ++c) {
      EXPECT_EQ(d[std::size_t(c)].flags, expected) << "aspect " << aspect << ": " << frameFlagNames(d[std::size_t(c)].flags);
      EXPECT_EQ(f[std::size_t(c)].flags, expected) << "aspect " << aspect;
      EXPECT_TRUE(finiteRows(d[std::size_t(c)].rows));
      EXPECT_TRUE(finiteRows(f[std::size_t(c)].rows));
      EXPECT_NEAR(glm::length(f[std::size_t(c)].rows.t), 1.0f, 1e-5f) << "aspect " << aspect;
    }
  }
}

TEST(KilgardRobust, HugeAndTinyScalesKeepKilgardsFrameInFloat) {
  // The same triangle from 1e-30 to 1e30: in float the naive form overflows |C|^2 (huge)
  // or flushes it into the denormal range (tiny); the pre-scaled robust one gives the
  // double frame at every size, with no fallback.
  const glm::dvec3 a(0.866, 0.5, 0), b(-0.5, 0.866, 0);
  int naiveBroken = 0, sizes = 0;
  for (double s = 1e-30; s < 1e30; s *= 7.3, ++sizes) {
    const Mesh m = oneTriangle({0, 0, 0}, glm::vec3(s * a), glm::vec3(s * b), {0, 0}, {0.05f, 0}, {0, 0.05f}, {0, 0, 1});
    const std::vector<RobustKilgardCorner<double>> d = robustKilgardCorners<double>(m);
    const std::vector<RobustKilgardCorner<float>> f = robustKilgardCorners<float>(m);
    for (int c = 0; c < 3; ++c) {
      const RobustKilgardCorner<double>& kd = d[std::size_t(c)];
      const RobustKilgardCorner<float>& kf = f[std::size_t(c)];
      ASSERT_EQ(kd.flags, kFlagNone) << "size " << s;
      ASSERT_EQ(kf.flags, kFlagNone) << "size " << s;
      EXPECT_LT(glm::length(glm::dvec3(kf.rows.t) - kd.rows.t), 1e-6) << "size " << s;
      EXPECT_LT(glm::length(glm::dvec3(kf.rows.b) - kd.rows.b), 1e-6) << "size " << s;
      EXPECT_NEAR(kd.rows.t.x, 0.866 / std::sqrt(0.866 * 0.866 + 0.25), 1e-6) << "size " << s;
    }
    const KilgardGradients<float> g = kilgardGradients<float>(m.positions[0], m.positions[1], m.positions[2], m.texcoords[0],
                                                              m.texcoords[1], m.texcoords[2]);
    const FrameRows<float> k = kilgardFrame<float>(glm::vec3(0, 0, 1), g.cn, g.dn);
    naiveBroken += !finiteRows(k) || std::abs(glm::length(k.t) - 1.0f) > 1e-3f ? 1 : 0;
  }
  EXPECT_GT(sizes, 60);
  EXPECT_GT(naiveBroken, 4) << "as published, float breaks at the ends of the range";
}

TEST(KilgardRobust, RowAlongTheNormalIsRebuiltFromTheOther) {
  // dP/ds = x, dP/dt = y. A vertex normal 1e-5 rad from x: B = Cn x N collapses
  // (from-bitangent: the frame from dP/dt alone, gs's test), B = w N x T. A normal 1e-5
  // rad from y: T = Dn x N collapses (from-tangent), T = w B x N. Both stay right-handed.
  const glm::vec3 alongS = glm::normalize(glm::vec3(1, 0, 1e-5f)), alongT = glm::normalize(glm::vec3(0, 1, 1e-5f));
  for (bool mirrored : {false, true}) {
    const float su = mirrored ? -1.0f : 1.0f;
    for (int which = 0; which < 2; ++which) {
      const glm::vec3 n = which == 0 ? alongS : alongT;
      const Mesh m = oneTriangle({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0}, {su, 0}, {0, 1}, n);
      const std::vector<RobustKilgardCorner<double>> d = robustKilgardCorners<double>(m);
      const std::vector<RobustKilgardCorner<float>> f = robustKilgardCorners<float>(m);
      const int expected = which == 0 ? kFlagFromBitangent : kFlagFromTangent;
      const std::string what = std::string(which == 0 ? "N along dP/ds" : "N along dP/dt") + (mirrored ? ", mirrored" : "");
      EXPECT_EQ(d[0].flags, expected) << what << ": " << frameFlagNames(d[0].flags);
      EXPECT_EQ(f[0].flags, expected) << what;
      const FrameRows<double>& r = d[0].rows;
      ASSERT_TRUE(finiteRows(r));
      EXPECT_NEAR(glm::length(r.t), 1.0, 1e-9) << what;
      EXPECT_NEAR(glm::length(r.b), 1.0, 1e-9) << what;
      EXPECT_NEAR(glm::dot(r.t, r.b), 0.0, 1e-9) << what;
      EXPECT_NEAR(glm::dot(r.t, r.n), 0.0, 1e-9) << what;
      // Handedness as the triangle's: dot(cross(T, B), N) has the sign of w.
      EXPECT_EQ(glm::dot(glm::cross(r.t, r.b), r.n) > 0, !mirrored) << what;
      // The row that did not collapse is Kilgard's own.
      const RobustTriangle<double> rt = robustTriangle<double>(glm::dvec3(0), glm::dvec3(1, 0, 0), glm::dvec3(0, 1, 0), glm::dvec2(0),
                                                               glm::dvec2(su, 0), glm::dvec2(0, 1));
      const glm::dvec3 nd = glm::normalize(glm::dvec3(n));
      if (which == 0) EXPECT_EQ(r.t, glm::cross(rt.detSign * rt.tHat, nd)) << what;
      else EXPECT_EQ(r.b, glm::cross(-rt.detSign * rt.sHat, nd)) << what;
    }
  }
  // gs takes from-bitangent on the first and no fallback on the second.
  std::vector<int> flags;
  cornerTangents(oneTriangle({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0}, {1, 0}, {0, 1}, alongS), Formulation::kRobust, nullptr, &flags);
  EXPECT_EQ(flags[0], kFlagFromBitangent);
  cornerTangents(oneTriangle({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0}, {1, 0}, {0, 1}, alongT), Formulation::kRobust, nullptr, &flags);
  EXPECT_EQ(flags[0], kFlagNone);
}

TEST(KilgardRobust, UnusableNormalsFallBackToTheFaceOrToIdentity) {
  const Mesh zero = oneTriangle({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0}, {1, 0}, {0, 1}, {0, 0, 0});
  const RobustKilgardCorner<float> a = robustKilgardCorners<float>(zero)[0];
  EXPECT_EQ(a.flags, kFlagFaceNormal);
  EXPECT_NEAR(a.rows.t.x, 1.0f, 1e-6f);
  EXPECT_NEAR(a.rows.b.y, 1.0f, 1e-6f);
  EXPECT_NEAR(a.rows.n.z, 1.0f, 1e-6f);
  const Mesh none = oneTriangle({0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 0}, {1, 0}, {0, 1}, {0, 0, 0});
  for (const RobustKilgardCorner<double>& c : robustKilgardCorners<double>(none)) {
    EXPECT_EQ(c.flags, kFlagAreaDegenerate | kFlagUnperturbed);
    EXPECT_EQ(c.rows.t, glm::dvec3(1, 0, 0));
    EXPECT_EQ(c.rows.b, glm::dvec3(0, 1, 0));
    EXPECT_EQ(c.rows.n, glm::dvec3(0, 0, 1));
  }
  EXPECT_EQ(frameFlagNames(kFlagFromTangent), "from-tangent");
}

}  // namespace
}  // namespace gsb
