// The bake's arithmetic (core/normal_bake.h), each step against an answer worked out by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include <gsbump/core/normal_bake.h>

namespace gsb {
namespace {

using Texels = std::map<std::pair<int, int>, glm::dvec3>;

Texels covered(glm::dvec2 a, glm::dvec2 b, glm::dvec2 c, int w, int h) {
  const glm::dvec2 uv[3] = {a, b, c};
  Texels t;
  EXPECT_TRUE(forEachCoveredTexel(uv, w, h, 4, [&](int x, int y, const glm::dvec3& bary) {
    EXPECT_TRUE(t.emplace(std::pair{x, y}, bary).second) << "texel " << x << "," << y << " visited twice";
  }));
  return t;
}

// Two triangles tiling the unit square cover every texel exactly once, in either winding,
// with centres on the shared diagonal (an 8x8 map puts 8 of them there).
TEST(Coverage, TwoTrianglesSharingAnEdgeCoverEachTexelOnce) {
  for (bool reversed : {false, true}) {
    const glm::dvec2 a(0, 0), b(1, 0), c(1, 1), d(0, 1);
    Texels t1 = reversed ? covered(a, c, b, 8, 8) : covered(a, b, c, 8, 8);
    Texels t2 = reversed ? covered(a, d, c, 8, 8) : covered(a, c, d, 8, 8);
    EXPECT_EQ(t1.size() + t2.size(), 64u);
    for (const auto& [xy, bary] : t1) EXPECT_EQ(t2.count(xy), 0u) << xy.first << "," << xy.second;
  }
}

// Barycentrics reproduce the texel centre; texcoords one repeat over wrap to the same texels.
TEST(Coverage, BarycentricsGiveTheTexelCentreAndTexcoordsWrap) {
  const glm::dvec2 a(0.1, 0.2), b(0.9, 0.3), c(0.4, 0.95);
  const Texels t = covered(a, b, c, 16, 16);
  ASSERT_GT(t.size(), 40u);
  for (const auto& [xy, bary] : t) {
    const glm::dvec2 p = bary[0] * a + bary[1] * b + bary[2] * c;
    EXPECT_NEAR(p.x, (xy.first + 0.5) / 16, 1e-12);
    EXPECT_NEAR(p.y, (xy.second + 0.5) / 16, 1e-12);
  }
  const glm::dvec2 one(1, -2);
  const Texels shifted = covered(a + one, b + one, c + one, 16, 16);
  ASSERT_EQ(shifted.size(), t.size());
  for (const auto& [xy, bary] : t) ASSERT_TRUE(shifted.count(xy));
}

TEST(Coverage, ZeroAreaCoversNothingAndHugeTexcoordsAreRefused) {
  EXPECT_TRUE(covered({0, 0}, {0.5, 0.5}, {1, 1}, 8, 8).empty());
  const glm::dvec2 huge[3] = {{0, 0}, {1e9, 0}, {0, 1}};
  int calls = 0;
  EXPECT_FALSE(forEachCoveredTexel(huge, 8, 8, 4, [&](int, int, const glm::dvec3&) { ++calls; }));
  const glm::dvec2 nan[3] = {{0, 0}, {NAN, 0}, {0, 1}};
  EXPECT_FALSE(forEachCoveredTexel(nan, 8, 8, 4, [&](int, int, const glm::dvec3&) { ++calls; }));
  EXPECT_EQ(calls, 0);
}

// A texel's value makes A m point along the high normal, whatever A (here skewed and scaled).
TEST(FrameCoordinates, TheFrameMapsTheStoredValueOntoTheHighNormal) {
  const glm::dmat3 a(glm::dvec3(0.9, 0.1, 0.0), glm::dvec3(0.2, -1.1, 0.05), glm::dvec3(0.0, 0.1, 0.95));
  const glm::dvec3 n = glm::normalize(glm::dvec3(0.3, -0.2, 0.9));
  glm::dvec3 m;
  ASSERT_TRUE(frameCoordinates(a, n, m));
  EXPECT_NEAR(glm::length(m), 1.0, 1e-15);
  const glm::dvec3 shown = glm::normalize(a * m);
  EXPECT_NEAR(glm::length(shown - n), 0.0, 1e-14);
  // An orthonormal frame gives (T.n, B.n, N.n).
  const glm::dmat3 q(glm::dvec3(0, 0, 1), glm::dvec3(1, 0, 0), glm::dvec3(0, 1, 0));
  ASSERT_TRUE(frameCoordinates(q, n, m));
  EXPECT_NEAR(glm::length(m - glm::dvec3(n.z, n.x, n.y)), 0.0, 1e-15);
  // A singular frame is refused, not divided by.
  EXPECT_FALSE(frameCoordinates(glm::dmat3(glm::dvec3(1, 0, 0), glm::dvec3(2, 0, 0), glm::dvec3(0, 0, 1)), n, m));
}

// The mixed frame is the barycentric mix of the corner rows, unnormalised.
TEST(FrameCoordinates, TheTexelFrameIsTheUnnormalisedMixOfTheCornerRows) {
  BakeTriangle t{};
  t.rows[0] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  t.rows[1] = {{0, 1, 0}, {-1, 0, 0}, {0, 0, 1}};
  t.rows[2] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const glm::dmat3 a = interpolatedFrame(t, {0.5, 0.5, 0.0});
  EXPECT_NEAR(glm::length(a[0] - glm::dvec3(0.5, 0.5, 0)), 0, 1e-15);  // |T| = 0.707: not renormalised
  EXPECT_NEAR(glm::length(a[1] - glm::dvec3(-0.5, 0.5, 0)), 0, 1e-15);
}

// Every unit vector survives the 8- and 16-bit encodings within the stated angle.
TEST(Encoding, EveryDirectionDecodesWithinTheBound) {
  for (int maxCode : {255, 65535}) {
    const double bound = roundTripAngleBound(1.0, maxCode);
    double worst = 0;
    for (int i = 0; i < 20000; ++i) {
      const double z = -1 + 2 * (i + 0.5) / 20000, phi = i * 2.399963229728653;  // a Fibonacci sphere
      const glm::dvec3 m(std::sqrt(1 - z * z) * std::cos(phi), std::sqrt(1 - z * z) * std::sin(phi), z);
      const glm::dvec3 d = decodeMapNormal(encodeMapNormal(m, maxCode), maxCode);
      worst = std::max(worst, std::acos(std::min(1.0, glm::dot(glm::normalize(d), m))));
    }
    EXPECT_LE(worst, bound) << maxCode;
    EXPECT_GT(worst, bound / 4) << maxCode << ": the bound is far from what the encoding does";
  }
  EXPECT_EQ(encodeMapNormal({0, 0, 1}, 255), glm::u16vec3(128, 128, 255));
  EXPECT_EQ(encodeMapNormal({-1, 0, 0}, 65535), glm::u16vec3(0, 32768, 32768));
}

TEST(Encoding, AnIllConditionedFrameWidensTheBoundAndASingularOneHasNone) {
  const double kappaI = frameCondition(glm::dmat3(1.0));
  EXPECT_NEAR(kappaI, 1.0, 1e-12);
  // diag(2, 1, 0.5): singular values 2 and 0.5, condition 4, also rotated.
  const glm::dmat3 r(glm::dvec3(0, 1, 0), glm::dvec3(-1, 0, 0), glm::dvec3(0, 0, 1));
  EXPECT_NEAR(frameCondition(r * glm::dmat3(glm::dvec3(2, 0, 0), glm::dvec3(0, 1, 0), glm::dvec3(0, 0, 0.5)) * glm::transpose(r)), 4.0,
              1e-9);
  const glm::dmat3 skew(glm::dvec3(1, 0, 0), glm::dvec3(0.999, 0.04, 0), glm::dvec3(0, 0, 1));
  EXPECT_GT(frameCondition(skew), 40.0);
  EXPECT_GT(roundTripAngleBound(frameCondition(skew), 255), roundTripAngleBound(kappaI, 255));
  EXPECT_EQ(roundTripAngleBound(INFINITY, 255), M_PI);
}

// Dilation grows the filled region by one ring per pass, with the neighbours' mean.
TEST(Dilation, EachPassFillsOneRingWithTheNeighboursMean) {
  const int w = 7, h = 7;
  std::vector<glm::dvec3> n(w * h, glm::dvec3(0, 0, 1));
  std::vector<std::uint8_t> filled(w * h, 0);
  n[3 * w + 3] = glm::normalize(glm::dvec3(1, 0, 1));
  filled[3 * w + 3] = 1;
  const std::vector<std::size_t> perPass = dilateNormals(w, h, 2, n, filled);
  ASSERT_EQ(perPass.size(), 2u);
  EXPECT_EQ(perPass[0], 8u);
  EXPECT_EQ(perPass[1], 16u);
  EXPECT_NEAR(glm::length(n[2 * w + 2] - n[3 * w + 3]), 0, 1e-15);
  EXPECT_EQ(filled[0], 0);  // three rings away: not reached in two passes
}

}  // namespace
}  // namespace gsb
