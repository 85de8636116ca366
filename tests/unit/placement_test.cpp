// The C++ twin of the vertex stage's placement (core/placement.h): exact on the
// identity, within float rounding of the double transform otherwise, normals by the
// inverse transpose (still perpendicular to the placed surface under non-uniform
// scale), winding reversal, and which matrices a draw may carry.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include <gsbump/core/placement.h>
#include "scene/scene.h"

namespace gsb {
namespace {

glm::mat4 skew() {
  glm::mat4 m = glm::translate(glm::mat4(1.0f), glm::vec3(3.0f, -1.0f, 0.5f));
  m = glm::rotate(m, 0.9f, glm::normalize(glm::vec3(0.2f, 1.0f, -0.4f)));
  return glm::scale(m, glm::vec3(2.0f, 0.25f, -1.5f));
}

TEST(Placement, IdentityIsExact) {
  const glm::mat4 id(1.0f);
  for (glm::vec3 p : {glm::vec3(1e-30f, -3.5f, 7e20f), glm::vec3(0.1f, 0.2f, 0.3f)}) {
    EXPECT_EQ(placedPosition(p, id), p);
    EXPECT_EQ(placedNormal(p, placementNormalMatrix(id)), p);
  }
}

TEST(Placement, PositionsWithinFloatRoundingOfTheDoubleTransform) {
  const glm::mat4 m = skew();
  const glm::dmat4 md(m);
  for (int i = 0; i < 100; ++i) {
    const glm::vec3 p(std::sin(i * 1.3f) * 4.0f, std::cos(i * 0.7f) * 2.0f, float(i) * 0.05f - 2.0f);
    const glm::dvec3 exact(md * glm::dvec4(glm::dvec3(p), 1.0));
    const glm::vec3 got = placedPosition(p, m);
    // Three products and three sums, each rounded once: |err| <= 4u * sum |terms| (first order).
    double scale = std::abs(md[3][0]) + std::abs(md[3][1]) + std::abs(md[3][2]);
    for (int c = 0; c < 3; ++c) scale += glm::length(glm::dvec3(md[c])) * std::abs(double(p[c]));
    EXPECT_LE(glm::length(glm::dvec3(got) - exact), 4.0 * 0x1p-24 * scale * std::sqrt(3.0)) << i;
  }
}

TEST(Placement, NormalsStayPerpendicularUnderNonUniformScale) {
  const glm::mat4 m = skew();
  const glm::vec3 n = glm::normalize(glm::vec3(1.0f, 1.0f, 0.0f));
  const glm::vec3 t1(1.0f, -1.0f, 0.0f), t2(0.0f, 0.0f, 1.0f);  // along the surface
  const glm::vec3 np = placedNormal(n, placementNormalMatrix(m));
  for (glm::vec3 t : {t1, t2}) {
    const glm::vec3 tp = glm::mat3(m) * t;
    EXPECT_NEAR(glm::dot(glm::normalize(np), glm::normalize(tp)), 0.0, 1e-6);
  }
  // The plain 3x3 (the wrong transform for a normal) is not perpendicular here.
  EXPECT_GT(std::abs(glm::dot(glm::normalize(glm::mat3(m) * n), glm::normalize(glm::mat3(m) * t1))), 0.1);
}

TEST(Placement, PlaceMeshKeepsTopologyAndReversedWindingFlipsFaces) {
  const Mesh box = makeBox({0.5f, 0.5f, 0.5f}, 1.0f);
  const glm::mat4 m = skew();
  const Mesh placed = placeMesh(box, m);
  ASSERT_EQ(placed.indices, box.indices);
  ASSERT_EQ(placed.texcoords, box.texcoords);
  const Mesh rev = reversedWinding(placed);
  ASSERT_EQ(rev.indices.size(), box.indices.size());
  // det < 0 (one negative scale): the placed faces turn clockwise, against their normals;
  // the reversed copy is counter-clockwise again.
  ASSERT_LT(glm::determinant(glm::mat3(m)), 0.0f);
  for (std::size_t t = 0; t < box.indices.size(); t += 3) {
    const auto face = [&](const Mesh& mm) {
      const glm::vec3 p0 = mm.positions[mm.indices[t]], p1 = mm.positions[mm.indices[t + 1]], p2 = mm.positions[mm.indices[t + 2]];
      return glm::dot(glm::cross(p1 - p0, p2 - p0), mm.normals[mm.indices[t]]);
    };
    EXPECT_LT(face(placed), 0.0f) << t;
    EXPECT_GT(face(rev), 0.0f) << t;
  }
}

TEST(Placement, ValidPlacements) {
  EXPECT_TRUE(isValidPlacement(glm::mat4(1.0f)));
  EXPECT_TRUE(isValidPlacement(skew()));
  EXPECT_TRUE(isValidPlacement(glm::scale(glm::mat4(1.0f), glm::vec3(1e-12f))));               // uniform: well conditioned
  EXPECT_FALSE(isValidPlacement(glm::scale(glm::mat4(1.0f), glm::vec3(1.0f, 0.0f, 1.0f))));    // singular
  EXPECT_FALSE(isValidPlacement(glm::scale(glm::mat4(1.0f), glm::vec3(1.0f, 1e-13f, 1.0f))));  // too thin for float
  glm::mat4 nan(1.0f);
  nan[3][0] = NAN;
  EXPECT_FALSE(isValidPlacement(nan));
  glm::mat4 projective(1.0f);
  projective[0][3] = 0.5f;
  EXPECT_FALSE(isValidPlacement(projective));
}

TEST(Placement, SceneValidationKeepsTheFeatureBitHonest) {
  Result<Scene> s = buildScene("brick-wall", {});
  ASSERT_TRUE(s.isOk());
  Scene placed = s.value();
  placed.draws[0].placement = skew();
  EXPECT_FALSE(validateScene(placed));  // the bit is missing
  placed.features |= kFeaturePlacement;
  EXPECT_TRUE(validateScene(placed)) << validateScene(placed).message;
  placed.draws[0].placement[1][1] = 0.0f;
  placed.draws[0].placement[1][0] = 0.0f;
  placed.draws[0].placement[1][2] = 0.0f;
  EXPECT_FALSE(validateScene(placed));  // singular
  // surfaceScene bakes the placement: identity placements, bit cleared, placed meshes.
  Scene ok = s.value();
  ok.draws[0].placement = skew();
  ok.features |= kFeaturePlacement;
  const Scene baked = surfaceScene(ok);
  EXPECT_TRUE(validateScene(baked)) << validateScene(baked).message;
  EXPECT_EQ(baked.features & kFeaturePlacement, 0u);
  EXPECT_TRUE(isIdentity(baked.draws[0].placement));
  EXPECT_EQ(baked.meshes[std::size_t(baked.draws[0].mesh)].positions, placeMesh(ok.meshes[0], skew()).positions);
}

}  // namespace
}  // namespace gsb
